"""Writes the Keva expert model (``expert/domain.pddl`` and ``expert/expert.yaml``).

The hand-written Keva model knows where the planks of its structures stand relative to the goal
marker, as the Jenga one does (:mod:`lamp_pddl.domains.jenga.expert_model`): one *slot*
relation ``loc_plank_k`` per distinct plank pose (relative to the marker, which sits at the
structure's first slot) of the test structures (pis on end and on edge, stacked pis, the pi
tower, the stonehenge, flat towers and stacks, the row, the fort, the flat house), the paper's
AtGoal with one goal location. A plank is laid or stood at a slot while the slots that lie on it
are empty (``free_loc_plank_k``), so every plank under another goes first and each is put on
planks already there, and while the higher slots near it, which the hand would meet, are empty
too (:mod:`slots`); the order is otherwise the planner's choice.

Why slots, not plank-plank relations: a placement stating its relations to the planks it stands
on names them as parameters (a cross plank on two legs: three planks), and the model that did
so grounded 146,670 operators for the 30 planks of ``twin_stacked_pi_30``; Fast Downward found
no plan in 300 s (docs/results/structures.md). A slot placement names one plank.

Hand-typing some hundred slots and what lies on and near each would invite typos, so
:mod:`slots` derives them from :mod:`structures` and this module prints both files; ``tests/test_expert.py`` checks the
committed files are its output (``python -m lamp_pddl.domains.keva.expert_model`` rewrites them).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from lamp_pddl.domains.expert_files import action_text, target, write_model
from lamp_pddl.domains.keva.slots import TOLERANCE, Slot, SlotModel, Way, model_slots, region_boxes


def _box(lo: np.ndarray, hi: np.ndarray) -> str:
    return f"{{low: [{', '.join(f'{v:.4f}' for v in lo)}], high: [{', '.join(f'{v:.4f}' for v in hi)}]}}"


def _slot_region(k: int, model: SlotModel, s: Slot) -> str:
    classify, sample = region_boxes(model, s)
    q = ", ".join(f"{v:.8f}" for v in s.quaternion())
    way = " or ".join({"end": "stands on end", "edge": "stands on edge", "flat": "lies flat"}[w.kind]
                      for w in model.ways[s])
    return (f"  loc_plank_{k}:\n"
            f"    meaning: the plank {way} at a slot of level {model.level[s]}, "
            f"({', '.join(f'{v:.3f}' for v in s.position)}) m from the marker\n"
            f"    position: {_box(*classify)}\n"
            f"    sample: {_box(*sample)}\n"
            f"    orientation: [{q}]\n"
            f"    tolerance: {TOLERANCE}\n")


YAML_HEAD = """\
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
"""


def expert_yaml() -> str:
    model = model_slots()
    return YAML_HEAD + "".join(_slot_region(k, model, s) for k, s in enumerate(model.slots, start=1))


PDDL_HEAD = """\
; Keva planks, hand-written expert model (the STAMP baseline of the LAMP paper): pis on end and
; on edge, stacked pis, the pi tower, the stonehenge, flat towers, stacks, the row, the fort and
; the flat house, built by the Panda from planks lying in the supply.
; WRITTEN BY domains/keva/expert_model.py (python -m lamp_pddl.domains.keva.expert_model); do not edit.
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   gripper_plank_1/2  the open hand at / the hand holding a face grasp (from above a lying plank)
;   gripper_plank_3/4  the open hand at / the hand holding a top grasp (over a standing plank's end)
;   gripper_plank_5/6  the open hand at / the hand holding an edge grasp (over its long edge)
;   table_plank_1    the plank lies flat on the table (the supply, or a slot on the table)
;   table_plank_2    the plank stands on end on the table in the build area
;   table_plank_3    the plank stands on end in a staging corner (on its way to a slot)
;   table_plank_4    the plank stands on its long edge on the table
;   loc_plank_k      the plank is at slot k of the structures about the marker (expert.yaml)
;   t1_t2_0          in none of the pair's regions (table_plank_0: off the table, higher up)
;   free_gripper_plank_k  region k of the hand has room for a plank (2, 4, 6: the hand is empty)
;   free_loc_plank_k      slot k is empty
; A plank comes from the supply (flat on the table at no slot). It is laid flat at its slot in
; one motion from the supply (no "lift" step, so it cannot be let go in mid-air), or stood on
; end in a staging corner, let go, taken again from the top (or over its edge) at once and
; carried to its slot, on end (or on edge). A
; plank is put at a slot while the slots on it are empty (a plank under another is put first, so
; each is put on planks already there) and so are the higher slots near it, which the hand
; would meet; the order is otherwise the planner's choice.
(define (domain keva_expert)
 (:requirements :strips :typing)
 (:types gripper table loc plank)
"""


def _predicates(n: int) -> str:
    slots = " ".join(f"(loc_plank_{k} ?m - loc ?p - plank)" for k in range(n + 1))
    free = " ".join(f"(free_loc_plank_{k} ?m - loc)" for k in range(1, n + 1))
    return (" (:predicates\n"
            "  (gripper_plank_0 ?g - gripper ?p - plank) (gripper_plank_1 ?g - gripper ?p - plank) "
            "(gripper_plank_2 ?g - gripper ?p - plank)\n"
            "  (gripper_plank_3 ?g - gripper ?p - plank) (gripper_plank_4 ?g - gripper ?p - plank)\n"
            "  (gripper_plank_5 ?g - gripper ?p - plank) (gripper_plank_6 ?g - gripper ?p - plank)\n"
            "  (table_plank_0 ?t - table ?p - plank) (table_plank_1 ?t - table ?p - plank) "
            "(table_plank_2 ?t - table ?p - plank)\n"
            "  (table_plank_3 ?t - table ?p - plank) (table_plank_4 ?t - table ?p - plank)\n"
            f"  {slots}\n"
            "  (free_gripper_plank_1 ?g - gripper) (free_gripper_plank_2 ?g - gripper) (free_gripper_plank_3 ?g - gripper)\n"
            "  (free_gripper_plank_4 ?g - gripper) (free_gripper_plank_5 ?g - gripper) (free_gripper_plank_6 ?g - gripper)\n"
            f"  {free})\n")


FIXED_ACTIONS = """
 ; the empty hand moves to a face grasp of a plank in the supply
 (:action approach_face
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g)
                     (free_gripper_plank_4 ?g) (free_gripper_plank_5 ?g) (free_gripper_plank_6 ?g) (table_plank_1 ?t ?p)
                     (loc_plank_0 ?m ?p))
  :effect (and (gripper_plank_1 ?g ?p) (not (gripper_plank_0 ?g ?p)) (not (free_gripper_plank_1 ?g))))

 ; close the fingers
 (:action grasp_face
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (free_gripper_plank_6 ?g)
                     (table_plank_1 ?t ?p))
  :effect (and (gripper_plank_2 ?g ?p) (free_gripper_plank_1 ?g)
               (not (gripper_plank_1 ?g ?p)) (not (free_gripper_plank_2 ?g))))

 ; carry it from the supply and stand it on end in a staging corner
 (:action stand_in_staging
  :parameters (?g - gripper ?p - plank ?t - table ?m - loc)
  :precondition (and (gripper_plank_2 ?g ?p) (table_plank_1 ?t ?p) (loc_plank_0 ?m ?p))
  :effect (and (table_plank_3 ?t ?p) (not (table_plank_1 ?t ?p))))

 ; open the fingers of a face grasp (the plank stands in a staging corner or lies at its slot)
 (:action release_face
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_2 ?g ?p))
  :effect (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (not (gripper_plank_2 ?g ?p)) (not (free_gripper_plank_1 ?g))))

 ; move the open hand away from a face grasp of a plank lying on the table (in the supply or at a slot)
 (:action retreat_face
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (table_plank_1 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p))))

 ; ... or lying at a slot higher up
 (:action retreat_face_high
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (table_plank_0 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p))))

 ; the open hand moves from the face of the plank it stood in a staging corner over its upper end
 ; (there is no retreat from a staged plank: it is taken again at once, so one plank stands there
 ; at a time)
 (:action regrasp_top
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g) (free_gripper_plank_4 ?g)
                     (free_gripper_plank_5 ?g) (free_gripper_plank_6 ?g) (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_3 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p)) (not (free_gripper_plank_3 ?g))))

 ; close the fingers
 (:action grasp_top
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_3 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (free_gripper_plank_6 ?g)
                     (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_4 ?g ?p) (free_gripper_plank_3 ?g)
               (not (gripper_plank_3 ?g ?p)) (not (free_gripper_plank_4 ?g))))

 ; open the fingers of a top grasp (the plank stands at its slot)
 (:action release_top
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_4 ?g ?p))
  :effect (and (gripper_plank_3 ?g ?p) (free_gripper_plank_4 ?g) (not (gripper_plank_4 ?g ?p)) (not (free_gripper_plank_3 ?g))))

 ; move the open hand away from a top grasp
 (:action retreat_top
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_3 ?g ?p) (free_gripper_plank_4 ?g))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_3 ?g) (not (gripper_plank_3 ?g ?p))))

 ; ... or from its face to its long edge, fingers across its thickness (to stand it on edge)
 (:action regrasp_edge
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_1 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_3 ?g) (free_gripper_plank_4 ?g)
                     (free_gripper_plank_5 ?g) (free_gripper_plank_6 ?g) (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_5 ?g ?p) (free_gripper_plank_1 ?g) (not (gripper_plank_1 ?g ?p)) (not (free_gripper_plank_5 ?g))))

 ; close the fingers
 (:action grasp_edge
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_5 ?g ?p) (free_gripper_plank_2 ?g) (free_gripper_plank_4 ?g) (free_gripper_plank_6 ?g)
                     (table_plank_3 ?t ?p))
  :effect (and (gripper_plank_6 ?g ?p) (free_gripper_plank_5 ?g)
               (not (gripper_plank_5 ?g ?p)) (not (free_gripper_plank_6 ?g))))

 ; open the fingers of an edge grasp (the plank stands on edge at its slot)
 (:action release_edge
  :parameters (?g - gripper ?p - plank)
  :precondition (and (gripper_plank_6 ?g ?p))
  :effect (and (gripper_plank_5 ?g ?p) (free_gripper_plank_6 ?g) (not (gripper_plank_6 ?g ?p)) (not (free_gripper_plank_5 ?g))))

 ; move the open hand away from an edge grasp of a plank standing on edge on the table
 (:action retreat_edge
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_5 ?g ?p) (free_gripper_plank_6 ?g) (table_plank_4 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_5 ?g) (not (gripper_plank_5 ?g ?p))))

 ; ... or higher up
 (:action retreat_edge_high
  :parameters (?g - gripper ?p - plank ?t - table)
  :precondition (and (gripper_plank_5 ?g ?p) (free_gripper_plank_6 ?g) (table_plank_0 ?t ?p))
  :effect (and (gripper_plank_0 ?g ?p) (free_gripper_plank_5 ?g) (not (gripper_plank_5 ?g ?p))))
