schema: lamp_pddl.task/1
name: cafe5_s3_l0
domain: cafe
description: 'move 5 cans between table1, table3, table4: each onto another surface'
scene:
  schema: lamp_pddl.scene/1
  name: cafe
  types:
  - table
  - counter
  - can
  robot:
    model: tiago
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
  - name: counter
    type: counter
    shape:
      kind: box
      size:
      - 1.5
      - 0.6
      - 1.15
    pose:
      position:
      - 2.2
      - -1.5
      - 0.575
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - name: table1
    type: table
    shape:
      kind: box
      size:
      - 0.9
      - 0.9
      - 0.63
    pose:
      position:
      - -2.2
      - 1.35
      - 0.315
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - name: table2
    type: table
    shape:
      kind: box
      size:
      - 0.9
      - 0.9
      - 0.63
    pose:
      position:
      - 0.0
      - 1.35
      - 0.315
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - name: table3
    type: table
    shape:
      kind: box
      size:
      - 0.9
      - 0.9
      - 0.63
    pose:
      position:
      - 2.2
      - 1.35
      - 0.315
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - name: table4
    type: table
    shape:
      kind: box
      size:
      - 0.9
      - 0.9
      - 0.63
    pose:
      position:
      - -2.2
      - -1.35
      - 0.315
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - name: table5
    type: table
    shape:
      kind: box
      size:
      - 0.9
      - 0.9
      - 0.63
    pose:
      position:
      - 0.0
      - -1.35
      - 0.315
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
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can2
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can3
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can4
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can5
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  frames: []
initial:
  poses:
    can1:
      position:
      - -2.5173498224434847
      - 1.668457106593671
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can2:
      position:
      - 2.101749805601898
      - 1.035471111113115
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can3:
      position:
      - -1.8788780525575446
      - -1.2335884787560274
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can4:
      position:
      - -2.5296081736239167
      - 1.2312227605720651
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can5:
      position:
      - 1.8985906003281885
      - 1.2318114387682753
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  joints:
  - -1.1
  - 0.0
  - 0.0
  - 0.15
  - 0.2
  - -1.34
  - -0.2
  - 1.94
  - -1.57
  - 1.37
  - 0.0
  held:
    gripper: null
goal:
  kind: regions
  'on':
  - object: can1
    body: table4
  - object: can2
    body: table1
  - object: can3
    body: table1
  - object: can4
    body: table3
  - object: can5
    body: table1
  inside: []
