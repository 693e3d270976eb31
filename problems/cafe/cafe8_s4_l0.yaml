schema: lamp_pddl.task/1
name: cafe8_s4_l0
domain: cafe
description: 'move 8 cans between counter, table1, table3, table4: each onto another
  surface'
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
  - name: can6
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can7
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can8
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
      - 2.6209710092239322
      - -1.285233263795257
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can2:
      position:
      - -1.8840838500143056
      - 1.4662453019830917
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can3:
      position:
      - 2.5275828501139843
      - 1.4420149988913191
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can4:
      position:
      - -1.895647287508984
      - -1.6787622561816984
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can5:
      position:
      - 1.7854828837427639
      - -1.7198030355966778
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can6:
      position:
      - -2.2924350507333013
      - 1.038504421747528
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can7:
      position:
      - 1.8835801765833498
      - 1.6607681885467775
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can8:
      position:
      - -2.0841087509456466
      - -1.0207676842812623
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
    body: table4
  - object: can3
    body: table1
  - object: can4
    body: counter
  - object: can5
    body: table4
  - object: can6
    body: counter
  - object: can7
    body: counter
  - object: can8
    body: table1
  inside: []
