"""Writes the Jenga expert model (``expert/domain.pddl`` and ``expert/expert.yaml``).

The hand-written Jenga model knows where the blocks of its structures lie relative to the goal
marker: one *slot* relation ``loc_block_k`` per distinct block pose (relative to the marker,
which sits at the structure's first slot) of the flat structures of :mod:`structures` (towers,
flat and crossed stacks, walls, the pyramid), the paper's AtGoal for a structure with one goal
location. Placements are relative to the marker (a body that never moves), so their errors do
not add up over a tall tower. What a placement needs is physics, not an order: a block may be
laid at a slot only while the slots of the layer above that overlap it are empty
(``free_loc_block_k``: "slot k of the marker is empty", true or false in the abstraction of any
state), as a tower's side block cannot go under the middle block above it.

That is also all the model says about support: every block under another must be laid first (it
could never be laid after), so a plan reaching the goal lays each block on blocks already there
(a pyramid block on both below it). Naming the supporting blocks as parameters would ground each
placement once per block, or per pair of blocks (40,000 operators for an 18-block tower, most of
them pyramid and wall placements). A slot that is a slot of several structures is one relation,
and its room-above rule covers them all (the other structures' slots stay empty).

Hand-typing some forty slots and what lies above each would invite typos, so this module derives them
from :mod:`structures` and prints both files; ``tests/test_expert.py`` checks the committed
files are its output (``python -m lamp_pddl.domains.jenga.expert_model`` rewrites them). Blocks
on end (arches, stonehenge, the arch on a tower) are not modelled: of such a goal the vocabulary
expresses only the first block, at the marker (which stands on end with it), so the goal
transcription reports the others as goals the model cannot say (``GoalTranscriptionError``).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lamp_pddl.geometry import Pose

from lamp_pddl.domains.expert_files import action_text, target, write_model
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
    slots, _ = model_slots()
    return YAML_HEAD + "".join(_slot_region(k, s) for k, s in enumerate(slots, start=1))


PDDL_HEAD = """\
; Jenga, hand-written expert model (the STAMP baseline of the LAMP paper): towers, stacks,
; pyramids and walls of flat blocks, built by Tiago from blocks lying in the supply.
; WRITTEN BY domains/jenga/expert_model.py (python -m lamp_pddl.domains.jenga.expert_model); do not edit.
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   base_block_1     a block lying on the table in reach in front of the base, across its heading
;   base_loc_1/2     the goal marker in reach of the base, along / across its heading
;   base_gripper_1/2 the arm tucked (the start pose) / the hand raised to drive (empty or holding)
;   gripper_block_1/2 the open hand on / the hand holding a block, palm down on its top face, fingers across
;   table_block_1    the block lies flat on the table
;   loc_block_k      the block lies at slot k of the structures about the marker (expert.yaml)
;   t1_t2_0          in none of the pair's regions
;   free_gripper_block_k  region k of the hand has room for a block (2: the hand is empty)
;   free_loc_block_k      slot k is empty
; A block comes from the supply (flat on the table at no slot) in one grasp (fingers across it, so
; the base faces across the block at the pick and across the block's slot at the placement) and is
; laid at a slot while the slots on it are empty: a block under another is laid first, so each is
; laid on blocks already there; the order is the planner's choice. The robot drives with the hand
; raised; a drive takes every other block and marker out of reach (forall/when); where one stays
; in reach after all, the solver sees it in the refined state.
(define (domain jenga_expert)
 (:requirements :strips :typing :conditional-effects)
 (:types base gripper table block loc)
"""


def _resets(blocks: str = "", locs: str = "", loc_relations=(1, 2)) -> str:
    nb = "".join(f" (not (= ?o ?{v}))" for v in blocks.split())
    nl = "".join(f" (not (= ?o ?{v}))" for v in locs.split())
    out = [f"   (forall (?o - block) (when (and (base_block_1 ?b ?o){nb}) (and (not (base_block_1 ?b ?o)) "
           f"(base_block_0 ?b ?o))))"]
    out += [f"   (forall (?o - loc) (when (and (base_loc_{k} ?b ?o){nl}) (and (not (base_loc_{k} ?b ?o)) "
            f"(base_loc_0 ?b ?o))))" for k in loc_relations]
    return "\n" + "\n".join(out)


def _predicates(n: int) -> str:
    slots = " ".join(f"(loc_block_{k} ?m - loc ?p - block)" for k in range(n + 1))
    free = " ".join(f"(free_loc_block_{k} ?m - loc)" for k in range(1, n + 1))
    return (" (:predicates\n"
            "  (base_block_0 ?b - base ?p - block) (base_block_1 ?b - base ?p - block)\n"
            "  (base_loc_0 ?b - base ?m - loc) (base_loc_1 ?b - base ?m - loc) (base_loc_2 ?b - base ?m - loc)\n"
            "  (base_gripper_0 ?b - base ?g - gripper) (base_gripper_1 ?b - base ?g - gripper) "
            "(base_gripper_2 ?b - base ?g - gripper)\n"
            "  (gripper_block_0 ?g - gripper ?p - block) (gripper_block_1 ?g - gripper ?p - block) "
            "(gripper_block_2 ?g - gripper ?p - block)\n"
            "  (table_block_0 ?t - table ?p - block) (table_block_1 ?t - table ?p - block)\n"
            f"  {slots}\n"
            "  (free_gripper_block_1 ?g - gripper) (free_gripper_block_2 ?g - gripper)\n"
            f"  {free})\n")


FIXED_ACTIONS = """
 ; raise the tucked arm (the start pose) to the driving pose
 (:action raise_arm
  :parameters (?b - base ?g - gripper)
  :precondition (and (base_gripper_1 ?b ?g) (free_gripper_block_2 ?g))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_1 ?b ?g))))

 ; drive, empty-handed with the hand raised, until a block lying on the table is in reach
 (:action drive_to_block
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_gripper_2 ?b ?g) (free_gripper_block_2 ?g) (table_block_1 ?t ?p))
  :effect (and (base_block_1 ?b ?p) (not (base_block_0 ?b ?p))@RESETS_P@))

 ; the open hand goes down onto the top face of a block in the supply (on the table, at no slot)
 (:action approach
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (base_block_1 ?b ?p) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g)
                     (free_gripper_block_2 ?g) (table_block_1 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (gripper_block_1 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_1 ?g)) (not (base_gripper_2 ?b ?g))))

 ; take hold
 (:action grasp
  :parameters (?g - gripper ?p - block)
  :precondition (and (gripper_block_1 ?g ?p) (free_gripper_block_2 ?g))
  :effect (and (gripper_block_2 ?g ?p) (free_gripper_block_1 ?g) (not (gripper_block_1 ?g ?p)) (not (free_gripper_block_2 ?g))))

 ; pull the held block a few cm up off the table (straight up, out from between its neighbours)
 (:action pull_up
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p) (base_block_1 ?b ?p))
  :effect (and (table_block_0 ?t ?p) (base_block_0 ?b ?p) (not (table_block_1 ?t ?p)) (not (base_block_1 ?b ?p))))

 ; raise the held block to the driving pose
 (:action lift
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))

 ; drive, holding a block with the hand raised, until the marker is in reach along the base's heading
 ; (to lay the block across the marker)
 (:action drive_along_marker
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_1 ?b ?m) (not (base_loc_0 ?b ?m)) (not (base_loc_2 ?b ?m))@RESETS_PM@))

 ; ... or across it (to lay the block along the marker)
 (:action drive_across_marker
  :parameters (?b - base ?g - gripper ?p - block ?m - loc)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_loc_2 ?b ?m) (not (base_loc_0 ?b ?m)) (not (base_loc_1 ?b ?m))@RESETS_PM@))
