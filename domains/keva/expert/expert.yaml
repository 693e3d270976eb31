# Hand-coded regions of the Keva expert model (see domain.pddl for the actions).
# WRITTEN BY domains/keva/expert_model.py (python -m lamp_pddl.domains.keva.expert_model); do not edit.
# Positions are the secondary body's centre in the primary's frame (m); orientation is the
# secondary's xyzw quaternion in that frame; tolerance is the orientation's allowed error (rad).
# Geometry (domains/keva/structures.py): planks 0.117 x 0.023 x 0.0078 (local x length, y width,
# z thickness); the table top is 0.025 above the table's centre. The goal marker sits at the
# structure's first slot (a plank's pose) and has no symmetry; loc_plank_k are the plank poses of
# the test structures, relative to it (boxes +-1.8 mm across the
# vertical, samples +-0.5 mm, 0.2-0.8 mm above the nominal pose and 0.8 mm more per level, so
# that no plank is put into the one under it; the validator accepts gaps up to 4 mm).
# Grasps (domains/keva: face_grasp, top_grasp, edge_grasp): the tool point 1.65-1.8 cm off the
# grasped face.
# A plank is picked from the table by a face grasp 3 cm off its centre (UPRIGHT_OFFSET) and laid
# flat from above, or stood on end in a staging corner of the table (0.37-0.43 m from its centre
# along one side, 0.30-0.43 m along the other; the square table looks the same turned by 90
# degrees, so its relations are stated in the folded sector and hold at all four corners, two of
# which, beside the arm's base, are in reach; the build area and the supply are nearer the
# centre, the stonehenge's legs 0.35 m from it); it is taken again at once in a top grasp (the
# hand over its upper end, fingers across its width) and goes to its slot: a hand holding a leg
# from the side would span 0.2 m across the face, into the neighbouring pi 0.1 m away. A plank
# going on edge is taken again over its long edge instead (fingers across its thickness).
schema: lamp_pddl.expert/1
domain: keva
relations:
  gripper_plank_1:
    meaning: the open hand at a face grasp of the plank, 3 cm from its centre
    grasp: none
    position: {low: [0.024, -0.003, 0.0199], high: [0.036, 0.003, 0.0224]}
    sample: {low: [0.0295, -0.0005, 0.0205], high: [0.0305, 0.0005, 0.0212]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.08
  gripper_plank_2:
    meaning: the hand holds the plank at that face grasp
    grasp: holding
    position: {low: [0.024, -0.003, 0.0199], high: [0.036, 0.003, 0.0224]}
    sample: {low: [0.0295, -0.0005, 0.0205], high: [0.0305, 0.0005, 0.0212]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.08
  gripper_plank_3:
    meaning: the open hand at a top grasp of the plank (over its end, pointing along its length, fingers across its thickness)
    grasp: none
    position: {low: [-0.003, -0.003, 0.0740], high: [0.003, 0.003, 0.0775]}
    sample: {low: [-0.0005, -0.0005, 0.0752], high: [0.0005, 0.0005, 0.0760]}
    orientation: [-0.5, 0.5, 0.5, 0.5]
    tolerance: 0.08
  gripper_plank_4:
    meaning: the hand holds the plank at that top grasp
    grasp: holding
    position: {low: [-0.003, -0.003, 0.0740], high: [0.003, 0.003, 0.0775]}
    sample: {low: [-0.0005, -0.0005, 0.0752], high: [0.0005, 0.0005, 0.0760]}
    orientation: [-0.5, 0.5, 0.5, 0.5]
    tolerance: 0.08
  gripper_plank_5:
    meaning: the open hand at an edge grasp of the plank (over its long edge, 3 cm from its centre, fingers across its thickness)
    grasp: none
    position: {low: [-0.036, -0.003, 0.0269], high: [-0.024, 0.003, 0.0305]}
    sample: {low: [-0.0305, -0.0005, 0.0283], high: [-0.0295, 0.0005, 0.0290]}
    orientation: [-0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.08
  gripper_plank_6:
    meaning: the hand holds the plank at that edge grasp
    grasp: holding
    position: {low: [-0.036, -0.003, 0.0269], high: [-0.024, 0.003, 0.0305]}
    sample: {low: [-0.0305, -0.0005, 0.0283], high: [-0.0295, 0.0005, 0.0290]}
    orientation: [-0.70710678, 0.0, 0.0, 0.70710678]
    tolerance: 0.08
  table_plank_1:
    meaning: the plank lies flat on the table (any yaw)
    position: {low: [-0.42, -0.42, 0.0279], high: [0.42, 0.42, 0.0325]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    turn: any
    tolerance: 0.1
  table_plank_2:
    meaning: the plank stands on end on the table, not near its edge (any yaw)
    position: {low: [-0.42, -0.42, 0.0825], high: [0.365, 0.42, 0.0855]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    turn: any
    tolerance: 0.1
  table_plank_3:
    meaning: the plank stands on end in a staging corner of the table (any yaw)
    position: {low: [0.37, 0.30, 0.0825], high: [0.43, 0.43, 0.0855]}
    sample: {low: [0.37, 0.30, 0.0837], high: [0.43, 0.43, 0.0843]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    turn: any
    tolerance: 0.1
  table_plank_4:
    meaning: the plank stands on its long edge on the table (any yaw)
    position: {low: [-0.42, -0.42, 0.0355], high: [0.42, 0.42, 0.0400]}
    orientation: [0.70710678, 0.0, 0.0, 0.70710678]
    turn: any
    tolerance: 0.1
  loc_plank_1:
    meaning: the plank stands on edge at a slot of level 0, (-0.150, 0.000, 0.000) m from the marker
    position: {low: [-0.1518, -0.0015, -0.0018], high: [-0.1482, 0.0030, 0.0018]}
    sample: {low: [-0.1505, 0.0002, -0.0005], high: [-0.1495, 0.0008, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_2:
    meaning: the plank stands on edge at a slot of level 0, (-0.150, 0.000, 0.100) m from the marker
    position: {low: [-0.1518, -0.0015, 0.0982], high: [-0.1482, 0.0030, 0.1018]}
    sample: {low: [-0.1505, 0.0002, 0.0995], high: [-0.1495, 0.0008, 0.1005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_3:
    meaning: the plank lies flat at a slot of level 1, (-0.150, 0.015, 0.050) m from the marker
    position: {low: [-0.1518, 0.0139, 0.0482], high: [-0.1482, 0.0192, 0.0518]}
    sample: {low: [-0.1505, 0.0164, 0.0495], high: [-0.1495, 0.0170, 0.0505]}
    orientation: [-0.50000000, -0.50000000, -0.50000000, 0.50000000]
    tolerance: 0.05
  loc_plank_4:
    meaning: the plank lies flat at a slot of level 0, (-0.073, 0.073, 0.000) m from the marker
    position: {low: [-0.0748, 0.0712, -0.0015], high: [-0.0712, 0.0748, 0.0030]}
    sample: {low: [-0.0735, 0.0725, 0.0002], high: [-0.0725, 0.0735, 0.0008]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_5:
    meaning: the plank lies flat at a slot of level 0, (-0.051, 0.185, 0.000) m from the marker
    position: {low: [-0.0528, 0.1837, -0.0015], high: [-0.0492, 0.1873, 0.0030]}
    sample: {low: [-0.0515, 0.1850, 0.0002], high: [-0.0505, 0.1860, 0.0008]}
    orientation: [0.92389150, 0.38265454, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_6:
    meaning: the plank lies flat at a slot of level 1, (-0.040, 0.040, 0.008) m from the marker
    position: {low: [-0.0418, 0.0382, 0.0063], high: [-0.0382, 0.0418, 0.0116]}
    sample: {low: [-0.0405, 0.0395, 0.0088], high: [-0.0395, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_7:
    meaning: the plank lies flat at a slot of level 3, (-0.040, 0.040, 0.023) m from the marker
    position: {low: [-0.0418, 0.0382, 0.0219], high: [-0.0382, 0.0418, 0.0288]}
    sample: {low: [-0.0405, 0.0395, 0.0260], high: [-0.0395, 0.0405, 0.0266]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_8:
    meaning: the plank lies flat at a slot of level 5, (-0.040, 0.040, 0.039) m from the marker
    position: {low: [-0.0418, 0.0382, 0.0375], high: [-0.0382, 0.0418, 0.0460]}
    sample: {low: [-0.0405, 0.0395, 0.0432], high: [-0.0395, 0.0405, 0.0438]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_9:
    meaning: the plank lies flat at a slot of level 7, (-0.040, 0.040, 0.055) m from the marker
    position: {low: [-0.0418, 0.0382, 0.0531], high: [-0.0382, 0.0418, 0.0632]}
    sample: {low: [-0.0405, 0.0395, 0.0604], high: [-0.0395, 0.0405, 0.0610]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_10:
    meaning: the plank lies flat at a slot of level 9, (-0.040, 0.040, 0.070) m from the marker
    position: {low: [-0.0418, 0.0382, 0.0687], high: [-0.0382, 0.0418, 0.0804]}
    sample: {low: [-0.0405, 0.0395, 0.0776], high: [-0.0395, 0.0405, 0.0782]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_11:
    meaning: the plank lies flat at a slot of level 11, (-0.040, 0.040, 0.086) m from the marker
    position: {low: [-0.0418, 0.0382, 0.0843], high: [-0.0382, 0.0418, 0.0976]}
    sample: {low: [-0.0405, 0.0395, 0.0948], high: [-0.0395, 0.0405, 0.0954]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_12:
    meaning: the plank stands on end at a slot of level 0, (0.000, -0.100, -0.100) m from the marker
    position: {low: [-0.0015, -0.1018, -0.1018], high: [0.0030, -0.0982, -0.0982]}
    sample: {low: [0.0002, -0.1005, -0.1005], high: [0.0008, -0.0995, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_13:
    meaning: the plank stands on end at a slot of level 0, (0.000, -0.100, 0.000) m from the marker
    position: {low: [-0.0015, -0.1018, -0.0018], high: [0.0030, -0.0982, 0.0018]}
    sample: {low: [0.0002, -0.1005, -0.0005], high: [0.0008, -0.0995, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_14:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.000, -0.100) m from the marker
    position: {low: [-0.0015, -0.0018, -0.1018], high: [0.0030, 0.0018, -0.0982]}
    sample: {low: [0.0002, -0.0005, -0.1005], high: [0.0008, 0.0005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_15:
    meaning: the plank stands on edge or stands on end or lies flat at a slot of level 0, (0.000, 0.000, 0.000) m from the marker
    position: {low: [-0.0018, -0.0018, -0.0018], high: [0.0030, 0.0030, 0.0030]}
    sample: {low: [0.0002, 0.0002, 0.0002], high: [0.0005, 0.0005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_16:
    meaning: the plank lies flat at a slot of level 1, (0.000, 0.000, 0.008) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0063], high: [0.0018, 0.0018, 0.0116]}
    sample: {low: [-0.0005, -0.0005, 0.0088], high: [0.0005, 0.0005, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_17:
    meaning: the plank lies flat at a slot of level 1, (0.000, 0.000, 0.008) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0063], high: [0.0018, 0.0018, 0.0116]}
    sample: {low: [-0.0005, -0.0005, 0.0088], high: [0.0005, 0.0005, 0.0094]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_18:
    meaning: the plank lies flat at a slot of level 2, (0.000, 0.000, 0.016) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0141], high: [0.0018, 0.0018, 0.0202]}
    sample: {low: [-0.0005, -0.0005, 0.0174], high: [0.0005, 0.0005, 0.0180]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_19:
    meaning: the plank lies flat at a slot of level 3, (0.000, 0.000, 0.023) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0219], high: [0.0018, 0.0018, 0.0288]}
    sample: {low: [-0.0005, -0.0005, 0.0260], high: [0.0005, 0.0005, 0.0266]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_20:
    meaning: the plank lies flat at a slot of level 3, (0.000, 0.000, 0.023) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0219], high: [0.0018, 0.0018, 0.0288]}
    sample: {low: [-0.0005, -0.0005, 0.0260], high: [0.0005, 0.0005, 0.0266]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_21:
    meaning: the plank lies flat at a slot of level 4, (0.000, 0.000, 0.031) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0297], high: [0.0018, 0.0018, 0.0374]}
    sample: {low: [-0.0005, -0.0005, 0.0346], high: [0.0005, 0.0005, 0.0352]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_22:
    meaning: the plank lies flat at a slot of level 5, (0.000, 0.000, 0.039) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0375], high: [0.0018, 0.0018, 0.0460]}
    sample: {low: [-0.0005, -0.0005, 0.0432], high: [0.0005, 0.0005, 0.0438]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_23:
    meaning: the plank lies flat at a slot of level 6, (0.000, 0.000, 0.047) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0453], high: [0.0018, 0.0018, 0.0546]}
    sample: {low: [-0.0005, -0.0005, 0.0518], high: [0.0005, 0.0005, 0.0524]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_24:
    meaning: the plank lies flat at a slot of level 8, (0.000, 0.000, 0.062) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0609], high: [0.0018, 0.0018, 0.0718]}
    sample: {low: [-0.0005, -0.0005, 0.0690], high: [0.0005, 0.0005, 0.0696]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_25:
    meaning: the plank lies flat at a slot of level 10, (0.000, 0.000, 0.078) m from the marker
    position: {low: [-0.0018, -0.0018, 0.0765], high: [0.0018, 0.0018, 0.0890]}
    sample: {low: [-0.0005, -0.0005, 0.0862], high: [0.0005, 0.0005, 0.0868]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_26:
    meaning: the plank stands on edge at a slot of level 0, (0.000, 0.000, 0.100) m from the marker
    position: {low: [-0.0018, -0.0015, 0.0982], high: [0.0018, 0.0030, 0.1018]}
    sample: {low: [-0.0005, 0.0002, 0.0995], high: [0.0005, 0.0008, 0.1005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_27:
    meaning: the plank lies flat at a slot of level 1, (0.000, 0.015, 0.050) m from the marker
    position: {low: [-0.0018, 0.0139, 0.0482], high: [0.0018, 0.0192, 0.0518]}
    sample: {low: [-0.0005, 0.0164, 0.0495], high: [0.0005, 0.0170, 0.0505]}
    orientation: [-0.50000000, -0.50000000, -0.50000000, 0.50000000]
    tolerance: 0.05
  loc_plank_28:
    meaning: the plank lies flat at a slot of level 0, (0.000, 0.025, 0.000) m from the marker
    position: {low: [-0.0018, 0.0232, -0.0015], high: [0.0018, 0.0268, 0.0030]}
    sample: {low: [-0.0005, 0.0245, 0.0002], high: [0.0005, 0.0255, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_29:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.032, -0.155) m from the marker
    position: {low: [-0.0015, 0.0299, -0.1567], high: [0.0030, 0.0335, -0.1531]}
    sample: {low: [0.0002, 0.0312, -0.1554], high: [0.0008, 0.0322, -0.1544]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_30:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.032, 0.055) m from the marker
    position: {low: [-0.0015, 0.0299, 0.0531], high: [0.0030, 0.0335, 0.0567]}
    sample: {low: [0.0002, 0.0312, 0.0544], high: [0.0008, 0.0322, 0.0554]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_31:
    meaning: the plank lies flat at a slot of level 1, (0.000, 0.035, 0.008) m from the marker
    position: {low: [-0.0018, 0.0332, 0.0063], high: [0.0018, 0.0368, 0.0116]}
    sample: {low: [-0.0005, 0.0345, 0.0088], high: [0.0005, 0.0355, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_32:
    meaning: the plank lies flat at a slot of level 0, (0.000, 0.050, 0.000) m from the marker
    position: {low: [-0.0018, 0.0482, -0.0015], high: [0.0018, 0.0518, 0.0030]}
    sample: {low: [-0.0005, 0.0495, 0.0002], high: [0.0005, 0.0505, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_33:
    meaning: the plank lies flat at a slot of level 0, (0.000, 0.070, 0.000) m from the marker
    position: {low: [-0.0018, 0.0682, -0.0015], high: [0.0018, 0.0718, 0.0030]}
    sample: {low: [-0.0005, 0.0695, 0.0002], high: [0.0005, 0.0705, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_34:
    meaning: the plank lies flat at a slot of level 0, (0.000, 0.075, 0.000) m from the marker
    position: {low: [-0.0018, 0.0732, -0.0015], high: [0.0018, 0.0768, 0.0030]}
    sample: {low: [-0.0005, 0.0745, 0.0002], high: [0.0005, 0.0755, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_35:
    meaning: the plank lies flat at a slot of level 0, (0.000, 0.080, 0.000) m from the marker
    position: {low: [-0.0018, 0.0782, -0.0015], high: [0.0018, 0.0818, 0.0030]}
    sample: {low: [-0.0005, 0.0795, 0.0002], high: [0.0005, 0.0805, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_36:
    meaning: the plank lies flat at a slot of level 2, (0.000, 0.080, 0.016) m from the marker
    position: {low: [-0.0018, 0.0782, 0.0141], high: [0.0018, 0.0818, 0.0202]}
    sample: {low: [-0.0005, 0.0795, 0.0174], high: [0.0005, 0.0805, 0.0180]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_37:
    meaning: the plank lies flat at a slot of level 4, (0.000, 0.080, 0.031) m from the marker
    position: {low: [-0.0018, 0.0782, 0.0297], high: [0.0018, 0.0818, 0.0374]}
    sample: {low: [-0.0005, 0.0795, 0.0346], high: [0.0005, 0.0805, 0.0352]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_38:
    meaning: the plank lies flat at a slot of level 6, (0.000, 0.080, 0.047) m from the marker
    position: {low: [-0.0018, 0.0782, 0.0453], high: [0.0018, 0.0818, 0.0546]}
    sample: {low: [-0.0005, 0.0795, 0.0518], high: [0.0005, 0.0805, 0.0524]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_39:
    meaning: the plank lies flat at a slot of level 8, (0.000, 0.080, 0.062) m from the marker
    position: {low: [-0.0018, 0.0782, 0.0609], high: [0.0018, 0.0818, 0.0718]}
    sample: {low: [-0.0005, 0.0795, 0.0690], high: [0.0005, 0.0805, 0.0696]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_40:
    meaning: the plank lies flat at a slot of level 10, (0.000, 0.080, 0.078) m from the marker
    position: {low: [-0.0018, 0.0782, 0.0765], high: [0.0018, 0.0818, 0.0890]}
    sample: {low: [-0.0005, 0.0795, 0.0862], high: [0.0005, 0.0805, 0.0868]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_41:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.100, -0.100) m from the marker
    position: {low: [-0.0015, 0.0982, -0.1018], high: [0.0030, 0.1018, -0.0982]}
    sample: {low: [0.0002, 0.0995, -0.1005], high: [0.0008, 0.1005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_42:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.100, 0.000) m from the marker
    position: {low: [-0.0015, 0.0982, -0.0018], high: [0.0030, 0.1018, 0.0018]}
    sample: {low: [0.0002, 0.0995, -0.0005], high: [0.0008, 0.1005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_43:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.118, -0.205) m from the marker
    position: {low: [-0.0015, 0.1165, -0.2067], high: [0.0030, 0.1201, -0.2031]}
    sample: {low: [0.0002, 0.1178, -0.2054], high: [0.0008, 0.1188, -0.2044]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_44:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.118, 0.105) m from the marker
    position: {low: [-0.0015, 0.1165, 0.1031], high: [0.0030, 0.1201, 0.1067]}
    sample: {low: [0.0002, 0.1178, 0.1044], high: [0.0008, 0.1188, 0.1054]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_45:
    meaning: the plank lies flat at a slot of level 0, (0.000, 0.146, 0.000) m from the marker
    position: {low: [-0.0018, 0.1442, -0.0015], high: [0.0018, 0.1478, 0.0030]}
    sample: {low: [-0.0005, 0.1455, 0.0002], high: [0.0005, 0.1465, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_46:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.182, -0.205) m from the marker
    position: {low: [-0.0015, 0.1799, -0.2067], high: [0.0030, 0.1835, -0.2031]}
    sample: {low: [0.0002, 0.1812, -0.2054], high: [0.0008, 0.1822, -0.2044]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_47:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.182, 0.105) m from the marker
    position: {low: [-0.0015, 0.1799, 0.1031], high: [0.0030, 0.1835, 0.1067]}
    sample: {low: [0.0002, 0.1812, 0.1044], high: [0.0008, 0.1822, 0.1054]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_48:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.268, -0.155) m from the marker
    position: {low: [-0.0015, 0.2665, -0.1567], high: [0.0030, 0.2701, -0.1531]}
    sample: {low: [0.0002, 0.2678, -0.1554], high: [0.0008, 0.2688, -0.1544]}
    orientation: [-0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_49:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.268, 0.055) m from the marker
    position: {low: [-0.0015, 0.2665, 0.0531], high: [0.0030, 0.2701, 0.0567]}
    sample: {low: [0.0002, 0.2678, 0.0544], high: [0.0008, 0.2688, 0.0554]}
    orientation: [0.49998900, 0.00000000, 0.00000000, 0.86603175]
    tolerance: 0.05
  loc_plank_50:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.300, -0.100) m from the marker
    position: {low: [-0.0015, 0.2982, -0.1018], high: [0.0030, 0.3018, -0.0982]}
    sample: {low: [0.0002, 0.2995, -0.1005], high: [0.0008, 0.3005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_51:
    meaning: the plank stands on end at a slot of level 0, (0.000, 0.300, 0.000) m from the marker
    position: {low: [-0.0015, 0.2982, -0.0018], high: [0.0030, 0.3018, 0.0018]}
    sample: {low: [0.0002, 0.2995, -0.0005], high: [0.0008, 0.3005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_52:
    meaning: the plank lies flat at a slot of level 5, (0.030, 0.040, 0.039) m from the marker
    position: {low: [0.0282, 0.0382, 0.0375], high: [0.0318, 0.0418, 0.0460]}
    sample: {low: [0.0295, 0.0395, 0.0432], high: [0.0305, 0.0405, 0.0438]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_53:
    meaning: the plank lies flat at a slot of level 7, (0.030, 0.040, 0.055) m from the marker
    position: {low: [0.0282, 0.0382, 0.0531], high: [0.0318, 0.0418, 0.0632]}
    sample: {low: [0.0295, 0.0395, 0.0604], high: [0.0305, 0.0405, 0.0610]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_54:
    meaning: the plank lies flat at a slot of level 1, (0.040, 0.040, 0.008) m from the marker
    position: {low: [0.0382, 0.0382, 0.0063], high: [0.0418, 0.0418, 0.0116]}
    sample: {low: [0.0395, 0.0395, 0.0088], high: [0.0405, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_55:
    meaning: the plank lies flat at a slot of level 3, (0.040, 0.040, 0.023) m from the marker
    position: {low: [0.0382, 0.0382, 0.0219], high: [0.0418, 0.0418, 0.0288]}
    sample: {low: [0.0395, 0.0395, 0.0260], high: [0.0405, 0.0405, 0.0266]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_56:
    meaning: the plank lies flat at a slot of level 5, (0.040, 0.040, 0.039) m from the marker
    position: {low: [0.0382, 0.0382, 0.0375], high: [0.0418, 0.0418, 0.0460]}
    sample: {low: [0.0395, 0.0395, 0.0432], high: [0.0405, 0.0405, 0.0438]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_57:
    meaning: the plank lies flat at a slot of level 7, (0.040, 0.040, 0.055) m from the marker
    position: {low: [0.0382, 0.0382, 0.0531], high: [0.0418, 0.0418, 0.0632]}
    sample: {low: [0.0395, 0.0395, 0.0604], high: [0.0405, 0.0405, 0.0610]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_58:
    meaning: the plank lies flat at a slot of level 9, (0.040, 0.040, 0.070) m from the marker
    position: {low: [0.0382, 0.0382, 0.0687], high: [0.0418, 0.0418, 0.0804]}
    sample: {low: [0.0395, 0.0395, 0.0776], high: [0.0405, 0.0405, 0.0782]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_59:
    meaning: the plank lies flat at a slot of level 11, (0.040, 0.040, 0.086) m from the marker
    position: {low: [0.0382, 0.0382, 0.0843], high: [0.0418, 0.0418, 0.0976]}
    sample: {low: [0.0395, 0.0395, 0.0948], high: [0.0405, 0.0405, 0.0954]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_60:
    meaning: the plank lies flat at a slot of level 0, (0.051, 0.185, 0.000) m from the marker
    position: {low: [0.0492, 0.1837, -0.0015], high: [0.0528, 0.1873, 0.0030]}
    sample: {low: [0.0505, 0.1850, 0.0002], high: [0.0515, 0.1860, 0.0008]}
    orientation: [0.00000000, 0.00000000, -0.38265454, 0.92389150]
    tolerance: 0.05
  loc_plank_61:
    meaning: the plank lies flat at a slot of level 1, (0.062, -0.100, -0.050) m from the marker
    position: {low: [0.0609, -0.1018, -0.0518], high: [0.0662, -0.0982, -0.0482]}
    sample: {low: [0.0634, -0.1005, -0.0505], high: [0.0640, -0.0995, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_62:
    meaning: the plank lies flat at a slot of level 1, (0.062, 0.000, -0.050) m from the marker
    position: {low: [0.0609, -0.0018, -0.0518], high: [0.0662, 0.0018, -0.0482]}
    sample: {low: [0.0634, -0.0005, -0.0505], high: [0.0640, 0.0005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_63:
    meaning: the plank lies flat at a slot of level 1, (0.062, 0.075, -0.180) m from the marker
    position: {low: [0.0609, 0.0732, -0.1817], high: [0.0662, 0.0768, -0.1781]}
    sample: {low: [0.0634, 0.0745, -0.1804], high: [0.0640, 0.0755, -0.1794]}
    orientation: [0.35354561, 0.61237693, 0.35354561, 0.61237693]
    tolerance: 0.05
  loc_plank_64:
    meaning: the plank lies flat at a slot of level 1, (0.062, 0.075, 0.080) m from the marker
    position: {low: [0.0609, 0.0732, 0.0781], high: [0.0662, 0.0768, 0.0817]}
    sample: {low: [0.0634, 0.0745, 0.0794], high: [0.0640, 0.0755, 0.0804]}
    orientation: [0.61237693, 0.35354561, 0.61237693, 0.35354561]
    tolerance: 0.05
  loc_plank_65:
    meaning: the plank lies flat at a slot of level 1, (0.062, 0.100, -0.050) m from the marker
    position: {low: [0.0609, 0.0982, -0.0518], high: [0.0662, 0.1018, -0.0482]}
    sample: {low: [0.0634, 0.0995, -0.0505], high: [0.0640, 0.1005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_66:
    meaning: the plank lies flat at a slot of level 1, (0.062, 0.225, -0.180) m from the marker
    position: {low: [0.0609, 0.2232, -0.1817], high: [0.0662, 0.2268, -0.1781]}
    sample: {low: [0.0634, 0.2245, -0.1804], high: [0.0640, 0.2255, -0.1794]}
    orientation: [0.61237693, 0.35354561, 0.61237693, 0.35354561]
    tolerance: 0.05
  loc_plank_67:
    meaning: the plank lies flat at a slot of level 1, (0.062, 0.225, 0.080) m from the marker
    position: {low: [0.0609, 0.2232, 0.0781], high: [0.0662, 0.2268, 0.0817]}
    sample: {low: [0.0634, 0.2245, 0.0794], high: [0.0640, 0.2255, 0.0804]}
    orientation: [0.35354561, 0.61237693, 0.35354561, 0.61237693]
    tolerance: 0.05
  loc_plank_68:
    meaning: the plank lies flat at a slot of level 1, (0.062, 0.300, -0.050) m from the marker
    position: {low: [0.0609, 0.2982, -0.0518], high: [0.0662, 0.3018, -0.0482]}
    sample: {low: [0.0634, 0.2995, -0.0505], high: [0.0640, 0.3005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_69:
    meaning: the plank lies flat at a slot of level 4, (0.070, 0.000, 0.031) m from the marker
    position: {low: [0.0682, -0.0018, 0.0297], high: [0.0718, 0.0018, 0.0374]}
    sample: {low: [0.0695, -0.0005, 0.0346], high: [0.0705, 0.0005, 0.0352]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_70:
    meaning: the plank lies flat at a slot of level 6, (0.070, 0.000, 0.047) m from the marker
    position: {low: [0.0682, -0.0018, 0.0453], high: [0.0718, 0.0018, 0.0546]}
    sample: {low: [0.0695, -0.0005, 0.0518], high: [0.0705, 0.0005, 0.0524]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_71:
    meaning: the plank lies flat at a slot of level 4, (0.070, 0.080, 0.031) m from the marker
    position: {low: [0.0682, 0.0782, 0.0297], high: [0.0718, 0.0818, 0.0374]}
    sample: {low: [0.0695, 0.0795, 0.0346], high: [0.0705, 0.0805, 0.0352]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_72:
    meaning: the plank lies flat at a slot of level 6, (0.070, 0.080, 0.047) m from the marker
    position: {low: [0.0682, 0.0782, 0.0453], high: [0.0718, 0.0818, 0.0546]}
    sample: {low: [0.0695, 0.0795, 0.0518], high: [0.0705, 0.0805, 0.0524]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_73:
    meaning: the plank lies flat at a slot of level 0, (0.073, 0.073, 0.000) m from the marker
    position: {low: [0.0712, 0.0712, -0.0015], high: [0.0748, 0.0748, 0.0030]}
    sample: {low: [0.0725, 0.0725, 0.0002], high: [0.0735, 0.0735, 0.0008]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_74:
    meaning: the plank lies flat at a slot of level 1, (0.095, 0.040, 0.008) m from the marker
    position: {low: [0.0932, 0.0382, 0.0063], high: [0.0968, 0.0418, 0.0116]}
    sample: {low: [0.0945, 0.0395, 0.0088], high: [0.0955, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_75:
    meaning: the plank lies flat at a slot of level 1, (0.100, 0.040, 0.008) m from the marker
    position: {low: [0.0982, 0.0382, 0.0063], high: [0.1018, 0.0418, 0.0116]}
    sample: {low: [0.0995, 0.0395, 0.0088], high: [0.1005, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_76:
    meaning: the plank lies flat at a slot of level 3, (0.100, 0.040, 0.023) m from the marker
    position: {low: [0.0982, 0.0382, 0.0219], high: [0.1018, 0.0418, 0.0288]}
    sample: {low: [0.0995, 0.0395, 0.0260], high: [0.1005, 0.0405, 0.0266]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_77:
    meaning: the plank lies flat at a slot of level 5, (0.110, 0.040, 0.039) m from the marker
    position: {low: [0.1082, 0.0382, 0.0375], high: [0.1118, 0.0418, 0.0460]}
    sample: {low: [0.1095, 0.0395, 0.0432], high: [0.1105, 0.0405, 0.0438]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_78:
    meaning: the plank lies flat at a slot of level 7, (0.110, 0.040, 0.055) m from the marker
    position: {low: [0.1082, 0.0382, 0.0531], high: [0.1118, 0.0418, 0.0632]}
    sample: {low: [0.1095, 0.0395, 0.0604], high: [0.1105, 0.0405, 0.0610]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_79:
    meaning: the plank stands on end at a slot of level 2, (0.125, -0.100, -0.050) m from the marker
    position: {low: [0.1233, -0.1018, -0.0518], high: [0.1294, -0.0982, -0.0482]}
    sample: {low: [0.1266, -0.1005, -0.0505], high: [0.1272, -0.0995, -0.0495]}
    orientation: [-0.70710678, -0.00000000, -0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_80:
    meaning: the plank stands on end at a slot of level 2, (0.125, 0.000, -0.100) m from the marker
    position: {low: [0.1233, -0.0018, -0.1018], high: [0.1294, 0.0018, -0.0982]}
    sample: {low: [0.1266, -0.0005, -0.1005], high: [0.1272, 0.0005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_81:
    meaning: the plank stands on end at a slot of level 2, (0.125, 0.000, -0.050) m from the marker
    position: {low: [0.1233, -0.0018, -0.0518], high: [0.1294, 0.0018, -0.0482]}
    sample: {low: [0.1266, -0.0005, -0.0505], high: [0.1272, 0.0005, -0.0495]}
    orientation: [-0.70710678, -0.00000000, -0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_82:
    meaning: the plank stands on end at a slot of level 2, (0.125, 0.000, 0.000) m from the marker
    position: {low: [0.1233, -0.0018, -0.0018], high: [0.1294, 0.0018, 0.0018]}
    sample: {low: [0.1266, -0.0005, -0.0005], high: [0.1272, 0.0005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_83:
    meaning: the plank stands on end at a slot of level 2, (0.125, 0.100, -0.100) m from the marker
    position: {low: [0.1233, 0.0982, -0.1018], high: [0.1294, 0.1018, -0.0982]}
    sample: {low: [0.1266, 0.0995, -0.1005], high: [0.1272, 0.1005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_84:
    meaning: the plank stands on end at a slot of level 2, (0.125, 0.100, 0.000) m from the marker
    position: {low: [0.1233, 0.0982, -0.0018], high: [0.1294, 0.1018, 0.0018]}
    sample: {low: [0.1266, 0.0995, -0.0005], high: [0.1272, 0.1005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_85:
    meaning: the plank lies flat at a slot of level 0, (0.135, 0.000, 0.000) m from the marker
    position: {low: [0.1332, -0.0018, -0.0015], high: [0.1368, 0.0018, 0.0030]}
    sample: {low: [0.1345, -0.0005, 0.0002], high: [0.1355, 0.0005, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_86:
    meaning: the plank lies flat at a slot of level 0, (0.135, 0.080, 0.000) m from the marker
    position: {low: [0.1332, 0.0782, -0.0015], high: [0.1368, 0.0818, 0.0030]}
    sample: {low: [0.1345, 0.0795, 0.0002], high: [0.1355, 0.0805, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_87:
    meaning: the plank lies flat at a slot of level 0, (0.140, 0.000, 0.000) m from the marker
    position: {low: [0.1382, -0.0018, -0.0015], high: [0.1418, 0.0018, 0.0030]}
    sample: {low: [0.1395, -0.0005, 0.0002], high: [0.1405, 0.0005, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_88:
    meaning: the plank lies flat at a slot of level 2, (0.140, 0.000, 0.016) m from the marker
    position: {low: [0.1382, -0.0018, 0.0141], high: [0.1418, 0.0018, 0.0202]}
    sample: {low: [0.1395, -0.0005, 0.0174], high: [0.1405, 0.0005, 0.0180]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_89:
    meaning: the plank lies flat at a slot of level 1, (0.140, 0.035, 0.008) m from the marker
    position: {low: [0.1382, 0.0332, 0.0063], high: [0.1418, 0.0368, 0.0116]}
    sample: {low: [0.1395, 0.0345, 0.0088], high: [0.1405, 0.0355, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_90:
    meaning: the plank lies flat at a slot of level 0, (0.140, 0.070, 0.000) m from the marker
    position: {low: [0.1382, 0.0682, -0.0015], high: [0.1418, 0.0718, 0.0030]}
    sample: {low: [0.1395, 0.0695, 0.0002], high: [0.1405, 0.0705, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_91:
    meaning: the plank lies flat at a slot of level 0, (0.140, 0.080, 0.000) m from the marker
    position: {low: [0.1382, 0.0782, -0.0015], high: [0.1418, 0.0818, 0.0030]}
    sample: {low: [0.1395, 0.0795, 0.0002], high: [0.1405, 0.0805, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_92:
    meaning: the plank lies flat at a slot of level 2, (0.140, 0.080, 0.016) m from the marker
    position: {low: [0.1382, 0.0782, 0.0141], high: [0.1418, 0.0818, 0.0202]}
    sample: {low: [0.1395, 0.0795, 0.0174], high: [0.1405, 0.0805, 0.0180]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_93:
    meaning: the plank lies flat at a slot of level 1, (0.175, 0.040, 0.008) m from the marker
    position: {low: [0.1732, 0.0382, 0.0063], high: [0.1768, 0.0418, 0.0116]}
    sample: {low: [0.1745, 0.0395, 0.0088], high: [0.1755, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_94:
    meaning: the plank lies flat at a slot of level 1, (0.180, 0.040, 0.008) m from the marker
    position: {low: [0.1782, 0.0382, 0.0063], high: [0.1818, 0.0418, 0.0116]}
    sample: {low: [0.1795, 0.0395, 0.0088], high: [0.1805, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_95:
    meaning: the plank lies flat at a slot of level 3, (0.180, 0.040, 0.023) m from the marker
    position: {low: [0.1782, 0.0382, 0.0219], high: [0.1818, 0.0418, 0.0288]}
    sample: {low: [0.1795, 0.0395, 0.0260], high: [0.1805, 0.0405, 0.0266]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_96:
    meaning: the plank lies flat at a slot of level 3, (0.187, -0.050, -0.050) m from the marker
    position: {low: [0.1857, -0.0518, -0.0518], high: [0.1926, -0.0482, -0.0482]}
    sample: {low: [0.1898, -0.0505, -0.0505], high: [0.1904, -0.0495, -0.0495]}
    orientation: [0.50000000, 0.50000000, 0.50000000, 0.50000000]
    tolerance: 0.05
  loc_plank_97:
    meaning: the plank lies flat at a slot of level 3, (0.187, 0.000, -0.050) m from the marker
    position: {low: [0.1857, -0.0018, -0.0518], high: [0.1926, 0.0018, -0.0482]}
    sample: {low: [0.1898, -0.0005, -0.0505], high: [0.1904, 0.0005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_98:
    meaning: the plank lies flat at a slot of level 3, (0.187, 0.100, -0.050) m from the marker
    position: {low: [0.1857, 0.0982, -0.0518], high: [0.1926, 0.1018, -0.0482]}
    sample: {low: [0.1898, 0.0995, -0.0505], high: [0.1904, 0.1005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_99:
    meaning: the plank lies flat at a slot of level 1, (0.230, 0.040, 0.008) m from the marker
    position: {low: [0.2282, 0.0382, 0.0063], high: [0.2318, 0.0418, 0.0116]}
    sample: {low: [0.2295, 0.0395, 0.0088], high: [0.2305, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_100:
    meaning: the plank stands on end at a slot of level 4, (0.250, 0.000, -0.100) m from the marker
    position: {low: [0.2481, -0.0018, -0.1018], high: [0.2558, 0.0018, -0.0982]}
    sample: {low: [0.2530, -0.0005, -0.1005], high: [0.2536, 0.0005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_101:
    meaning: the plank stands on end at a slot of level 4, (0.250, 0.000, 0.000) m from the marker
    position: {low: [0.2481, -0.0018, -0.0018], high: [0.2558, 0.0018, 0.0018]}
    sample: {low: [0.2530, -0.0005, -0.0005], high: [0.2536, 0.0005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_102:
    meaning: the plank stands on end at a slot of level 4, (0.250, 0.100, -0.100) m from the marker
    position: {low: [0.2481, 0.0982, -0.1018], high: [0.2558, 0.1018, -0.0982]}
    sample: {low: [0.2530, 0.0995, -0.1005], high: [0.2536, 0.1005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_103:
    meaning: the plank stands on end at a slot of level 4, (0.250, 0.100, 0.000) m from the marker
    position: {low: [0.2481, 0.0982, -0.0018], high: [0.2558, 0.1018, 0.0018]}
    sample: {low: [0.2530, 0.0995, -0.0005], high: [0.2536, 0.1005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_104:
    meaning: the plank lies flat at a slot of level 0, (0.270, 0.000, 0.000) m from the marker
    position: {low: [0.2682, -0.0018, -0.0015], high: [0.2718, 0.0018, 0.0030]}
    sample: {low: [0.2695, -0.0005, 0.0002], high: [0.2705, 0.0005, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_105:
    meaning: the plank lies flat at a slot of level 0, (0.270, 0.080, 0.000) m from the marker
    position: {low: [0.2682, 0.0782, -0.0015], high: [0.2718, 0.0818, 0.0030]}
    sample: {low: [0.2695, 0.0795, 0.0002], high: [0.2705, 0.0805, 0.0008]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_106:
    meaning: the plank lies flat at a slot of level 1, (0.310, 0.040, 0.008) m from the marker
    position: {low: [0.3082, 0.0382, 0.0063], high: [0.3118, 0.0418, 0.0116]}
    sample: {low: [0.3095, 0.0395, 0.0088], high: [0.3105, 0.0405, 0.0094]}
    orientation: [0.70710678, 0.70710678, 0.00000000, 0.00000000]
    tolerance: 0.05
  loc_plank_107:
    meaning: the plank lies flat at a slot of level 5, (0.312, 0.000, -0.050) m from the marker
    position: {low: [0.3105, -0.0018, -0.0518], high: [0.3190, 0.0018, -0.0482]}
    sample: {low: [0.3162, -0.0005, -0.0505], high: [0.3168, 0.0005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_108:
    meaning: the plank lies flat at a slot of level 5, (0.312, 0.100, -0.050) m from the marker
    position: {low: [0.3105, 0.0982, -0.0518], high: [0.3190, 0.1018, -0.0482]}
    sample: {low: [0.3162, 0.0995, -0.0505], high: [0.3168, 0.1005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_109:
    meaning: the plank stands on end at a slot of level 6, (0.374, 0.000, -0.100) m from the marker
    position: {low: [0.3729, -0.0018, -0.1018], high: [0.3822, 0.0018, -0.0982]}
    sample: {low: [0.3794, -0.0005, -0.1005], high: [0.3800, 0.0005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_110:
    meaning: the plank stands on end at a slot of level 6, (0.374, 0.000, 0.000) m from the marker
    position: {low: [0.3729, -0.0018, -0.0018], high: [0.3822, 0.0018, 0.0018]}
    sample: {low: [0.3794, -0.0005, -0.0005], high: [0.3800, 0.0005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_111:
    meaning: the plank stands on end at a slot of level 6, (0.374, 0.100, -0.100) m from the marker
    position: {low: [0.3729, 0.0982, -0.1018], high: [0.3822, 0.1018, -0.0982]}
    sample: {low: [0.3794, 0.0995, -0.1005], high: [0.3800, 0.1005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_112:
    meaning: the plank stands on end at a slot of level 6, (0.374, 0.100, 0.000) m from the marker
    position: {low: [0.3729, 0.0982, -0.0018], high: [0.3822, 0.1018, 0.0018]}
    sample: {low: [0.3794, 0.0995, -0.0005], high: [0.3800, 0.1005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_113:
    meaning: the plank lies flat at a slot of level 7, (0.437, 0.000, -0.050) m from the marker
    position: {low: [0.4353, -0.0018, -0.0518], high: [0.4454, 0.0018, -0.0482]}
    sample: {low: [0.4426, -0.0005, -0.0505], high: [0.4432, 0.0005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_114:
    meaning: the plank lies flat at a slot of level 7, (0.437, 0.100, -0.050) m from the marker
    position: {low: [0.4353, 0.0982, -0.0518], high: [0.4454, 0.1018, -0.0482]}
    sample: {low: [0.4426, 0.0995, -0.0505], high: [0.4432, 0.1005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_115:
    meaning: the plank stands on end at a slot of level 8, (0.499, 0.000, -0.100) m from the marker
    position: {low: [0.4977, -0.0018, -0.1018], high: [0.5086, 0.0018, -0.0982]}
    sample: {low: [0.5058, -0.0005, -0.1005], high: [0.5064, 0.0005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_116:
    meaning: the plank stands on end at a slot of level 8, (0.499, 0.000, 0.000) m from the marker
    position: {low: [0.4977, -0.0018, -0.0018], high: [0.5086, 0.0018, 0.0018]}
    sample: {low: [0.5058, -0.0005, -0.0005], high: [0.5064, 0.0005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_117:
    meaning: the plank stands on end at a slot of level 8, (0.499, 0.100, -0.100) m from the marker
    position: {low: [0.4977, 0.0982, -0.1018], high: [0.5086, 0.1018, -0.0982]}
    sample: {low: [0.5058, 0.0995, -0.1005], high: [0.5064, 0.1005, -0.0995]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_118:
    meaning: the plank stands on end at a slot of level 8, (0.499, 0.100, 0.000) m from the marker
    position: {low: [0.4977, 0.0982, -0.0018], high: [0.5086, 0.1018, 0.0018]}
    sample: {low: [0.5058, 0.0995, -0.0005], high: [0.5064, 0.1005, 0.0005]}
    orientation: [0.00000000, 0.00000000, 0.00000000, 1.00000000]
    tolerance: 0.05
  loc_plank_119:
    meaning: the plank lies flat at a slot of level 9, (0.562, 0.000, -0.050) m from the marker
    position: {low: [0.5601, -0.0018, -0.0518], high: [0.5718, 0.0018, -0.0482]}
    sample: {low: [0.5690, -0.0005, -0.0505], high: [0.5696, 0.0005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
  loc_plank_120:
    meaning: the plank lies flat at a slot of level 9, (0.562, 0.100, -0.050) m from the marker
    position: {low: [0.5601, 0.0982, -0.0518], high: [0.5718, 0.1018, -0.0482]}
    sample: {low: [0.5690, 0.0995, -0.0505], high: [0.5696, 0.1005, -0.0495]}
    orientation: [0.00000000, 0.70710678, 0.00000000, 0.70710678]
    tolerance: 0.05
