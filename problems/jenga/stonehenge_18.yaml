schema: lamp_pddl.task/1
name: stonehenge_18
domain: jenga
description: build six arches in a ring (18 blocks)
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
      - 1.16
      - 0.163
      - 0.536
      quaternion:
      - 0.5
      - -0.5000000000000002
      - 0.4999999999999999
      - 0.5000000000000001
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
      - 0.16
      - -0.056999999999999995
      - 0.076
      quaternion:
      - 0.5
      - -0.5000000000000002
      - 0.4999999999999999
      - 0.5000000000000001
  - type: block
    pose:
      position:
      - 0.16
      - 0.056999999999999995
      - 0.076
      quaternion:
      - -0.5000000000000001
      - -0.5
      - -0.5
      - 0.4999999999999999
  - type: block
    pose:
      position:
      - 0.16
      - 0.0
      - 0.16699999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: block
    pose:
      position:
      - 0.12936344801571298
      - 0.11006406460551016
      - 0.076
      quaternion:
      - 0.6830127018922193
      - -0.18301270189221952
      - 0.6830127018922192
      - 0.1830127018922195
  - type: block
    pose:
      position:
      - 0.03063655198428704
      - 0.1670640646055102
      - 0.076
      quaternion:
      - -0.1830127018922195
      - -0.6830127018922194
      - -0.18301270189221946
      - 0.6830127018922193
  - type: block
    pose:
      position:
      - 0.08000000000000002
      - 0.13856406460551018
      - 0.16699999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.9659258262890682
      - 0.25881904510252096
  - type: block
    pose:
      position:
      - -0.030636551984286955
      - 0.16706406460551015
      - 0.076
      quaternion:
      - -0.6830127018922195
      - -0.18301270189221922
      - -0.6830127018922194
      - 0.1830127018922192
  - type: block
    pose:
      position:
      - -0.12936344801571298
      - 0.1100640646055102
      - 0.076
      quaternion:
      - 0.18301270189221924
      - -0.6830127018922194
      - 0.18301270189221922
      - 0.6830127018922193
  - type: block
    pose:
      position:
      - -0.07999999999999996
      - 0.13856406460551018
      - 0.16699999999999998
      quaternion:
      - 0.0
      - 0.0
      - -0.9659258262890683
      - 0.25881904510252063
  - type: block
    pose:
      position:
      - -0.16
      - 0.05700000000000001
      - 0.076
      quaternion:
      - -0.5000000000000002
      - -0.5
      - -0.5000000000000001
      - 0.4999999999999999
  - type: block
    pose:
      position:
      - -0.16
      - -0.05699999999999997
      - 0.076
      quaternion:
      - 0.5
      - -0.5000000000000001
      - 0.4999999999999999
      - 0.5
  - type: block
    pose:
      position:
      - -0.16
      - 1.959434878635765e-17
      - 0.16699999999999998
      quaternion:
      - 0.0
      - 0.0
      - -0.7071067811865476
      - 0.7071067811865475
  - type: block
    pose:
      position:
      - -0.12936344801571306
      - -0.11006406460551013
      - 0.076
      quaternion:
      - -0.18301270189221958
      - -0.6830127018922193
      - -0.18301270189221955
      - 0.6830127018922192
  - type: block
    pose:
      position:
      - -0.030636551984287087
      - -0.16706406460551018
      - 0.076
      quaternion:
      - 0.6830127018922193
      - -0.18301270189221952
      - 0.6830127018922192
      - 0.1830127018922195
  - type: block
    pose:
      position:
      - -0.08000000000000007
      - -0.13856406460551016
      - 0.16699999999999998
      quaternion:
      - 0.0
      - 0.0
      - -0.258819045102521
      - 0.9659258262890682
  - type: block
    pose:
      position:
      - 0.030636551984287018
      - -0.16706406460551018
      - 0.076
      quaternion:
      - 0.1830127018922193
      - -0.6830127018922194
      - 0.18301270189221927
      - 0.6830127018922193
  - type: block
    pose:
      position:
      - 0.129363448015713
      - -0.11006406460551019
      - 0.076
      quaternion:
      - -0.6830127018922194
      - -0.18301270189221935
      - -0.6830127018922193
      - 0.18301270189221933
  - type: block
    pose:
      position:
      - 0.08000000000000002
      - -0.13856406460551018
      - 0.16699999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.2588190451025208
      - 0.9659258262890683
  tolerance:
    position: 0.01
    angle: 0.1
