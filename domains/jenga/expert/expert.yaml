# Hand-coded regions of the Jenga expert model (see domain.pddl for the actions).
# WRITTEN BY domains/jenga/expert_model.py (python -m lamp_pddl.domains.jenga.expert_model); do not edit.
# Positions are the secondary body's centre in the primary's frame (m); orientation is the
# secondary's xyzw quaternion in that frame; tolerance is the orientation's allowed error (rad).
# Geometry (domains/jenga, domains/jenga/structures.py): blocks 0.152 x 0.051 x 0.030 (local x
# length, y width, z height); the table 0.565 x 0.92, its top 0.46 above the floor and 0.23 above
# its centre; the base frame lies on the floor. The goal marker sits at the structure's first
# slot and has no symmetry; loc_block_k are the block poses of the flat test structures relative
# to it (1 mm apart or more: boxes +-1.2 mm, samples +-0.5 mm, 0.2-0.8 mm above the table and
# 0.8 mm more per layer, so that no block is laid into the one below it; the validator accepts
# gaps up to 4 mm and the task 1 cm).
# Grasp (domains/jenga.palm_grasp with a = pi / 2): the palm over the block's top face, the tool
# point 0.0245 m above the block's centre, the fingers (tool z) across the block, within 1 cm of
# its middle. So the base parks with the block across its heading, 0.52-0.78 m ahead (the demos:
# 0.70), and the fingers point ahead: reaching a supply block from the supply's edge of the table,
# the forearm passes over no other block (from the near side it would pass over the front
# column). The marker is ahead along or across the base's heading, so that the block being placed
# lies across it. While driving, the hand is raised 0.80 m above the floor 0.70 m ahead of the
# base (the demos' CLEAR_Z), palm down, fingers ahead.
schema: lamp_pddl.expert/1
domain: jenga
relations:
  base_block_1:
    meaning: a block lying flat on the table in reach in front of the base, across the base's heading
    position: {low: [0.50, -0.08, 0.46], high: [0.80, 0.08, 0.50]}
    sample: {low: [0.55, -0.03, 0.475], high: [0.65, 0.03, 0.475]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.15
  base_loc_1:
    meaning: the goal marker in reach of the base, its x along the base's heading (blocks laid across it come from here)
    position: {low: [0.30, -0.35, 0.44], high: [0.85, 0.35, 0.52]}
    sample: {low: [0.35, -0.30, 0.475], high: [0.80, 0.30, 0.475]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.15
  base_loc_2:
    meaning: the same, its x across the base's heading (blocks laid along it come from here)
    position: {low: [0.30, -0.35, 0.44], high: [0.85, 0.35, 0.52]}
    sample: {low: [0.35, -0.30, 0.475], high: [0.80, 0.30, 0.475]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.15
  base_gripper_1:
    meaning: the arm is tucked (the home pose)
    position: {low: [0.125, 0.137, 0.761], high: [0.145, 0.157, 0.781]}
    orientation: [0.0224, -0.0289, -0.9993, 0.002]
    tolerance: 0.1
  base_gripper_2:
    meaning: the hand is raised 0.80 m high, 0.70 m ahead of the base, palm down, fingers ahead (to drive, empty or holding)
    position: {low: [0.66, -0.04, 0.78], high: [0.74, 0.04, 0.82]}
    sample: {low: [0.69, -0.01, 0.795], high: [0.71, 0.01, 0.805]}
    orientation: [-0.5, 0.5, -0.5, 0.5]
    tolerance: 0.15
  gripper_block_1:
    meaning: the open hand palm down on the block's top face, fingers across it, within 1 cm of its middle
    grasp: none
    position: {low: [-0.012, 0.023, -0.003], high: [0.012, 0.027, 0.003]}
    sample: {low: [-0.01, 0.0245, -0.0005], high: [0.01, 0.025, 0.0005]}
    orientation: [0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.1
  gripper_block_2:
    meaning: the hand holds the block at that grasp
    grasp: holding
    position: {low: [-0.012, 0.023, -0.003], high: [0.012, 0.027, 0.003]}
    sample: {low: [-0.01, 0.0245, -0.0005], high: [0.01, 0.025, 0.0005]}
    orientation: [0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.1
  table_block_1:
    meaning: the block lies flat on the table (any yaw)
    position: {low: [-0.30, -0.47, 0.2440], high: [0.30, 0.47, 0.2490]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    turn: any
    tolerance: 0.1
  base_block_2:
    meaning: a block lying flat on the table in reach in front of the base, along the base's heading, sampled 0.56-0.62 m ahead and a little to the left, where the elbow passes clear of the supply's other rows (for the side grasp and the palm grasps from a table end)
    position: {low: [0.50, -0.08, 0.46], high: [0.85, 0.08, 0.50]}
    sample: {low: [0.56, 0.0, 0.475], high: [0.62, 0.08, 0.475]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.15
  gripper_block_3:
    meaning: the open hand at the side grasp, palm down on the block's top face 3.5 cm from one end, fingers along it to the other end
    grasp: none
    position: {low: [-0.003, 0.023, 0.030], high: [0.003, 0.027, 0.040]}
    sample: {low: [-0.0005, 0.0245, 0.0345], high: [0.0005, 0.025, 0.0355]}
    orientation: [0.5, -0.5, 0.5, 0.5]
    tolerance: 0.1
  gripper_block_4:
    meaning: the hand holds the block at the side grasp
    grasp: holding
    position: {low: [-0.003, 0.023, 0.030], high: [0.003, 0.027, 0.040]}
    sample: {low: [-0.0005, 0.0245, 0.0345], high: [0.0005, 0.025, 0.0355]}
    orientation: [0.5, -0.5, 0.5, 0.5]
    tolerance: 0.1
  table_block_2:
    meaning: the block stands on end on the table (any yaw)
    position: {low: [-0.30, -0.47, 0.3040], high: [0.30, 0.47, 0.3100]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    turn: any
    tolerance: 0.1
  table_block_3:
    meaning: the block stands on end at the staging spot, 23.5 cm from the table's centre towards its near or far side (the table's two halves are alike), a wide face towards that side (a smaller box than table_block_2's, deeper in height, so it wins there)
    position: {low: [0.225, -0.010, 0.3000], high: [0.245, 0.010, 0.3120]}
    sample: {low: [0.233, -0.002, 0.3062], high: [0.237, 0.002, 0.3068]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    tolerance: 0.1
  base_table_1:
    meaning: the base parked facing the table's near or far side, on its middle line, the staging spot 0.645 m ahead (to stand a block there by the palm grasp near one end and take it again by the top grasp)
    position: {low: [0.84, -0.05, 0.22], high: [0.92, 0.05, 0.24]}
    sample: {low: [0.865, -0.015, 0.23], high: [0.895, 0.015, 0.23]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.15
  gripper_block_7:
    meaning: the open hand palm down on the block's top face 5 cm from one end, fingers across it (to stand it at the staging spot, that end up, the hand clear of the table)
    grasp: none
    position: {low: [-0.053, 0.023, -0.003], high: [-0.047, 0.027, 0.003]}
    sample: {low: [-0.0505, 0.0245, -0.0005], high: [-0.0495, 0.025, 0.0005]}
    orientation: [0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.1
  gripper_block_8:
    meaning: the hand holds the block at that grasp
    grasp: holding
    position: {low: [-0.053, 0.023, -0.003], high: [-0.047, 0.027, 0.003]}
    sample: {low: [-0.0505, 0.0245, -0.0005], high: [-0.0495, 0.025, 0.0005]}
    orientation: [0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.1
  gripper_block_5:
    meaning: the open hand at the top grasp of a block on end, palm down on its upper end face, fingers across the end (along the block's width)
    grasp: none
    position: {low: [-0.003, 0.0845, -0.003], high: [0.003, 0.0875, 0.003]}
    sample: {low: [-0.0005, 0.0855, -0.0005], high: [0.0005, 0.0860, 0.0005]}
    orientation: [0.5, -0.5, -0.5, 0.5]
    tolerance: 0.1
  gripper_block_6:
    meaning: the hand holds the block at the top grasp
    grasp: holding
    position: {low: [-0.003, 0.0845, -0.003], high: [0.003, 0.0875, 0.003]}
    sample: {low: [-0.0005, 0.0855, -0.0005], high: [0.0005, 0.0860, 0.0005]}
    orientation: [0.5, -0.5, -0.5, 0.5]
    tolerance: 0.1
  base_loc_3:
    meaning: the goal marker in reach of the base, lying flat, the base heading along its -x axis
    position: {low: [0.3000, -0.3500, 0.4400], high: [0.8500, 0.3500, 0.5200]}
    sample: {low: [0.3500, -0.3000, 0.4750], high: [0.8000, 0.3000, 0.4750]}
    orientation: [0.00000000, 0.00000000, 1.00000000, 0.00000000]
    tolerance: 0.15
  base_loc_4:
    meaning: the goal marker in reach of the base, on end, the base heading along its -y axis
    position: {low: [0.3000, -0.3500, 0.5200], high: [0.8500, 0.3500, 0.5600]}
    sample: {low: [0.3500, -0.3000, 0.5360], high: [0.8000, 0.3000, 0.5360]}
    orientation: [0.50000000, -0.50000000, 0.50000000, 0.50000000]
    tolerance: 0.15
  base_loc_5:
    meaning: the goal marker in reach of the base, on end, the base heading along its -y axis (outside the ring, facing its centre)
    position: {low: [0.8200, -0.2640, 0.5200], high: [1.3000, 0.1500, 0.5600]}
    sample: {low: [1.0400, -0.0870, 0.5360], high: [1.2000, -0.0270, 0.5360]}
    orientation: [0.50000000, -0.50000000, 0.50000000, 0.50000000]
    tolerance: 0.15
  base_loc_6:
    meaning: the goal marker in reach of the base, on end, the base heading along (0.000, -0.500, -0.866) in its frame (outside the ring, facing its centre)
    position: {low: [0.6906, -0.3741, 0.5200], high: [1.1707, 0.0400, 0.5600]}
    sample: {low: [0.9107, -0.1970, 0.5360], high: [1.0707, -0.1370, 0.5360]}
    orientation: [0.18301503, -0.68301208, 0.18301503, 0.68301208]
    tolerance: 0.15
  base_loc_7:
    meaning: the goal marker in reach of the base, on end, the base heading along (0.000, -0.500, 0.866) in its frame (outside the ring, facing its centre)
    position: {low: [0.7894, -0.0970, 0.5200], high: [1.2694, 0.3171, 0.5600]}
    sample: {low: [1.0094, 0.0800, 0.5360], high: [1.1694, 0.1400, 0.5360]}
    orientation: [0.68301208, -0.18301503, 0.68301208, 0.18301503]
    tolerance: 0.15
  base_loc_8:
    meaning: the goal marker in reach of the base, on end, the base heading along its -z axis
    position: {low: [0.3000, -0.3500, 0.5200], high: [0.8500, 0.3500, 0.5600]}
    sample: {low: [0.3500, -0.3000, 0.5360], high: [0.8000, 0.3000, 0.5360]}
    orientation: [0.00000000, -0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.15
  base_loc_9:
    meaning: the goal marker in reach of the base, on end, the base heading along its +z axis
    position: {low: [0.3000, -0.3500, 0.5200], high: [0.8500, 0.3500, 0.5600]}
    sample: {low: [0.3500, -0.3000, 0.5360], high: [0.8000, 0.3000, 0.5360]}
    orientation: [0.70710678, 0.00000000, 0.70710678, 0.00000000]
    tolerance: 0.15
  base_loc_10:
    meaning: the goal marker in reach of the base, on end, the base heading along (0.000, 0.500, -0.866) in its frame (outside the ring, facing its centre)
    position: {low: [0.5306, -0.3171, 0.5200], high: [1.0107, 0.0970, 0.5600]}
    sample: {low: [0.7507, -0.1401, 0.5360], high: [0.9107, -0.0801, 0.5360]}
    orientation: [-0.18301503, -0.68301208, -0.18301503, 0.68301208]
    tolerance: 0.15
  base_loc_11:
    meaning: the goal marker in reach of the base, on end, the base heading along (0.000, 0.500, 0.866) in its frame (outside the ring, facing its centre)
    position: {low: [0.6294, -0.0400, 0.5200], high: [1.1094, 0.3741, 0.5600]}
    sample: {low: [0.8494, 0.1371, 0.5360], high: [1.0094, 0.1971, 0.5360]}
    orientation: [-0.68301208, -0.18301503, -0.68301208, 0.18301503]
    tolerance: 0.15
  base_loc_12:
    meaning: the goal marker in reach of the base, lying flat, the base heading along its +y axis
    position: {low: [0.3000, -0.3500, 0.4400], high: [0.8500, 0.3500, 0.5200]}
    sample: {low: [0.3500, -0.3000, 0.4750], high: [0.8000, 0.3000, 0.4750]}
    orientation: [0.00000000, 0.00000000, -0.70710678, 0.70710678]
    tolerance: 0.15
  base_loc_13:
    meaning: the goal marker in reach of the base, on end, the base heading along its +y axis
    position: {low: [0.3000, -0.3500, 0.5200], high: [0.8500, 0.3500, 0.5600]}
    sample: {low: [0.3500, -0.3000, 0.5360], high: [0.8000, 0.3000, 0.5360]}
    orientation: [-0.50000000, -0.50000000, -0.50000000, 0.50000000]
    tolerance: 0.15
  base_loc_14:
    meaning: the goal marker in reach of the base, on end, the base heading along its +y axis (outside the ring, facing its centre)
    position: {low: [0.5000, -0.1500, 0.5200], high: [0.9800, 0.2640, 0.5600]}
    sample: {low: [0.7200, 0.0270, 0.5360], high: [0.8800, 0.0870, 0.5360]}
    orientation: [-0.50000000, -0.50000000, -0.50000000, 0.50000000]
    tolerance: 0.15
  loc_block_1:
    meaning: the block stands on end (the marker on end) or lies flat (the marker lying flat) or stands on end (the marker on end) at a place of level 0, (0.000, 0.000, 0.000) m from the marker
    position: {low: [-0.0020, -0.0012, -0.0020], high: [0.0030, 0.0012, 0.0030]}
    sample: {low: [0.0002, -0.0005, 0.0002], high: [0.0005, 0.0005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_2:
    meaning: a slot of layer 0, (0.154, 0.000) m from the marker, along it
    position: {low: [0.1528, -0.0012, -0.0020], high: [0.1552, 0.0012, 0.0030]}
    sample: {low: [0.1535, -0.0005, 0.0002], high: [0.1545, 0.0005, 0.0008]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_3:
    meaning: a slot of layer 0, (0.308, 0.000) m from the marker, along it
    position: {low: [0.3068, -0.0012, -0.0020], high: [0.3092, 0.0012, 0.0030]}
    sample: {low: [0.3075, -0.0005, 0.0002], high: [0.3085, 0.0005, 0.0008]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_4:
    meaning: a slot of layer 0, (0.000, 0.052) m from the marker, along it
    position: {low: [-0.0012, 0.0508, -0.0020], high: [0.0012, 0.0532, 0.0030]}
    sample: {low: [-0.0005, 0.0515, 0.0002], high: [0.0005, 0.0525, 0.0008]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_5:
    meaning: a slot of layer 0, (0.000, 0.055) m from the marker, along it
    position: {low: [-0.0012, 0.0538, -0.0020], high: [0.0012, 0.0562, 0.0030]}
    sample: {low: [-0.0005, 0.0545, 0.0002], high: [0.0005, 0.0555, 0.0008]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_6:
    meaning: a slot of layer 0, (0.000, 0.104) m from the marker, along it
    position: {low: [-0.0012, 0.1028, -0.0020], high: [0.0012, 0.1052, 0.0030]}
    sample: {low: [-0.0005, 0.1035, 0.0002], high: [0.0005, 0.1045, 0.0008]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_7:
    meaning: a slot of layer 0, (0.000, 0.110) m from the marker, along it
    position: {low: [-0.0012, 0.1088, -0.0020], high: [0.0012, 0.1112, 0.0030]}
    sample: {low: [-0.0005, 0.1095, 0.0002], high: [0.0005, 0.1105, 0.0008]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_8:
    meaning: a slot of layer 1, (0.000, 0.000) m from the marker, along it
    position: {low: [-0.0012, -0.0012, 0.0280], high: [0.0012, 0.0012, 0.0338]}
    sample: {low: [-0.0005, -0.0005, 0.0310], high: [0.0005, 0.0005, 0.0316]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_9:
    meaning: a slot of layer 1, (0.000, 0.000) m from the marker, across it
    position: {low: [-0.0012, -0.0012, 0.0280], high: [0.0012, 0.0012, 0.0338]}
    sample: {low: [-0.0005, -0.0005, 0.0310], high: [0.0005, 0.0005, 0.0316]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_10:
    meaning: a slot of layer 1, (0.077, 0.000) m from the marker, along it
    position: {low: [0.0758, -0.0012, 0.0280], high: [0.0782, 0.0012, 0.0338]}
    sample: {low: [0.0765, -0.0005, 0.0310], high: [0.0775, 0.0005, 0.0316]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_11:
    meaning: a slot of layer 1, (0.154, 0.000) m from the marker, along it
    position: {low: [0.1528, -0.0012, 0.0280], high: [0.1552, 0.0012, 0.0338]}
    sample: {low: [0.1535, -0.0005, 0.0310], high: [0.1545, 0.0005, 0.0316]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_12:
    meaning: a slot of layer 1, (0.231, 0.000) m from the marker, along it
    position: {low: [0.2298, -0.0012, 0.0280], high: [0.2322, 0.0012, 0.0338]}
    sample: {low: [0.2305, -0.0005, 0.0310], high: [0.2315, 0.0005, 0.0316]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_13:
    meaning: a slot of layer 1, (0.308, 0.000) m from the marker, along it
    position: {low: [0.3068, -0.0012, 0.0280], high: [0.3092, 0.0012, 0.0338]}
    sample: {low: [0.3075, -0.0005, 0.0310], high: [0.3085, 0.0005, 0.0316]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_14:
    meaning: a slot of layer 1, (0.000, 0.028) m from the marker, along it
    position: {low: [-0.0012, 0.0263, 0.0280], high: [0.0012, 0.0287, 0.0338]}
    sample: {low: [-0.0005, 0.0270, 0.0310], high: [0.0005, 0.0280, 0.0316]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_15:
    meaning: a slot of layer 1, (-0.052, 0.052) m from the marker, across it
    position: {low: [-0.0532, 0.0508, 0.0280], high: [-0.0508, 0.0532, 0.0338]}
    sample: {low: [-0.0525, 0.0515, 0.0310], high: [-0.0515, 0.0525, 0.0316]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_16:
    meaning: a slot of layer 1, (0.000, 0.052) m from the marker, across it
    position: {low: [-0.0012, 0.0508, 0.0280], high: [0.0012, 0.0532, 0.0338]}
    sample: {low: [-0.0005, 0.0515, 0.0310], high: [0.0005, 0.0525, 0.0316]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_17:
    meaning: a slot of layer 1, (0.052, 0.052) m from the marker, across it
    position: {low: [0.0508, 0.0508, 0.0280], high: [0.0532, 0.0532, 0.0338]}
    sample: {low: [0.0515, 0.0515, 0.0310], high: [0.0525, 0.0525, 0.0316]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_18:
    meaning: a slot of layer 1, (0.000, 0.083) m from the marker, along it
    position: {low: [-0.0012, 0.0813, 0.0280], high: [0.0012, 0.0837, 0.0338]}
    sample: {low: [-0.0005, 0.0820, 0.0310], high: [0.0005, 0.0830, 0.0316]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_19:
    meaning: a slot of layer 2, (0.000, 0.000) m from the marker, along it
    position: {low: [-0.0012, -0.0012, 0.0580], high: [0.0012, 0.0012, 0.0646]}
    sample: {low: [-0.0005, -0.0005, 0.0618], high: [0.0005, 0.0005, 0.0624]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_20:
    meaning: a slot of layer 2, (0.154, 0.000) m from the marker, along it
    position: {low: [0.1528, -0.0012, 0.0580], high: [0.1552, 0.0012, 0.0646]}
    sample: {low: [0.1535, -0.0005, 0.0618], high: [0.1545, 0.0005, 0.0624]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_21:
    meaning: a slot of layer 2, (0.308, 0.000) m from the marker, along it
    position: {low: [0.3068, -0.0012, 0.0580], high: [0.3092, 0.0012, 0.0646]}
    sample: {low: [0.3075, -0.0005, 0.0618], high: [0.3085, 0.0005, 0.0624]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_22:
    meaning: a slot of layer 2, (0.000, 0.052) m from the marker, along it
    position: {low: [-0.0012, 0.0508, 0.0580], high: [0.0012, 0.0532, 0.0646]}
    sample: {low: [-0.0005, 0.0515, 0.0618], high: [0.0005, 0.0525, 0.0624]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_23:
    meaning: a slot of layer 2, (0.000, 0.055) m from the marker, along it
    position: {low: [-0.0012, 0.0538, 0.0580], high: [0.0012, 0.0562, 0.0646]}
    sample: {low: [-0.0005, 0.0545, 0.0618], high: [0.0005, 0.0555, 0.0624]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_24:
    meaning: a slot of layer 2, (0.000, 0.104) m from the marker, along it
    position: {low: [-0.0012, 0.1028, 0.0580], high: [0.0012, 0.1052, 0.0646]}
    sample: {low: [-0.0005, 0.1035, 0.0618], high: [0.0005, 0.1045, 0.0624]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_25:
    meaning: a slot of layer 3, (0.000, 0.000) m from the marker, along it
    position: {low: [-0.0012, -0.0012, 0.0880], high: [0.0012, 0.0012, 0.0954]}
    sample: {low: [-0.0005, -0.0005, 0.0926], high: [0.0005, 0.0005, 0.0932]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_26:
    meaning: a slot of layer 3, (0.000, 0.000) m from the marker, across it
    position: {low: [-0.0012, -0.0012, 0.0880], high: [0.0012, 0.0012, 0.0954]}
    sample: {low: [-0.0005, -0.0005, 0.0926], high: [0.0005, 0.0005, 0.0932]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_27:
    meaning: a slot of layer 3, (-0.052, 0.052) m from the marker, across it
    position: {low: [-0.0532, 0.0508, 0.0880], high: [-0.0508, 0.0532, 0.0954]}
    sample: {low: [-0.0525, 0.0515, 0.0926], high: [-0.0515, 0.0525, 0.0932]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_28:
    meaning: a slot of layer 3, (0.000, 0.052) m from the marker, across it
    position: {low: [-0.0012, 0.0508, 0.0880], high: [0.0012, 0.0532, 0.0954]}
    sample: {low: [-0.0005, 0.0515, 0.0926], high: [0.0005, 0.0525, 0.0932]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_29:
    meaning: a slot of layer 3, (0.052, 0.052) m from the marker, across it
    position: {low: [0.0508, 0.0508, 0.0880], high: [0.0532, 0.0532, 0.0954]}
    sample: {low: [0.0515, 0.0515, 0.0926], high: [0.0525, 0.0525, 0.0932]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_30:
    meaning: a slot of layer 4, (0.000, 0.000) m from the marker, along it
    position: {low: [-0.0012, -0.0012, 0.1180], high: [0.0012, 0.0012, 0.1262]}
    sample: {low: [-0.0005, -0.0005, 0.1234], high: [0.0005, 0.0005, 0.1240]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_31:
    meaning: a slot of layer 4, (0.000, 0.052) m from the marker, along it
    position: {low: [-0.0012, 0.0508, 0.1180], high: [0.0012, 0.0532, 0.1262]}
    sample: {low: [-0.0005, 0.0515, 0.1234], high: [0.0005, 0.0525, 0.1240]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_32:
    meaning: a slot of layer 4, (0.000, 0.104) m from the marker, along it
    position: {low: [-0.0012, 0.1028, 0.1180], high: [0.0012, 0.1052, 0.1262]}
    sample: {low: [-0.0005, 0.1035, 0.1234], high: [0.0005, 0.1045, 0.1240]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_33:
    meaning: a slot of layer 5, (0.000, 0.000) m from the marker, across it
    position: {low: [-0.0012, -0.0012, 0.1480], high: [0.0012, 0.0012, 0.1570]}
    sample: {low: [-0.0005, -0.0005, 0.1542], high: [0.0005, 0.0005, 0.1548]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_34:
    meaning: a slot of layer 5, (-0.052, 0.052) m from the marker, across it
    position: {low: [-0.0532, 0.0508, 0.1480], high: [-0.0508, 0.0532, 0.1570]}
    sample: {low: [-0.0525, 0.0515, 0.1542], high: [-0.0515, 0.0525, 0.1548]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_35:
    meaning: a slot of layer 5, (0.000, 0.052) m from the marker, across it
    position: {low: [-0.0012, 0.0508, 0.1480], high: [0.0012, 0.0532, 0.1570]}
    sample: {low: [-0.0005, 0.0515, 0.1542], high: [0.0005, 0.0525, 0.1548]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_36:
    meaning: a slot of layer 5, (0.052, 0.052) m from the marker, across it
    position: {low: [0.0508, 0.0508, 0.1480], high: [0.0532, 0.0532, 0.1570]}
    sample: {low: [0.0515, 0.0515, 0.1542], high: [0.0525, 0.0525, 0.1548]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_37:
    meaning: a slot of layer 6, (0.000, 0.000) m from the marker, along it
    position: {low: [-0.0012, -0.0012, 0.1780], high: [0.0012, 0.0012, 0.1878]}
    sample: {low: [-0.0005, -0.0005, 0.1850], high: [0.0005, 0.0005, 0.1856]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_38:
    meaning: a slot of layer 6, (0.000, 0.052) m from the marker, along it
    position: {low: [-0.0012, 0.0508, 0.1780], high: [0.0012, 0.0532, 0.1878]}
    sample: {low: [-0.0005, 0.0515, 0.1850], high: [0.0005, 0.0525, 0.1856]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_39:
    meaning: a slot of layer 6, (0.000, 0.104) m from the marker, along it
    position: {low: [-0.0012, 0.1028, 0.1780], high: [0.0012, 0.1052, 0.1878]}
    sample: {low: [-0.0005, 0.1035, 0.1850], high: [0.0005, 0.1045, 0.1856]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_block_40:
    meaning: a slot of layer 7, (-0.052, 0.052) m from the marker, across it
    position: {low: [-0.0532, 0.0508, 0.2080], high: [-0.0508, 0.0532, 0.2186]}
    sample: {low: [-0.0525, 0.0515, 0.2158], high: [-0.0515, 0.0525, 0.2164]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_41:
    meaning: a slot of layer 7, (0.000, 0.052) m from the marker, across it
    position: {low: [-0.0012, 0.0508, 0.2080], high: [0.0012, 0.0532, 0.2186]}
    sample: {low: [-0.0005, 0.0515, 0.2158], high: [0.0005, 0.0525, 0.2164]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_42:
    meaning: a slot of layer 7, (0.052, 0.052) m from the marker, across it
    position: {low: [0.0508, 0.0508, 0.2080], high: [0.0532, 0.0532, 0.2186]}
    sample: {low: [0.0515, 0.0515, 0.2158], high: [0.0525, 0.0525, 0.2164]}
    orientation: [0.0, 0.0, 0.70710678, 0.70710678]
    tolerance: 0.05
  loc_block_43:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, -0.340, -0.114) m from the marker
    position: {low: [-0.0020, -0.3412, -0.1152], high: [0.0030, -0.3388, -0.1128]}
    sample: {low: [0.0002, -0.3405, -0.1145], high: [0.0008, -0.3395, -0.1135]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_44:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, -0.340, 0.000) m from the marker
    position: {low: [-0.0020, -0.3412, -0.0012], high: [0.0030, -0.3388, 0.0012]}
    sample: {low: [0.0002, -0.3405, -0.0005], high: [0.0008, -0.3395, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_45:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, -0.170, -0.114) m from the marker
    position: {low: [-0.0020, -0.1712, -0.1152], high: [0.0030, -0.1688, -0.1128]}
    sample: {low: [0.0002, -0.1705, -0.1145], high: [0.0008, -0.1695, -0.1135]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_46:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, -0.170, 0.000) m from the marker
    position: {low: [-0.0020, -0.1712, -0.0012], high: [0.0030, -0.1688, 0.0012]}
    sample: {low: [0.0002, -0.1705, -0.0005], high: [0.0008, -0.1695, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_47:
    meaning: the block stands on end (the marker lying flat) at a place of level 2, (0.000, -0.005, 0.121) m from the marker
    position: {low: [-0.0012, -0.0062, 0.1190], high: [0.0012, -0.0038, 0.1256]}
    sample: {low: [-0.0005, -0.0055, 0.1228], high: [0.0005, -0.0045, 0.1234]}
    orientation: [-0.50000000, -0.50000000, -0.50000000, 0.50000000]
    tolerance: 0.05
  loc_block_48:
    meaning: the block stands on end (the marker on end) or stands on end (the marker on end) at a place of level 0, (0.000, 0.000, -0.114) m from the marker
    position: {low: [-0.0020, -0.0012, -0.1152], high: [0.0030, 0.0012, -0.1128]}
    sample: {low: [0.0002, -0.0005, -0.1145], high: [0.0008, 0.0005, -0.1135]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_49:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.031, -0.167) m from the marker
    position: {low: [-0.0020, 0.0294, -0.1683], high: [0.0030, 0.0318, -0.1659]}
    sample: {low: [0.0002, 0.0301, -0.1676], high: [0.0008, 0.0311, -0.1666]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_50:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.031, 0.053) m from the marker
    position: {low: [-0.0020, 0.0294, 0.0519], high: [0.0030, 0.0318, 0.0543]}
    sample: {low: [0.0002, 0.0301, 0.0526], high: [0.0008, 0.0311, 0.0536]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_51:
    meaning: the block stands on end (the marker lying flat) at a place of level 2, (0.000, 0.109, 0.121) m from the marker
    position: {low: [-0.0012, 0.1078, 0.1190], high: [0.0012, 0.1102, 0.1256]}
    sample: {low: [-0.0005, 0.1085, 0.1228], high: [0.0005, 0.1095, 0.1234]}
    orientation: [-0.50000000, -0.50000000, -0.50000000, 0.50000000]
    tolerance: 0.05
  loc_block_52:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.129, -0.224) m from the marker
    position: {low: [-0.0020, 0.1282, -0.2253], high: [0.0030, 0.1306, -0.2229]}
    sample: {low: [0.0002, 0.1289, -0.2246], high: [0.0008, 0.1299, -0.2236]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_53:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.129, 0.110) m from the marker
    position: {low: [-0.0020, 0.1282, 0.1089], high: [0.0030, 0.1306, 0.1113]}
    sample: {low: [0.0002, 0.1289, 0.1096], high: [0.0008, 0.1299, 0.1106]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_54:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.140, -0.114) m from the marker
    position: {low: [-0.0020, 0.1388, -0.1152], high: [0.0030, 0.1412, -0.1128]}
    sample: {low: [0.0002, 0.1395, -0.1145], high: [0.0008, 0.1405, -0.1135]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_55:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.140, 0.000) m from the marker
    position: {low: [-0.0020, 0.1388, -0.0012], high: [0.0030, 0.1412, 0.0012]}
    sample: {low: [0.0002, 0.1395, -0.0005], high: [0.0008, 0.1405, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_56:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.191, -0.224) m from the marker
    position: {low: [-0.0020, 0.1894, -0.2253], high: [0.0030, 0.1918, -0.2229]}
    sample: {low: [0.0002, 0.1901, -0.2246], high: [0.0008, 0.1911, -0.2236]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_57:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.191, 0.110) m from the marker
    position: {low: [-0.0020, 0.1894, 0.1089], high: [0.0030, 0.1918, 0.1113]}
    sample: {low: [0.0002, 0.1901, 0.1096], high: [0.0008, 0.1911, 0.1106]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_58:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.289, -0.167) m from the marker
    position: {low: [-0.0020, 0.2882, -0.1683], high: [0.0030, 0.2906, -0.1659]}
    sample: {low: [0.0002, 0.2889, -0.1676], high: [0.0008, 0.2899, -0.1666]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_59:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.289, 0.053) m from the marker
    position: {low: [-0.0020, 0.2882, 0.0519], high: [0.0030, 0.2906, 0.0543]}
    sample: {low: [0.0002, 0.2889, 0.0526], high: [0.0008, 0.2899, 0.0536]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_block_60:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.320, -0.114) m from the marker
    position: {low: [-0.0020, 0.3188, -0.1152], high: [0.0030, 0.3212, -0.1128]}
    sample: {low: [0.0002, 0.3195, -0.1145], high: [0.0008, 0.3205, -0.1135]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_61:
    meaning: the block stands on end (the marker on end) at a place of level 0, (0.000, 0.320, 0.000) m from the marker
    position: {low: [-0.0020, 0.3188, -0.0012], high: [0.0030, 0.3212, 0.0012]}
    sample: {low: [0.0002, 0.3195, -0.0005], high: [0.0008, 0.3205, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_62:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, -0.340, -0.057) m from the marker
    position: {low: [0.0890, -0.3412, -0.0582], high: [0.0948, -0.3388, -0.0558]}
    sample: {low: [0.0920, -0.3405, -0.0575], high: [0.0926, -0.3395, -0.0565]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_block_63:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, -0.170, -0.057) m from the marker
    position: {low: [0.0890, -0.1712, -0.0582], high: [0.0948, -0.1688, -0.0558]}
    sample: {low: [0.0920, -0.1705, -0.0575], high: [0.0926, -0.1695, -0.0565]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_block_64:
    meaning: the block lies flat (the marker on end) or lies flat (the marker on end) at a place of level 1, (0.091, 0.000, -0.057) m from the marker
    position: {low: [0.0890, -0.0012, -0.0582], high: [0.0948, 0.0012, -0.0558]}
    sample: {low: [0.0920, -0.0005, -0.0575], high: [0.0926, 0.0005, -0.0565]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_block_65:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, 0.080, -0.196) m from the marker
    position: {low: [0.0890, 0.0788, -0.1968], high: [0.0948, 0.0812, -0.1944]}
    sample: {low: [0.0920, 0.0795, -0.1961], high: [0.0926, 0.0805, -0.1951]}
    orientation: [0.35354561, 0.61237693, 0.35354561, 0.61237693]
    tolerance: 0.05
  loc_block_66:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, 0.080, 0.082) m from the marker
    position: {low: [0.0890, 0.0788, 0.0804], high: [0.0948, 0.0812, 0.0828]}
    sample: {low: [0.0920, 0.0795, 0.0811], high: [0.0926, 0.0805, 0.0821]}
    orientation: [0.61237693, 0.35354561, 0.61237693, 0.35354561]
    tolerance: 0.05
  loc_block_67:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, 0.140, -0.057) m from the marker
    position: {low: [0.0890, 0.1388, -0.0582], high: [0.0948, 0.1412, -0.0558]}
    sample: {low: [0.0920, 0.1395, -0.0575], high: [0.0926, 0.1405, -0.0565]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_block_68:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, 0.240, -0.196) m from the marker
    position: {low: [0.0890, 0.2388, -0.1968], high: [0.0948, 0.2412, -0.1944]}
    sample: {low: [0.0920, 0.2395, -0.1961], high: [0.0926, 0.2405, -0.1951]}
    orientation: [0.61237693, 0.35354561, 0.61237693, 0.35354561]
    tolerance: 0.05
  loc_block_69:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, 0.240, 0.082) m from the marker
    position: {low: [0.0890, 0.2388, 0.0804], high: [0.0948, 0.2412, 0.0828]}
    sample: {low: [0.0920, 0.2395, 0.0811], high: [0.0926, 0.2405, 0.0821]}
    orientation: [0.35354561, 0.61237693, 0.35354561, 0.61237693]
    tolerance: 0.05
  loc_block_70:
    meaning: the block lies flat (the marker on end) at a place of level 1, (0.091, 0.320, -0.057) m from the marker
    position: {low: [0.0890, 0.3188, -0.0582], high: [0.0948, 0.3212, -0.0558]}
    sample: {low: [0.0920, 0.3195, -0.0575], high: [0.0926, 0.3205, -0.0565]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_block_71:
    meaning: the block stands on end (the marker on end) at a place of level 2, (0.182, 0.000, -0.114) m from the marker
    position: {low: [0.1800, -0.0012, -0.1152], high: [0.1866, 0.0012, -0.1128]}
    sample: {low: [0.1838, -0.0005, -0.1145], high: [0.1844, 0.0005, -0.1135]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_72:
    meaning: the block stands on end (the marker on end) at a place of level 2, (0.182, 0.000, 0.000) m from the marker
    position: {low: [0.1800, -0.0012, -0.0012], high: [0.1866, 0.0012, 0.0012]}
    sample: {low: [0.1838, -0.0005, -0.0005], high: [0.1844, 0.0005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_block_73:
    meaning: the block lies flat (the marker on end) at a place of level 3, (0.273, 0.000, -0.057) m from the marker
    position: {low: [0.2710, -0.0012, -0.0582], high: [0.2784, 0.0012, -0.0558]}
    sample: {low: [0.2756, -0.0005, -0.0575], high: [0.2762, 0.0005, -0.0565]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