"""

END_ACTIONS = """
 ; let go of a placed block
 (:action release
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_2 ?g ?p) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_1 ?g ?p) (free_gripper_block_2 ?g) (not (gripper_block_2 ?g ?p)) (not (free_gripper_block_1 ?g))))

 ; raise the open hand from the block it let go of to the driving pose
 (:action retreat
  :parameters (?b - base ?g - gripper ?p - block)
  :precondition (and (gripper_block_1 ?g ?p) (free_gripper_block_2 ?g) (base_gripper_0 ?b ?g))
  :effect (and (gripper_block_0 ?g ?p) (free_gripper_block_1 ?g) (base_gripper_2 ?b ?g)
               (not (gripper_block_1 ?g ?p)) (not (base_gripper_0 ?b ?g))))
)
"""


def _placement(slot: Slot, number: dict[Slot, int], above: list[Slot]) -> str:
    k = number[slot]
    on_table = slot.z < st.BH / 2
    pre = ["(gripper_block_2 ?g ?p)", "(base_gripper_2 ?b ?g)", f"(base_loc_{1 if slot.across else 2} ?b ?m)",
           "(loc_block_0 ?m ?p)", "(table_block_0 ?t ?p)", f"(free_loc_block_{k} ?m)"]
    pre += [f"(free_loc_block_{number[t]} ?m)" for t in above]
    add = [f"(loc_block_{k} ?m ?p)", "(base_gripper_0 ?b ?g)"] + (["(table_block_1 ?t ?p)"] if on_table else [])
    dele = ["(loc_block_0 ?m ?p)", f"(free_loc_block_{k} ?m)", "(base_gripper_2 ?b ?g)"] \
        + (["(table_block_0 ?t ?p)"] if on_table else [])
    where = "on the table" if on_table else f"in layer {round(slot.z / st.BH)}"
    room = f", while slots {', '.join(str(number[t]) for t in above)} on it are empty" if above else ""
    return action_text(f"lay the held block at slot {k} ({where}){room}", f"place_at_slot_{k}",
                       "?b - base ?g - gripper ?p - block ?t - table ?m - loc", pre, add, dele)


def expert_pddl() -> str:
    slots, above = model_slots()
    number = {s: k for k, s in enumerate(slots, start=1)}
    fixed = FIXED_ACTIONS.replace("@RESETS_P@", _resets("p", "")).replace("@RESETS_PM@", _resets("p", "m"))
    out = [PDDL_HEAD, _predicates(len(slots)), fixed] + [_placement(s, number, above[s]) for s in slots]
    out.append(END_ACTIONS)
    return "".join(out)


def write(directory: Path) -> None:
    write_model(directory, expert_yaml(), expert_pddl())


if __name__ == "__main__":
    write(target(__file__))
