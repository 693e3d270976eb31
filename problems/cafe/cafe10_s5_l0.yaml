schema: lamp_pddl.task/1
name: cafe10_s5_l0
domain: cafe
description: 'move 10 cans between counter, table1, table2, table4, table5: each onto
  another surface'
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
  - name: can9
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can10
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
      - 1.5844282047812823
      - -1.3024277009392196
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can10:
      position:
      - -0.3254297252275954
      - -1.0415303855947848
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can2:
      position:
      - -2.29230035070232
      - 1.0221036838704125
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can3:
      position:
      - -0.3062985249107242
      - 1.020149869466944
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can4:
      position:
      - -1.875316687060091
      - -1.25249179711324
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can5:
      position:
      - 0.09348194814232971
      - -1.661519813115493
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can6:
      position:
      - 2.834802799579862
      - -1.2838247900110704
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can7:
      position:
      - -1.8922311047631009
      - 1.0362400290529035
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can8:
      position:
      - 0.11102650321232006
      - 1.6534847009509501
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can9:
      position:
      - -1.8924081985952474
      - -1.4664456810953004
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
    body: table5
  - object: can3
    body: counter
  - object: can4
    body: table5
  - object: can5
    body: counter
  - object: can6
    body: table5
  - object: can7
    body: table5
  - object: can8
    body: table1
  - object: can9
    body: table5
  - object: can10
    body: counter
  inside: []
