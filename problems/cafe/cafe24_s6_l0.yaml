schema: lamp_pddl.task/1
name: cafe24_s6_l0
domain: cafe
description: 'move 24 cans between counter, table1, table2, table3, table4, table5:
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
  - name: can17
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can18
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can19
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can20
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can21
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can22
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can23
    type: can
    shape:
      kind: cylinder
      radius: 0.045
      height: 0.2
    symmetry_axis: z
    symmetry_order: 0
  - name: can24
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
      - 2.1893161958395515
      - -1.7089799521403866
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can10:
      position:
      - 2.307742785155037
      - 1.0425755562269383
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can11:
      position:
      - -1.8757994237668185
      - -1.6746839041716828
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can12:
      position:
      - 0.3275932360258738
      - -1.4458786941199318
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can13:
      position:
      - 2.622211099626516
      - -1.699421710426464
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can14:
      position:
      - -2.52494569691683
      - 1.4591658917690806
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can15:
      position:
      - -0.11178605477593784
      - 1.6572224686240136
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can16:
      position:
      - 2.5044955444297097
      - 1.4658509901068038
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can17:
      position:
      - -2.090625866388028
      - -1.0337142425703072
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can18:
      position:
      - 0.10160152265421094
      - -1.6519053003507536
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can19:
      position:
      - 2.402263278766382
      - -1.7207322162957044
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can2:
      position:
      - -2.1073638309860603
      - 1.6617926018092986
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can20:
      position:
      - -2.5124107560670934
      - 1.2343538289533904
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can21:
      position:
      - -0.3260299745497903
      - 1.02357021940767
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can22:
      position:
      - 1.8749256888127634
      - 1.2581959485391072
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can23:
      position:
      - -2.51033991835234
      - -1.2573285281416666
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can24:
      position:
      - -0.311256048166928
      - -1.034153112594557
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can3:
      position:
      - 0.32066436188668784
      - 1.0461820167239202
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can4:
      position:
      - 2.0891731731859218
      - 1.0240817054757416
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can5:
      position:
      - -2.092872925587615
      - -1.6585850048554098
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can6:
      position:
      - 0.32933708270264955
      - -1.2397344663635919
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can7:
      position:
      - 2.818037757199397
      - -1.2973884785450693
      - 1.25
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can8:
      position:
      - -1.879353748653045
      - 1.6652587937485601
      - 0.73
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    can9:
      position:
      - 0.3210348276227363
      - 1.666945648441441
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
    body: table3
  - object: can2
    body: counter
  - object: can3
    body: table4
  - object: can4
    body: table5
  - object: can5
    body: table2
  - object: can6
    body: table1
  - object: can7
    body: table2
  - object: can8
    body: table5
  - object: can9
    body: table5
  - object: can10
    body: table4
  - object: can11
    body: table1
  - object: can12
    body: counter
  - object: can13
    body: table3
  - object: can14
    body: table4
  - object: can15
    body: table3
  - object: can16
    body: table2
  - object: can17
    body: table3
  - object: can18
    body: counter
  - object: can19
    body: table4
  - object: can20
    body: counter
  - object: can21
    body: counter
  - object: can22
    body: table1
  - object: can23
    body: table5
  - object: can24
    body: table3
  inside: []
