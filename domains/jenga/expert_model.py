"""Writes the Jenga expert model (``expert/domain.pddl`` and ``expert/expert.yaml``).

The hand-written Jenga model knows where the blocks of its structures lie relative to the goal
marker: one *slot* relation ``loc_block_k`` per distinct block pose (relative to the marker,
which sits at the structure's first slot) of the flat structures of :mod:`structures` (towers,
flat and crossed stacks, walls, the pyramid), the paper's AtGoal for a structure with one goal
location. Placements are relative to the marker (a body that never moves), so their errors do
not add up over a tall tower. What a placement needs is physics, not an order: a block may be
laid at a slot only while the slots of the layer above that overlap it are empty
(``free_loc_block_k``: "slot k of the marker is empty", true or false in the abstraction of any
state), as a tower's side block cannot go under the middle block above it, and while the higher
slots within the hand's reach of it are empty (:func:`in_hand_room`), as the hand cannot lay a
pyramid's bottom block beside a second-row block already there.

That is also all the model says about support: every block under another must be laid first (it
could never be laid after), so a plan reaching the goal lays each block on blocks already there
(a pyramid block on both below it). Naming the supporting blocks as parameters would ground each
placement once per block, or per pair of blocks (40,000 operators for an 18-block tower, most of
them pyramid and wall placements). A slot that is a slot of several structures is one relation,
and its room-above rule covers them all (the other structures' slots stay empty).

Hand-typing some forty slots and what lies above each would invite typos, so this module derives
them from :mod:`structures` and prints both files; ``tests/domains/test_jenga_expert_model.py``
checks the committed files are its output (``python -m lamp_pddl.domains.jenga.expert_model``
rewrites them). The
structures with blocks on end (the arches and the stonehenge) add their places, the side grasp,
the staging spot with its two grasps, and base relations about a marker on end (:mod:`end_slots`);
:mod:`expert_actions` prints the actions of all.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lamp_pddl.geometry import Pose

from lamp_pddl.domains.expert_files import target, write_model
from lamp_pddl.domains.jenga import structures as st

FLAT = tuple(n for n, (build, _) in sorted(st.TEST_STRUCTURES.items())
             if all(abs(p.rotation()[2, 2]) > 0.5 for p in build(Pose())))
"""The test structures of flat blocks only, by name."""


@dataclass(frozen=True, order=True)
class Slot:
    """A block pose relative to the marker: position (m, 0.1 mm grid) and whether the block
    lies across the marker (yaw a quarter turn) or along it."""

    z: float
    y: float
    x: float
    across: bool

    def footprint(self) -> tuple[float, float, float, float]:
        """The block's x and y extents in the marker frame: (x low, x high, y low, y high)."""
        hx, hy = (st.BW / 2, st.BL / 2) if self.across else (st.BL / 2, st.BW / 2)
        return self.x - hx, self.x + hx, self.y - hy, self.y + hy


def _slot(rel: Pose) -> Slot:
    x, y, z = (round(float(v), 4) + 0.0 for v in rel.position)
    yaw = float(np.arctan2(rel.rotation()[1, 0], rel.rotation()[0, 0])) % np.pi
    across = abs(yaw - np.pi / 2) < 0.1
    if not across and min(yaw, np.pi - yaw) > 0.1:
        raise ValueError(f"a flat block at yaw {yaw:.3f} is neither along nor across the marker")
    return Slot(z, y, x, across)


def _overlap(a: Slot, b: Slot, margin: float = 0.002) -> bool:
    ax0, ax1, ay0, ay1 = a.footprint()
    bx0, bx1, by0, by1 = b.footprint()
    return min(ax1, bx1) - max(ax0, bx0) > margin and min(ay1, by1) - max(ay0, by0) > margin


def structure_slots(name: str) -> list[Slot]:
    build, _ = st.TEST_STRUCTURES[name]
    poses = build(Pose())
    first = poses[0]
    return [_slot(first.inverse() @ p) for p in poses]


def is_above(upper: Slot, lower: Slot) -> bool:
    """Does ``upper`` lie on ``lower`` (the layer above, overlapping it)?"""
    return abs(upper.z - lower.z - st.BH) < 1e-3 and _overlap(lower, upper)


