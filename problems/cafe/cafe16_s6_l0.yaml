schema: lamp_pddl.task/1
name: cafe16_s6_l0
domain: cafe
description: 'move 16 cans between counter, table1, table2, table3, table4, table5:
  each onto another surface'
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
  - name: can11
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can12
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can13
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can14
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can15
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can16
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
      - 1.7884882251348602
      - -1.7175352623539897
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can10:
      position:
      - 2.508609195447575
      - 1.031196633893743
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can11:
      position:
      - -2.5232647407383393
      - -1.4634696651126171
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can12:
      position:
      - -0.10499886102561519
      - -1.030050749741014
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can13:
      position:
      - 2.837029770848649
      - -1.2774149515512148
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can14:
      position:
      - -2.518737711536937
      - 1.2397124547696503
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can15:
      position:
      - 0.30372778647070975
      - 1.6569341600974834
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can16:
      position:
      - 2.0947438048072065
      - 1.041210116539786
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can2:
      position:
      - -2.522921415421317
      - 1.4669732243412077
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can3:
      position:
      - 0.09895662250392888
      - 1.0419956553857004
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can4:
      position:
      - 2.521475516285663
      - 1.4536951757932763
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can5:
      position:
      - -1.8824916583856057
      - -1.236183869533934
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can6:
      position:
      - -0.3258544381747636
      - -1.029616809757206
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can7:
      position:
      - 2.633784173623441
      - -1.2946849813725065
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can8:
      position:
      - -2.304458344144923
      - 1.0448359275655195
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can9:
      position:
      - -0.31895278425349727
      - 1.6642735051679771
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
    body: table5
  - object: can2
    body: table5
  - object: can3
    body: table4
  - object: can4
    body: table2
  - object: can5
    body: table1
  - object: can6
    body: table3
  - object: can7
    body: table2
  - object: can8
    body: table2
  - object: can9
    body: table4
  - object: can10
    body: table4
  - object: can11
    body: table1
  - object: can12
    body: table2
  - object: can13
    body: table4
  - object: can14
    body: table3
  - object: can15
    body: table5
  - object: can16
    body: counter
  inside: []
