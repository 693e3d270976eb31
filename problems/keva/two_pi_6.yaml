schema: lamp_pddl.task/1
name: two_pi_6
domain: keva
description: build two pis side by side (6 planks)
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
      - 0.15
      - 0.0585
      quaternion:
      - 0.5
      - -0.5000000000000002
      - 0.4999999999999999
      - 0.5000000000000001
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
      - -0.05
      - -0.05
      - 0.0585
      quaternion:
      - -4.3297802811774664e-17
      - -0.7071067811865476
      - -4.3297802811774664e-17
      - 0.7071067811865475
  - type: plank
    pose:
      position:
      - 0.05
      - -0.05
      - 0.0585
      quaternion:
      - 0.7071067811865476
      - 0.0
      - 0.7071067811865475
      - 0.0
  - type: plank
    pose:
      position:
      - 0.0
      - -0.05
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - type: plank
    pose:
      position:
      - -0.05
      - 0.05
      - 0.0585
      quaternion:
      - -4.3297802811774664e-17
      - -0.7071067811865476
      - -4.3297802811774664e-17
      - 0.7071067811865475
  - type: plank
    pose:
      position:
      - 0.05
      - 0.05
      - 0.0585
      quaternion:
      - 0.7071067811865476
      - 0.0
      - 0.7071067811865475
      - 0.0
  - type: plank
    pose:
      position:
      - 0.0
      - 0.05
      - 0.12090000000000001
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  tolerance:
    position: 0.01
    angle: 0.1
