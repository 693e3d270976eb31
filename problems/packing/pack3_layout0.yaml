schema: lamp_pddl.task/1
name: pack3_layout0
domain: packing
description: put all 3 cans into the box
scene:
  schema: lamp_pddl.scene/1
  name: packing
  types:
  - table
  - box
  - can
  robot:
    model: panda
    base_pose:
      position:
      - 0.0
      - 0.0
      - 0.0
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  fixed:
  - name: table
    type: table
    shape:
      kind: box
      size:
      - 0.9
      - 0.9
      - 0.05
    pose:
      position:
      - 0.55
      - 0.0
      - -0.025
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - name: box1
    type: box
    shape:
      kind: tray
      size:
      - 0.16999999999999998
      - 0.16999999999999998
      - 0.11
      wall: 0.01
    pose:
      position:
      - 0.55
      - -0.25
      - 0.055
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  movable:
  - name: can1
    type: can
    shape:
      kind: cylinder
      radius: 0.0325
      height: 0.15
    symmetry_axis: z
    symmetry_order: 0
  - name: can2
    type: can
    shape:
      kind: cylinder
      radius: 0.0325
      height: 0.15
    symmetry_axis: z
    symmetry_order: 0
  - name: can3
    type: can
    shape:
      kind: cylinder
      radius: 0.0325
      height: 0.15
    symmetry_axis: z
    symmetry_order: 0
  frames: []
initial:
  poses:
    can1:
      position:
      - 0.3471070419289934
      - 0.05656472796824487
      - 0.075
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can2:
      position:
      - 0.5634782139774588
      - 0.02188251158668536
      - 0.075
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can3:
      position:
      - 0.7040174332750679
      - 0.001152408964631535
      - 0.075
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  joints:
  - 0.0
  - -0.785398
  - 0.0
  - -2.35619
  - 0.0
  - 1.5707
  - 0.785398
  held:
    gripper: null
goal:
  kind: regions
  'on':
  - object: can1
    body: box1
  - object: can2
    body: box1
  - object: can3
    body: box1
  inside:
  - object: can1
    pose:
      position:
      - 0.55
      - -0.25
      - 0.060000000000000005
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    size:
    - 0.15
    - 0.15
    - 0.25
  - object: can2
    pose:
      position:
      - 0.55
      - -0.25
      - 0.060000000000000005
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    size:
    - 0.15
    - 0.15
    - 0.25
  - object: can3
    pose:
      position:
      - 0.55
      - -0.25
      - 0.060000000000000005
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    size:
    - 0.15
    - 0.15
    - 0.25