HAND_ROOM, HIGHER = 0.05, 0.005
"""How near (m, footprint to footprint) a block whose top is more than HIGHER (m) above the top
of the one being put is in the way of the hand putting it: the hand reaches about 5 cm either
side of the block, at the held block's top or 1 cm above it (laid flat palm down here; stood by
the top grasp in :func:`end_slots.in_top_hand_room`)."""


def in_hand_room(other: Slot, slot: Slot) -> bool:
    """Would a block at ``other`` be in the way of the hand laying one at ``slot``? A pyramid's
    second-row block, 3.2 cm beside the last slot of the bottom row, left the hand no room there
    (96 IK failures per try); laid before it, that slot was reached at once."""
    return other.z > slot.z + HIGHER and _overlap(slot, other, margin=-HAND_ROOM)


def hand_room(slots: list[Slot]) -> dict[Slot, list[Slot]]:
    """Per slot, the slots whose blocks would be in the hand's way there (:func:`in_hand_room`)."""
    return {s: [t for t in slots if in_hand_room(t, s)] for s in slots}


def model_slots() -> tuple[list[Slot], dict[Slot, list[Slot]]]:
    """Every distinct slot of the flat structures (sorted: numbered loc_block_1.. in this order)
    and per slot the slots that lie on it."""
    ordered = sorted({s for name in FLAT for s in structure_slots(name)})
    return ordered, {s: [t for t in ordered if is_above(t, s)] for s in ordered}


QUARTER = "[0.0, 0.0, 0.70710678, 0.70710678]"
IDENTITY = "[0.0, 0.0, 0.0, 1.0]"


def _box(centre: tuple[float, float, float], half: tuple[float, float, float]) -> str:
    lo = ", ".join(f"{c - h:.4f}" for c, h in zip(centre, half))
    hi = ", ".join(f"{c + h:.4f}" for c, h in zip(centre, half))
    return f"{{low: [{lo}], high: [{hi}]}}"


LAYER_RISE = 0.0008
"""Each layer is sampled this much higher than the nominal slot, on top of the table's 0.2-0.8 mm
gap: a block is laid relative to the marker, not to the blocks under it, and with a fixed gap a
block laid 0.8 mm up left the one above it 0.6 mm inside it (every candidate over the middle of
a tower layer was then "inside" the block below, and none was tried)."""


def _slot_region(k: int, s: Slot) -> str:
    way = "across" if s.across else "along"
    layer = round(s.z / st.BH)
    rise = layer * LAYER_RISE
    return (f"  loc_block_{k}:\n"
            f"    meaning: a slot of layer {layer}, ({s.x:.3f}, {s.y:.3f}) m from the marker, {way} it\n"
            f"    position: {_box((s.x, s.y, s.z + 0.0005 + rise / 2), (0.0012, 0.0012, 0.0025 + rise / 2))}\n"
            f"    sample: {_box((s.x, s.y, s.z + 0.0005 + rise), (0.0005, 0.0005, 0.0003))}\n"
            f"    orientation: {QUARTER if s.across else IDENTITY}\n"
            f"    tolerance: 0.05\n")


YAML_HEAD = """\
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
"""


def expert_yaml() -> str:
    """The regions: the fixed ones, the base relations and side grasp of the arches
    (:mod:`end_slots`), then every slot's (a flat slot the arches use another way too, as the
    marker's own, gets the merged region of :func:`end_slots.place_boxes`)."""
    from lamp_pddl.domains.jenga import end_slots as es
    from lamp_pddl.domains.jenga.grasp_regions import SIDE_REGIONS

    slots, _ = model_slots()
    model = es.end_model()
    number = model.number()
    out = [YAML_HEAD, SIDE_REGIONS]
    boxes = model.base_boxes()
    out += [es.base_region(k, r, boxes[k], toward)
            for (r, toward), k in sorted(model.bases.items(), key=lambda item: item[1]) if k > 2]
    for k, s in enumerate(slots, start=1):
        place = es.flat_place(s)
        out.append(es.place_region(k, model, place) if len(model.ways.get(place, ())) > 1 else _slot_region(k, s))
    out += [es.place_region(number[p], model, p) for p in model.new]
    return "".join(out)


def expert_pddl() -> str:
    from lamp_pddl.domains.jenga.expert_actions import expert_pddl as pddl

    return pddl()


def write(directory: Path) -> None:
    write_model(directory, expert_yaml(), expert_pddl())


if __name__ == "__main__":
    write(target(__file__))
