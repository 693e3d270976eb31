# Test fixture: see domain.pddl.
# Hand-coded regions of the Keva expert model (see domain.pddl for the actions).
# Positions are the secondary body's centre in the primary's frame (m); orientation is the
# secondary's xyzw quaternion in that frame; tolerance is the orientation's allowed error (rad).
# `sample` is where the sampler draws (inside the box): relations chain (a leg on a cross on two
# legs...), so samples stay within 0.5 mm while classification allows 3 mm.
# Geometry (domains/keva/structures.py): planks 0.117 x 0.023 x 0.0078 (local x length, y width,
# z thickness); a leg stands on its end (local x up, wide face along the pi's length); legs of a
# pi stand LEG_X = 0.05 either side of the cross plank's centre; the table top is 0.025 above the
# table's centre. A plank equals itself turned over (half turns about x, y, z): positions are
# stated in the plank frame the learner's fold picks (the secondary towards the primary's +z, at
# a small positive azimuth), read off that fold for the slot poses of structures.pi().
# The marker has no symmetry: its relations fix on which side of the first leg everything else
# stands (a leg-to-leg relation could not: its fold cannot tell a pi from its mirror image). The
# ground legs stand on a 0.1 m grid of slots about the marker (two pis side by side, as in
# pi_tower and twin_stacked_pi); everything higher stands on cross planks.
# Placements leave a 0.2-1.0 mm gap to the support (the validator accepts up to 4 mm).
# Grasps (domains/keva: face_grasp, top_grasp): the tool point 1.65-1.8 cm off the grasped face.
# A plank is picked from the table by a face grasp 3 cm off its centre (UPRIGHT_OFFSET) and laid
# as a cross from above, or stood on end in the staging band near the table's edges (0.3-0.42 m
# from its centre along a side; the square table looks the same turned by 90 degrees, so its
# relations are stated in the folded sector and hold along all four sides; the build area and
# the supply are nearer the centre, and a hand over a supply plank spans 0.1 m either side of
# it); a leg goes to its place from there in a top grasp (the hand over its upper end, fingers
# across its width): a hand holding a leg from the side would span 0.2 m across the face, into
# the neighbouring pi 0.1 m away.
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
  table_plank_1:
    meaning: the plank lies flat on the table (any yaw)
    position: {low: [-0.42, -0.42, 0.0279], high: [0.42, 0.42, 0.0299]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    turn: any
    tolerance: 0.1
  table_plank_2:
    meaning: the plank stands on end on the table, not near its edge (any yaw)
    position: {low: [-0.42, -0.42, 0.0825], high: [0.295, 0.42, 0.0855]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    turn: any
    tolerance: 0.1
  table_plank_3:
    meaning: the plank stands on end in the staging band along the table's edges (any yaw)
    position: {low: [0.30, 0.10, 0.0825], high: [0.42, 0.42, 0.0855]}
    sample: {low: [0.30, 0.10, 0.0837], high: [0.42, 0.42, 0.0843]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    turn: any
    tolerance: 0.1
  loc_plank_1:
    meaning: the plank stands at the goal marker (the structure's first slot, a leg)
    position: {low: [-0.003, -0.003, -0.003], high: [0.003, 0.003, 0.003]}
    sample: {low: [0.0002, -0.0005, -0.0005], high: [0.0008, 0.0005, 0.0005]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_plank_2:
    meaning: the other leg of the marker's pi (0.1 m behind the marker's face)
    position: {low: [-0.003, -0.003, -0.103], high: [0.003, 0.003, -0.097]}
    sample: {low: [0.0002, -0.0005, -0.1005], high: [0.0008, 0.0005, -0.0995]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_plank_3:
    meaning: the first leg of the pi beside the marker's, 0.1 m to the marker's -y
    position: {low: [-0.003, -0.103, -0.003], high: [0.003, -0.097, 0.003]}
    sample: {low: [0.0002, -0.1005, -0.0005], high: [0.0008, -0.0995, 0.0005]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_plank_4:
    meaning: that pi's other leg
    position: {low: [-0.003, -0.103, -0.103], high: [0.003, -0.097, -0.097]}
    sample: {low: [0.0002, -0.1005, -0.1005], high: [0.0008, -0.0995, -0.0995]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_plank_5:
    meaning: the first leg of the pi beside the marker's, 0.1 m to the marker's +y
    position: {low: [-0.003, 0.097, -0.003], high: [0.003, 0.103, 0.003]}
    sample: {low: [0.0002, 0.0995, -0.0005], high: [0.0008, 0.1005, 0.0005]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  loc_plank_6:
    meaning: that pi's other leg
    position: {low: [-0.003, 0.097, -0.103], high: [0.003, 0.103, -0.097]}
    sample: {low: [0.0002, 0.0995, -0.1005], high: [0.0008, 0.1005, -0.0995]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  plank_plank_1:
    meaning: a leg and a flat plank across its top end, LEG_X from the flat one's centre (a pi's cross on its leg)
    position: {low: [0.0594, -0.003, 0.047], high: [0.0664, 0.003, 0.053]}
    sample: {low: [0.0629, -0.0005, 0.0495], high: [0.0634, 0.0005, 0.0505]}
    orientation: [0.0, 0.70710678, 0.0, 0.70710678]
    tolerance: 0.05
  plank_plank_2:
    meaning: a leg standing on the middle of a flat plank, across it (a pi on the cross planks of two pis; the flat one under the leg's lower end)
    position: {low: [-0.0664, -0.003, -0.003], high: [-0.0594, 0.003, 0.003]}
    sample: {low: [-0.0634, -0.0005, -0.0005], high: [-0.0629, 0.0005, 0.0005]}
    orientation: [0.5, 0.5, 0.5, 0.5]
    tolerance: 0.05
  plank_plank_3:
    meaning: a leg standing on one end of a flat plank, LEG_X from its centre (a pi on a pi; the flat one under the leg's lower end)
    position: {low: [-0.0664, -0.003, 0.047], high: [-0.0594, 0.003, 0.053]}
    sample: {low: [-0.0634, -0.0005, 0.0495], high: [-0.0629, 0.0005, 0.0505]}
    orientation: [0.0, 0.70710678, 0.0, 0.70710678]
    tolerance: 0.05
