schema: lamp_pddl.task/1
name: stonehenge_18
domain: keva
description: build six pis in a ring (18 planks)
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
  - name: plank7
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank8
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank9
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank10
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank11
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank12
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank13
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank14
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank15
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank16
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank17
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank18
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
      - 0.5
      - 0.35
      - 0.0585
      quaternion:
      - 0.7071067811865477
      - -2.220446049250313e-16
      - 0.7071067811865475
      - 1.6653345369377348e-16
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
    plank10:
      position:
      - 0.33
      - -0.18
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank11:
      position:
      - 0.46
      - -0.18
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank12:
      position:
      - 0.59
      - -0.18
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank13:
      position:
      - 0.33
      - -0.22
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank14:
      position:
      - 0.46
      - -0.22
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank15:
      position:
      - 0.59
      - -0.22
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank16:
      position:
      - 0.33
      - -0.26
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank17:
      position:
      - 0.46
      - -0.26
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank18:
      position:
      - 0.59
      - -0.26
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
    plank7:
      position:
      - 0.33
      - -0.14
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank8:
      position:
      - 0.46
      - -0.14
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank9:
      position:
      - 0.59
      - -0.14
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
      - 0.15
      - -0.05
      - 0.0585
      quaternion:
      - 0.5
      - -0.5000000000000002
      - 0.4999999999999999
      - 0.5000000000000001
  - type: plank
    pose:
      position:
      - 0.15
      - 0.05
      - 0.0585
      quaternion:
      - -0.5000000000000001
      - -0.5
      - -0.5
      - 0.4999999999999999
  - type: plank
    pose:
      position:
      - 0.15
      - 0.0
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.11830127018922193
      - 0.10490381056766576
      - 0.0585
      quaternion:
      - 0.6830127018922193
      - -0.18301270189221952
      - 0.6830127018922192
      - 0.1830127018922195
  - type: plank
    pose:
      position:
      - 0.03169872981077809
      - 0.1549038105676658
      - 0.0585
      quaternion:
      - -0.1830127018922195
      - -0.6830127018922194
      - -0.18301270189221946
      - 0.6830127018922193
  - type: plank
    pose:
      position:
      - 0.07500000000000001
      - 0.12990381056766578
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - 0.9659258262890682
      - 0.25881904510252096
  - type: plank
    pose:
      position:
      - -0.03169872981077802
      - 0.1549038105676658
      - 0.0585
      quaternion:
      - -0.6830127018922195
      - -0.18301270189221922
      - -0.6830127018922194
      - 0.1830127018922192
  - type: plank
    pose:
      position:
      - -0.11830127018922192
      - 0.10490381056766582
      - 0.0585
      quaternion:
      - 0.18301270189221924
      - -0.6830127018922194
      - 0.18301270189221922
      - 0.6830127018922193
  - type: plank
    pose:
      position:
      - -0.07499999999999997
      - 0.1299038105676658
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - -0.9659258262890683
      - 0.25881904510252063
  - type: plank
    pose:
      position:
      - -0.15
      - 0.050000000000000024
      - 0.0585
      quaternion:
      - -0.5000000000000002
      - -0.5
      - -0.5000000000000001
      - 0.4999999999999999
  - type: plank
    pose:
      position:
      - -0.15
      - -0.04999999999999998
      - 0.0585
      quaternion:
      - 0.5
      - -0.5000000000000001
      - 0.4999999999999999
      - 0.5
  - type: plank
    pose:
      position:
      - -0.15
      - 1.8369701987210297e-17
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - -0.7071067811865476
      - 0.7071067811865475
  - type: plank
    pose:
      position:
      - -0.11830127018922199
      - -0.10490381056766573
      - 0.0585
      quaternion:
      - -0.18301270189221958
      - -0.6830127018922193
      - -0.18301270189221955
      - 0.6830127018922192
  - type: plank
    pose:
      position:
      - -0.03169872981077815
      - -0.15490381056766578
      - 0.0585
      quaternion:
      - 0.6830127018922193
      - -0.18301270189221952
      - 0.6830127018922192
      - 0.1830127018922195
  - type: plank
    pose:
      position:
      - -0.07500000000000007
      - -0.12990381056766576
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - -0.258819045102521
      - 0.9659258262890682
  - type: plank
    pose:
      position:
      - 0.03169872981077808
      - -0.15490381056766578
      - 0.0585
      quaternion:
      - 0.1830127018922193
      - -0.6830127018922194
      - 0.18301270189221927
      - 0.6830127018922193
  - type: plank
    pose:
      position:
      - 0.11830127018922194
      - -0.10490381056766578
      - 0.0585
      quaternion:
      - -0.6830127018922194
      - -0.18301270189221935
      - -0.6830127018922193
      - 0.18301270189221933
  - type: plank
    pose:
      position:
      - 0.07500000000000001
      - -0.12990381056766578
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - 0.2588190451025208
      - 0.9659258262890683
  tolerance:
    position: 0.01
    angle: 0.1