"""


def _placement(slot: Slot, way: Way, number: dict[Slot, int], above: tuple[Slot, ...], in_the_way: tuple[Slot, ...],
               level: int) -> str:
    k = number[slot]
    if way.kind == "end":
        pre = ["(gripper_plank_4 ?g ?p)", "(table_plank_3 ?t ?p)"]
        table_add, table_del = ("table_plank_2" if level == 0 else "table_plank_0"), "table_plank_3"
        name, what = f"stand_at_slot_{k}", "carry the plank on end from the staging corner and stand it"
    elif way.kind == "edge":
        pre = ["(gripper_plank_6 ?g ?p)", "(table_plank_3 ?t ?p)"]
        table_add, table_del = ("table_plank_4" if level == 0 else "table_plank_0"), "table_plank_3"
        name, what = f"edge_at_slot_{k}", "carry the plank from the staging corner and stand it on edge"
    else:
        pre = ["(gripper_plank_2 ?g ?p)", "(table_plank_1 ?t ?p)"]
        table_add, table_del = (None, None) if level == 0 else ("table_plank_0", "table_plank_1")
        name, what = f"lay_at_slot_{k}", "carry the plank from the supply and lay it"
    pre += ["(loc_plank_0 ?m ?p)", f"(free_loc_plank_{k} ?m)"] \
        + [f"(free_loc_plank_{number[t]} ?m)" for t in sorted(above + in_the_way, key=number.get)]
    add = [f"(loc_plank_{k} ?m ?p)"] + ([f"({table_add} ?t ?p)"] if table_add else [])
    dele = ["(loc_plank_0 ?m ?p)", f"(free_loc_plank_{k} ?m)"] + ([f"({table_del} ?t ?p)"] if table_del else [])
    where = "on the table" if level == 0 else f"at level {level}"
    parts = ([f"slots {', '.join(str(number[t]) for t in above)} on it"] if above else []) \
        + ([f"slots {', '.join(str(number[t]) for t in in_the_way)} in the hand's way"] if in_the_way else [])
    room = f", while {' and '.join(parts)} are empty" if parts else ""
    return action_text(f"{what} at slot {k} ({where}){room}", name,
                       "?g - gripper ?p - plank ?t - table ?m - loc", pre, add, dele)


def expert_pddl() -> str:
    model = model_slots()
    number = {s: k for k, s in enumerate(model.slots, start=1)}
    out = [PDDL_HEAD, _predicates(len(model.slots)), FIXED_ACTIONS]
    out += [_placement(s, w, number, model.above[s], model.in_the_way[s], model.level[s]) for s in model.slots for w in model.ways[s]]
    out.append(")\n")
    return "".join(out)


def write(directory: Path) -> None:
    write_model(directory, expert_yaml(), expert_pddl())


if __name__ == "__main__":
    write(target(__file__))
