schema: lamp_pddl.task/1
name: jenga_tower_24
domain: jenga
description: build a jenga tower of eight layers of three (24 blocks)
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
  - name: block7
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block8
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block9
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block10
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block11
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block12
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block13
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block14
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block15
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block16
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block17
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block18
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block19
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block20
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block21
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block22
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block23
    type: block
    shape:
      kind: box
      size:
      - 0.152
      - 0.051
      - 0.03
  - name: block24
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
    block10:
      position:
      - 0.815
      - -0.262
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block11:
      position:
      - 1.0
      - -0.262
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block12:
      position:
      - 1.185
      - -0.262
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block13:
      position:
      - 0.815
      - -0.206
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block14:
      position:
      - 1.0
      - -0.206
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block15:
      position:
      - 1.185
      - -0.206
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block16:
      position:
      - 0.815
      - -0.14999999999999997
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block17:
      position:
      - 1.0
      - -0.14999999999999997
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block18:
      position:
      - 1.185
      - -0.14999999999999997
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block19:
      position:
      - 0.815
      - -0.09399999999999997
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
    block20:
      position:
      - 1.0
      - -0.09399999999999997
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block21:
      position:
      - 1.185
      - -0.09399999999999997
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block22:
      position:
      - 0.815
      - -0.03799999999999998
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block23:
      position:
      - 1.0
      - -0.03799999999999998
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block24:
      position:
      - 1.185
      - -0.03799999999999998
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
    block7:
      position:
      - 0.815
      - -0.318
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block8:
      position:
      - 1.0
      - -0.318
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    block9:
      position:
      - 1.185
      - -0.318
      - 0.47500000000000003
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal1:
      position:
      - 1.0
      - 0.168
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
      - -0.052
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
      - 0.052
      - 0.015
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.052
      - -6.938893903907228e-18
      - 0.045
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.045
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - -0.052
      - 6.938893903907228e-18
      - 0.045
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.0
      - -0.052
      - 0.075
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
  - type: block
    pose:
      position:
      - 0.0
      - 0.052
      - 0.075
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.052
      - -6.938893903907228e-18
      - 0.105
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.105
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - -0.052
      - 6.938893903907228e-18
      - 0.105
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.0
      - -0.052
      - 0.135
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
      - 0.135
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.052
      - 0.135
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.052
      - -6.938893903907228e-18
      - 0.16499999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.16499999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - -0.052
      - 6.938893903907228e-18
      - 0.16499999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.0
      - -0.052
      - 0.195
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
      - 0.195
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.0
      - 0.052
      - 0.195
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: block
    pose:
      position:
      - 0.052
      - -6.938893903907228e-18
      - 0.22499999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.0
      - 0.0
      - 0.22499999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - -0.052
      - 6.938893903907228e-18
      - 0.22499999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  tolerance:
    position: 0.01
    angle: 0.1
