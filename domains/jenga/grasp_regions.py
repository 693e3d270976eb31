"""The hand-coded regions of the Jenga expert's arch structures that belong to no place: the side
grasp and the drive for it, a block on end, the staging spot and the two grasps that stand a
block there and take it again from the top (:mod:`end_slots`, "the stonehenge's legs"). Printed
into ``expert/expert.yaml`` by :func:`expert_model.expert_yaml`.

Positions are the secondary body's centre in the primary's frame (m), as everywhere in the
file. The table is a box, so a pose about it is one of its two halves' (the table's half turn
about the vertical maps them onto each other): the staging spot is at either end of the table.
"""


def _grasp(k: int, opened: str, held: str, position: str, sample: str, orientation: str) -> str:
    """The open hand's region ``gripper_block_k`` and the holding region ``k + 1`` at one grasp:
    the same pose of the block in the hand, two meanings (the hand about to close, the hand closed)."""
    return "".join(f"  gripper_block_{n}:\n    meaning: {meaning}\n    grasp: {grasp}\n"
                   f"    position: {position}\n    sample: {sample}\n    orientation: {orientation}\n"
                   "    tolerance: 0.1\n"
                   for n, meaning, grasp in ((k, opened, "none"), (k + 1, held, "holding")))


SIDE_REGIONS = ("""\
  base_block_2:
    meaning: a block lying flat on the table in reach in front of the base, along the base's heading, sampled 0.56-0.62 m ahead and a little to the left, where the elbow passes clear of the supply's other rows (for the side grasp and the palm grasps from a table end)
    position: {low: [0.50, -0.08, 0.46], high: [0.85, 0.08, 0.50]}
    sample: {low: [0.56, 0.0, 0.475], high: [0.62, 0.08, 0.475]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.15
"""
                + _grasp(3, "the open hand at the side grasp, palm down on the block's top face 3.5 cm from one end, fingers along it to the other end",
                         "the hand holds the block at the side grasp",
                         "{low: [-0.003, 0.023, 0.030], high: [0.003, 0.027, 0.040]}",
                         "{low: [-0.0005, 0.0245, 0.0345], high: [0.0005, 0.025, 0.0355]}",
                         "[0.5, -0.5, 0.5, 0.5]")
                + """\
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
"""
                + _grasp(7, "the open hand palm down on the block's top face 5 cm from one end, fingers across it (to stand it at the staging spot, that end up, the hand clear of the table)",
                         "the hand holds the block at that grasp",
                         "{low: [-0.053, 0.023, -0.003], high: [-0.047, 0.027, 0.003]}",
                         "{low: [-0.0505, 0.0245, -0.0005], high: [-0.0495, 0.025, 0.0005]}",
                         "[0.70710678, 0.0, 0.0, 0.70710678]")
                + _grasp(5, "the open hand at the top grasp of a block on end, palm down on its upper end face, fingers across the end (along the block's width)",
                         "the hand holds the block at the top grasp",
                         "{low: [-0.003, 0.0845, -0.003], high: [0.003, 0.0875, 0.003]}",
                         "{low: [-0.0005, 0.0855, -0.0005], high: [0.0005, 0.0860, 0.0005]}",
                         "[0.5, -0.5, -0.5, 0.5]"))
