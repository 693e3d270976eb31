schema: lamp_pddl.task/1
name: dinner_b0g1_l0
domain: dinner
description: set the dining table with 0 bowls and 1 glasses
scene:
  schema: lamp_pddl.scene/1
  name: dinner
  types:
  - table
  - bowl
  - glass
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
  - name: side_table
    type: table
    shape:
      kind: box
      size:
      - 0.6
      - 1.8
      - 0.63
    pose:
      position:
      - -1.6
      - 0.0
      - 0.315
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - name: dining_table
    type: table
    shape:
      kind: box
      size:
      - 1.6
      - 0.9
      - 0.72
    pose:
      position:
      - 1.2
      - 0.0
      - 0.36
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  movable:
  - name: glass1
    type: glass
    shape:
      kind: cylinder
      radius: 0.035
      height: 0.25
    symmetry_axis: z
    symmetry_order: 0
  - name: goal_glass1
    type: loc
    shape:
      kind: marker
  frames: []
initial:
  poses:
    glass1:
      position:
      - -1.45
      - -0.11
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal_glass1:
      position:
      - 1.0
      - -0.33
      - 0.845
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  joints:
  - -0.5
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
  kind: poses
  targets:
  - object: glass1
    pose:
      position:
      - 1.0
      - -0.33
      - 0.845
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  tolerance:
    position: 0.01
    angle: 0.1
