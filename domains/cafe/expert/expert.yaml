# Hand-coded regions of the Cafe expert model (see domain.pddl for the actions).
# Positions are the secondary body's centre in the primary's frame (m); orientation is the
# secondary's xyzw quaternion in that frame; tolerance is the orientation's allowed error (rad).
# Geometry (domains/cafe, domains/cafe/tiago.py): cans r 0.045 h 0.2; tables 0.9 x 0.9, tops at
# 0.63 (centre 0.315 above the floor); the counter 1.5 x 0.6, top at 1.15 (centre 0.575); the base
# frame lies on the floor. Side grasp: the can's centre at tool (h/2 - 0.07, r + 0.018, 0.03), tool
# x pointing down. The tuck is the backend's home arm; the carry pose is CARRY_ARM["side"] (tool at
# (0.25, 0, 0.8) in the base frame, pointing left); both read off the backend's forward kinematics.
# A can rests 0.1 above its support (placed 1 mm higher; the validator accepts up to 4 mm).
schema: lamp_pddl.expert/1
domain: cafe
relations:
  base_can_1:
    meaning: the can stands on a table in reach in front of the base (0.76-0.92 m ahead)
    position: {low: [0.76, -0.19, 0.7298], high: [0.92, 0.05, 0.7335]}
    tolerance: 0.1
  base_can_2:
    meaning: the can stands on the counter in reach in front of the base
    position: {low: [0.76, -0.10, 1.2498], high: [0.92, 0.05, 1.2535]}
    tolerance: 0.1
  base_gripper_1:
    meaning: the arm is tucked (the home pose)
    position: {low: [0.125, 0.137, 0.761], high: [0.145, 0.157, 0.781]}
    orientation: [0.0224, -0.0289, -0.9993, 0.002]
    tolerance: 0.1
  base_gripper_2:
    meaning: the arm holds a can in over the base (the carry pose)
    position: {low: [0.24, -0.01, 0.79], high: [0.26, 0.01, 0.81]}
    orientation: [-0.5, 0.5, 0.5, 0.5]
    tolerance: 0.1
  base_table_1:
    meaning: the base faces a side of the table, close enough to put a can on its near half
    position: {low: [0.80, -0.30, 0.30], high: [1.20, 0.20, 0.33]}
    tolerance: 0.3
  base_counter_1:
    meaning: the base faces a long side of the counter, 0.42-0.85 m from its edge (up to its ends)
    position: {low: [0.72, -0.80, 0.56], high: [1.15, 0.75, 0.59]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.3
  gripper_can_1:
    meaning: the open hand around the can at a side grasp
    grasp: none
    position: {low: [0.025, 0.058, 0.025], high: [0.035, 0.068, 0.035]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    tolerance: 0.15
  gripper_can_2:
    meaning: the hand holds the can at a side grasp
    grasp: holding
    position: {low: [0.025, 0.058, 0.025], high: [0.035, 0.068, 0.035]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    tolerance: 0.15
  table_can_1:
    meaning: the can stands upright on the table top, inside its edges
    position: {low: [-0.39, -0.39, 0.4148], high: [0.39, 0.39, 0.4185]}
    tolerance: 0.1
  counter_can_1:
    meaning: the can stands upright on the counter top, inside its edges
    position: {low: [-0.69, -0.24, 0.6748], high: [0.69, 0.24, 0.6785]}
    tolerance: 0.1
