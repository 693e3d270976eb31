schema: lamp_pddl.task/1
name: stacked_arches_6
domain: jenga
description: build two arches stacked (6 blocks)
scene:
  schema: lamp_pddl.scene/1
  name: jenga
  types:
  - table
  - block
  - loc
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
  - name: table
    type: table
    shape:
      kind: box
      size:
      - 0.565
      - 0.92
      - 0.46
    pose:
      position:
      - 1.0
      - 0.0
      - 0.23
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  movable:
  - name: block1
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block2
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block3
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block4
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block5
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block6
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: goal1
    type: loc
    shape:
      kind: marker
  frames: []
initial:
  poses:
    block1:
      position:
      - 0.815
      - -0.43
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block2:
      position:
      - 1.0
      - -0.43
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block3:
      position:
      - 1.185
      - -0.43
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block4:
      position:
      - 0.815
      - -0.374
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block5:
      position:
      - 1.0
      - -0.374
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block6:
      position:
      - 1.185
      - -0.374
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal1:
      position:
      - 0.9430000000000001
      - 0.22
      - 0.536
      quaternion:
      - -4.3297802811774664e-17
      - -0.7071067811865476
      - -4.3297802811774664e-17
      - 0.7071067811865475
  joints:
  - 0.0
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
  kind: structure
  anchor:
    position:
    - 1.0
    - 0.22
    - 0.46
    quaternion:
    - 0.0
    - 0.0
    - 0.0
    - 1.0
  slots:
  - type: block
    pose:
      position:
      - -0.056999999999999995
      - 0.0
      - 0.076
      quaternion:
      - -4.3297802811774664e-17
      - -0.7071067811865476
      - -4.3297802811774664e-17
      - 0.7071067811865475
  - type: block
    pose:
      position:
      - 0.056999999999999995
      - 0.0
      - 0.076
      quaternion:
      - 0.7071067811865476
      - 0.0
      - 0.7071067811865475
      - 0.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.16699999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - -0.056999999999999995
      - 0.0
      - 0.258
      quaternion:
      - -4.3297802811774664e-17
      - -0.7071067811865476
      - -4.3297802811774664e-17
      - 0.7071067811865475
  - type: block
    pose:
      position:
      - 0.056999999999999995
      - 0.0
      - 0.258
      quaternion:
      - 0.7071067811865476
      - 0.0
      - 0.7071067811865475
      - 0.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.349
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  tolerance:
    position: 0.01
    angle: 0.1
