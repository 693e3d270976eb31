schema: lamp_pddl.task/1
name: dinner_b3g3_l0
domain: dinner
description: set the dining table with 3 bowls and 3 glasses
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
  - name: bowl1
    type: bowl
    shape:
      kind: cylinder
      radius: 0.085
      height: 0.07
    symmetry_axis: z
    symmetry_order: 0
  - name: bowl2
    type: bowl
    shape:
      kind: cylinder
      radius: 0.085
      height: 0.07
    symmetry_axis: z
    symmetry_order: 0
  - name: bowl3
    type: bowl
    shape:
      kind: cylinder
      radius: 0.085
      height: 0.07
    symmetry_axis: z
    symmetry_order: 0
  - name: glass1
    type: glass
    shape:
      kind: cylinder
      radius: 0.035
      height: 0.25
    symmetry_axis: z
    symmetry_order: 0
  - name: glass2
    type: glass
    shape:
      kind: cylinder
      radius: 0.035
      height: 0.25
    symmetry_axis: z
    symmetry_order: 0
  - name: glass3
    type: glass
    shape:
      kind: cylinder
      radius: 0.035
      height: 0.25
    symmetry_axis: z
    symmetry_order: 0
  - name: goal_bowl1
    type: loc
    shape:
      kind: marker
  - name: goal_bowl2
    type: loc
    shape:
      kind: marker
  - name: goal_bowl3
    type: loc
    shape:
      kind: marker
  - name: goal_glass1
    type: loc
    shape:
      kind: marker
  - name: goal_glass2
    type: loc
    shape:
      kind: marker
  - name: goal_glass3
    type: loc
    shape:
      kind: marker
  frames: []
initial:
  poses:
    bowl1:
      position:
      - -1.45
      - -0.33
      - 0.665
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    bowl2:
      position:
      - -1.45
      - 0.11
      - 0.665
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    bowl3:
      position:
      - -1.45
      - -0.77
      - 0.665
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    glass1:
      position:
      - -1.45
      - -0.55
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    glass2:
      position:
      - -1.45
      - -0.11
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    glass3:
      position:
      - -1.45
      - 0.77
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal_bowl1:
      position:
      - 1.6
      - 0.25
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal_bowl2:
      position:
      - 1.6
      - -0.25
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal_bowl3:
      position:
      - 0.7999999999999999
      - 0.25
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal_glass1:
      position:
      - 1.8
      - -0.33
      - 0.845
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal_glass2:
      position:
      - 1.0
      - -0.33
      - 0.845
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
    goal_glass3:
      position:
      - 1.4000000000000001
      - 0.33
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
  - object: bowl1
    pose:
      position:
      - 1.6
      - 0.25
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - object: bowl2
    pose:
      position:
      - 1.6
      - -0.25
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - object: bowl3
    pose:
      position:
      - 0.7999999999999999
      - 0.25
      - 0.755
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - object: glass1
    pose:
      position:
      - 1.8
      - -0.33
      - 0.845
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  - object: glass2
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
  - object: glass3
    pose:
      position:
      - 1.4000000000000001
      - 0.33
      - 0.845
      quaternion:
      - 0.0
      - 0.0
      - 0.0
      - 1.0
  tolerance:
    position: 0.01
    angle: 0.1
