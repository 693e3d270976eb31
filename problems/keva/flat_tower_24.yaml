schema: lamp_pddl.task/1
name: flat_tower_24
domain: keva
description: build twelve crosswise layers of two flat planks (24 planks)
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
  - name: plank19
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank20
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank21
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank22
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank23
    type: plank
    shape:
      kind: box
      size:
      - 0.117
      - 0.023
      - 0.0078
  - name: plank24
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
      - 0.49
      - 0.2
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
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
    plank19:
      position:
      - 0.33
      - -0.3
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
    plank20:
      position:
      - 0.46
      - -0.3
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank21:
      position:
      - 0.59
      - -0.3
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank22:
      position:
      - 0.33
      - -0.34
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank23:
      position:
      - 0.46
      - -0.34
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    plank24:
      position:
      - 0.59
      - -0.34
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
      - 0.0
      - -0.04
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.04
      - 0.0039
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.04
      - -6.938893903907228e-18
      - 0.011699999999999999
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.04
      - 6.938893903907228e-18
      - 0.011699999999999999
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.0
      - -0.04
      - 0.0195
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.04
      - 0.0195
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.04
      - -6.938893903907228e-18
      - 0.027299999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.04
      - 6.938893903907228e-18
      - 0.027299999999999998
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.0
      - -0.04
      - 0.0351
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.04
      - 0.0351
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.04
      - -6.938893903907228e-18
      - 0.0429
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.04
      - 6.938893903907228e-18
      - 0.0429
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.0
      - -0.04
      - 0.050699999999999995
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.04
      - 0.050699999999999995
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.04
      - -6.938893903907228e-18
      - 0.058499999999999996
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.04
      - 6.938893903907228e-18
      - 0.058499999999999996
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.0
      - -0.04
      - 0.0663
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.04
      - 0.0663
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.04
      - -6.938893903907228e-18
      - 0.0741
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.04
      - 6.938893903907228e-18
      - 0.0741
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - 0.0
      - -0.04
      - 0.0819
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.04
      - 0.0819
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - 0.04
      - -6.938893903907228e-18
      - 0.0897
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  - type: plank
    pose:
      position:
      - -0.04
      - 6.938893903907228e-18
      - 0.0897
      quaternion:
      - 0.0
      - 0.0
      - 0.7071067811865475
      - 0.7071067811865476
  tolerance:
    position: 0.01
    angle: 0.1
