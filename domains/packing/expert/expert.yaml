# Hand-coded regions of the Box Packing expert model (see domain.pddl for the actions).
# Positions are the secondary body's centre in the primary's frame (m); orientation is the
# secondary's xyzw quaternion in that frame; tolerance is the orientation's allowed error (rad).
# Geometry (domains/packing): cans r 0.0325 h 0.15; the box's cavity 0.15 x 0.15 with a 0.01 floor,
# tray 0.11 high (centre 0.055 above the floor's bottom); table top 0.025 above the table's centre;
# the tool point sits 0.015 below the can's top, hand pointing down.
schema: lamp_pddl.expert/1
domain: packing
relations:
  gripper_can_1:
    meaning: the open hand at a top grasp of the can
    grasp: none
    position: {low: [-0.002, -0.002, 0.058], high: [0.002, 0.002, 0.062]}
    orientation: [1.0, 0.0, 0.0, 0.0]
    tolerance: 0.05
  gripper_can_2:
    meaning: the hand holds the can at a top grasp
    grasp: holding
    position: {low: [-0.002, -0.002, 0.058], high: [0.002, 0.002, 0.062]}
    orientation: [1.0, 0.0, 0.0, 0.0]
    tolerance: 0.05
  table_can_1:
    meaning: the can stands upright on the table top
    position: {low: [-0.41, -0.41, 0.0995], high: [0.41, 0.41, 0.1005]}
    tolerance: 0.05
  box_can_1:
    meaning: the can stands upright on the floor of the box's cavity
    position: {low: [-0.042, -0.042, 0.0295], high: [0.042, 0.042, 0.0305]}
    tolerance: 0.05
