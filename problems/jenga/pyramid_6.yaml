schema: lamp_pddl.task/1
name: pyramid_6
domain: jenga
description: build a pyramid of parallel blocks, 3-2-1 (6 blocks)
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
      - 1.0
      - 0.165
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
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
      - 0.0
      - -0.05499999999999999
      - 0.015
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.015
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.05499999999999999
      - 0.015
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.0
      - -0.027499999999999997
      - 0.045
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.027499999999999997
      - 0.045
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.075
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  tolerance:
    position: 0.01
    angle: 0.1
