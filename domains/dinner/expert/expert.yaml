# Hand-coded regions of the Dinner Table expert model (see domain.pddl for the actions).
# Positions are the secondary body's centre in the primary's frame (m); orientation is the
# secondary's xyzw quaternion in that frame; tolerance is the orientation's allowed error (rad).
# Geometry (domains/dinner, domains/cafe/tiago.py): bowls r 0.085 h 0.07, glasses r 0.035 h 0.25;
# the side table's top at 0.63 (a bowl's centre at 0.665, a glass's at 0.755), the dining table's
# at 0.72; the base frame lies on the floor. Bowls are held by the rim (centre at tool
# (0, h/2 + 0.018, r - 0.01), tool y pointing down), glasses from the side (centre at tool
# (h/2 - 0.07, r + 0.018, 0.03), tool x pointing down). The tuck is the backend's home arm, the
# carry poses CARRY_ARM["side"] and CARRY_ARM["rim"]; all three read off forward kinematics.
# A goal marker (type loc) sits at its object's target; an object is "at" it within the task's
# 1 cm, placed 1 mm above its support (the validator accepts up to 4 mm).
schema: lamp_pddl.expert/1
domain: dinner
relations:
  base_bowl_1:
    meaning: the bowl stands on the side table in reach in front of the base
    position: {low: [0.76, -0.19, 0.6648], high: [0.92, 0.05, 0.6685]}
    tolerance: 0.1
  base_glass_1:
    meaning: the glass stands on the side table in reach in front of the base
    position: {low: [0.76, -0.19, 0.7548], high: [0.92, 0.05, 0.7585]}
    tolerance: 0.1
  base_loc_1:
    meaning: a goal location on the dining table is in reach in front of the base (any way it faces)
    position: {low: [0.76, -0.19, 0.70], high: [0.92, 0.05, 0.90]}
    turn: any
    tolerance: 0.1
  base_gripper_1:
    meaning: the arm is tucked (the home pose)
    position: {low: [0.125, 0.137, 0.761], high: [0.145, 0.157, 0.781]}
    orientation: [0.0224, -0.0289, -0.9993, 0.002]
    tolerance: 0.1
  base_gripper_2:
    meaning: the arm holds a glass in over the base (side-grasp carry pose)
    position: {low: [0.24, -0.01, 0.79], high: [0.26, 0.01, 0.81]}
    orientation: [-0.5, 0.5, 0.5, 0.5]
    tolerance: 0.1
  base_gripper_3:
    meaning: the arm holds a bowl in over the base (rim-grasp carry pose)
    position: {low: [0.19, 0.09, 0.84], high: [0.21, 0.11, 0.86]}
    orientation: [-0.2707, -0.6533, 0.6532, 0.2706]
    tolerance: 0.1
  gripper_bowl_1:
    meaning: the open hand on the bowl's rim
    grasp: none
    position: {low: [-0.005, 0.048, 0.07], high: [0.005, 0.058, 0.08]}
    orientation: [0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.15
  gripper_bowl_2:
    meaning: the hand holds the bowl by its rim
    grasp: holding
    position: {low: [-0.005, 0.048, 0.07], high: [0.005, 0.058, 0.08]}
    orientation: [0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.15
  gripper_glass_1:
    meaning: the open hand around the glass at a side grasp
    grasp: none
    position: {low: [0.05, 0.048, 0.025], high: [0.06, 0.058, 0.035]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    tolerance: 0.15
  gripper_glass_2:
    meaning: the hand holds the glass at a side grasp
    grasp: holding
    position: {low: [0.05, 0.048, 0.025], high: [0.06, 0.058, 0.035]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    tolerance: 0.15
  loc_bowl_1:
    meaning: the bowl stands at the goal location (within 1 cm)
    position: {low: [-0.005, -0.005, -0.0003], high: [0.005, 0.005, 0.0032]}
    tolerance: 0.08
  loc_glass_1:
    meaning: the glass stands at the goal location (within 1 cm)
    position: {low: [-0.005, -0.005, -0.0003], high: [0.005, 0.005, 0.0032]}
    tolerance: 0.08
