schema: lamp_pddl.task/1
name: fort_6
domain: keva
description: build two pairs of planks with a plank across each pair (6 planks)
scene:
  schema: lamp_pddl.scene/1
  name: keva
  types:
  - table
  - plank
  - loc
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
  movable:
  - name: plank1
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank2
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank3
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank4
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank5
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank6
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: goal1
    type: loc
    shape:
      kind: marker
  frames: []
initial:
  poses:
    goal1:
      position:
      - 0.52
      - 0.235
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 1.0
      - 2.220446049250313e-16
    plank1:
      position:
      - 0.33
      - -0.06
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank2:
      position:
      - 0.46
      - -0.06
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank3:
      position:
      - 0.59
      - -0.06
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank4:
      position:
      - 0.33
      - -0.1
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank5:
      position:
      - 0.46
      - -0.1
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank6:
      position:
      - 0.59
      - -0.1
      - 0.0039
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
  kind: structure
  anchor:
    position:
    - 0.45
    - 0.2
    - 0.0
    quaternion:
    - 0.0
    - 0.0
    - 0.7071067811865475
    - 0.7071067811865476
  slots:
  - type: plank
    pose:
      position:
      - 0.035
      - -0.07
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.035
      - -0.07
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.035
      - 0.07
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.035
      - 0.07
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.0
      - -0.07
      - 0.011699999999999999
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.07
      - 0.011699999999999999
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  tolerance:
    position: 0.01
    angle: 0.1
