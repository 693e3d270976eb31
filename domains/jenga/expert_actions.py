"""The actions of the Jenga expert model (``expert/domain.pddl``), printed from its slots.

:mod:`expert_model` derives the flat structures' slots and :mod:`end_slots` the arch
structures' places; this module prints the domain: the fixed actions (the arm, drives to a block,
the two grasps, release and retreat), one drive to the marker per base relation and grasp that a
placement needs, and one placement per slot, way and base relation.
"""
from __future__ import annotations

from lamp_pddl.domains.expert_files import action_text
from lamp_pddl.domains.jenga import end_slots as es
from lamp_pddl.domains.jenga import expert_model as em
from lamp_pddl.domains.jenga import structures as st

PDDL_HEAD = """\
; Jenga, hand-written expert model (the STAMP baseline of the LAMP paper): towers, stacks,
; pyramids, walls, arches and a ring of arches, built by Tiago from blocks lying in the supply.
; WRITTEN BY domains/jenga/expert_model.py (python -m lamp_pddl.domains.jenga.expert_model); do not edit.
; Relation names are lamp_pddl's vocabulary so the same solver runs it; expert.yaml holds the
; hand-coded region (classifier and sampler) of every t1_t2_k with k >= 1:
;   base_block_1/2   a block lying on the table in reach in front of the base, across / along its heading
;   base_loc_1/2     the goal marker lying flat in reach of the base, along / across its heading
;   base_loc_k       (k > 2) the marker in reach, lying flat or on end, the heading along one of its axes
;                    (some: outside the ring of arches, facing its centre)
;   base_gripper_1/2 the arm tucked (the start pose) / the hand raised to drive (empty or holding)
;   base_table_1     the base at an end of the table, facing it, the staging spot in reach
;   gripper_block_1/2 the open hand on / the hand holding a block, palm down on its top face, fingers across
;   gripper_block_3/4 the same at the side grasp: 3.5 cm from one end, fingers along the block
;   gripper_block_5/6 the same at the top grasp of a block on end: palm on its upper end face
;   gripper_block_7/8 the same as 1/2, 5 cm from one end (to stand the block at the staging spot)
;   table_block_1/2/3 the block lies flat / stands on end on the table / stands at the staging spot
;   loc_block_k      the block is at slot k of the structures about the marker (expert.yaml)
;   t1_t2_0          in none of the pair's regions
;   free_gripper_block_k  region k of the hand has room for a block (2, 4, 6, 8: the hand is empty)
;   free_loc_block_k      slot k is empty
;   free_table_block_3    the staging spot is empty
; A block comes from the supply (flat on the table at no slot). Laid flat, it is taken by the
; palm grasp (fingers across it; the base faces along the block at the pick, from the end of the
; table at its supply column, and across it at the placement); stood on end, by the side grasp
; (the base faces along it at the pick, and faces the wide face the palm holds at the
; placement), or, for the ring, stood at the staging spot and taken again by the top grasp. It
; is put at a slot while the slots on it (and, laid flat or by the top grasp, the higher ones in
; the hand's way) are empty: a block under another is put first, so each is put on blocks
; already there; the order is the planner's choice. The robot drives with the hand raised; a
; drive takes every other block and marker out of reach (forall/when); where one stays in reach
; after all, the solver sees it in the refined state.
(define (domain jenga_expert)
 (:requirements :strips :typing :conditional-effects)
 (:types base gripper table block loc)
"""
BLOCK_RELATIONS = (1, 2)
"""base_block_k: the two ways a drive leaves a block in front of the base."""


def _resets(n_locs: int, blocks: str = "", locs: str = "", tables: str = "") -> str:
    nb = "".join(f" (not (= ?o ?{v}))" for v in blocks.split())
    nl = "".join(f" (not (= ?o ?{v}))" for v in locs.split())
    nt = "".join(f" (not (= ?o ?{v}))" for v in tables.split())
    out = [f"   (forall (?o - block) (when (and (base_block_{k} ?b ?o){nb}) (and (not (base_block_{k} ?b ?o)) "
           f"(base_block_0 ?b ?o))))" for k in BLOCK_RELATIONS]
    out += [f"   (forall (?o - loc) (when (and (base_loc_{k} ?b ?o){nl}) (and (not (base_loc_{k} ?b ?o)) "
            f"(base_loc_0 ?b ?o))))" for k in range(1, n_locs + 1)]
    out += [f"   (forall (?o - table) (when (and (base_table_1 ?b ?o){nt}) (and (not (base_table_1 ?b ?o)) "
            f"(base_table_0 ?b ?o))))"]
    return "\n" + "\n".join(out)


def _atoms(name: str, params: str, ks) -> str:
    return " ".join(f"({name}_{k} {params})" for k in ks)


def _predicates(n_slots: int, n_locs: int) -> str:
    return (" (:predicates\n"
            f"  {_atoms('base_block', '?b - base ?p - block', range(3))}\n"
            f"  {_atoms('base_loc', '?b - base ?m - loc', range(n_locs + 1))}\n"
            f"  {_atoms('base_gripper', '?b - base ?g - gripper', range(3))}\n"
            f"  {_atoms('base_table', '?b - base ?t - table', range(2))}\n"
            f"  {_atoms('gripper_block', '?g - gripper ?p - block', range(9))}\n"
            f"  {_atoms('table_block', '?t - table ?p - block', range(4))}\n"
            f"  {_atoms('loc_block', '?m - loc ?p - block', range(n_slots + 1))}\n"
            f"  {_atoms('free_gripper_block', '?g - gripper', range(1, 9))}\n"
            f"  {_atoms('free_table_block', '?t - table', range(1, 4))}\n"
            f"  {_atoms('free_loc_block', '?m - loc', range(1, n_slots + 1))})\n")


EMPTY = "(free_gripper_block_2 ?g) (free_gripper_block_4 ?g) (free_gripper_block_6 ?g) (free_gripper_block_8 ?g)"
"""The hand holds nothing: neither grasp's holding region has a block."""

FIXED_ACTIONS = f"""
 ; raise the tucked arm (the start pose) to the driving pose
 (:action raise_arm
  :parameters (?b - base ?g - gripper)
  :precondition (and (base_gripper_1 ?b ?g) {EMPTY})
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_1 ?b ?g))))

 ; drive, empty-handed with the hand raised, until a block lying on the table is in reach across
 ; the base's heading (for the palm grasp) ...
 (:action drive_to_block
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_gripper_2 ?b ?g) {EMPTY} (table_block_1 ?t ?p))
  :effect (and (base_block_1 ?b ?p) (base_table_0 ?b ?t) (not (base_block_0 ?b ?p)) (not (base_block_2 ?b ?p))
               (not (base_table_1 ?b ?t))@RESETS_P@))

 ; ... or along it (for the side grasp, or the palm grasp from a table end)
 (:action drive_along_block
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_gripper_2 ?b ?g) {EMPTY} (table_block_1 ?t ?p))
  :effect (and (base_block_2 ?b ?p) (base_table_0 ?b ?t) (not (base_block_0 ?b ?p)) (not (base_block_1 ?b ?p))
               (not (base_table_1 ?b ?t))@RESETS_P@))
"""

GRASPS = {"palm": (1, 2), "side": (3, 4), "top": (5, 6), "stage": (7, 8)}
"""The grasps' open-hand and holding relations (gripper_block_k)."""


APPROACHES = {"palm": ((2, "_along"),), "side": ((2, ""), (1, "_across")), "stage": ((2, ""),)}
"""Per grasp, the base_block relations a pick is made from: the palm grasp from along the block
(fingers to one side: from the end of the table at its supply column, so the arm passes over
no other column, and none of the supply's rows); the side grasp from along it (fingers ahead)
or across it (fingers to one side: from the supply's edge, the arm then passes over no other
supply block); the palm grasp near one end (to stand the block at the staging spot) as the
palm grasp."""
SUFFIX = {"palm": "", "side": "_side", "top": "_top", "stage": "_stage"}
"""Action names per grasp (the palm grasp keeps its old names)."""


def _grasp_actions(grasp: str) -> str:
    """Approach, grasp, pull up and lift for one grasp (the palm grasp keeps its old names)."""
    o, h = GRASPS[grasp]
    sfx = SUFFIX[grasp]
    free = " ".join(f"(free_gripper_block_{k} ?g)" for k in range(1, 9))
    out = []
    for base, way in APPROACHES[grasp]:
        how = {"palm": "the open hand goes down onto the top face of a block in the supply (on the table, at no slot)",
               "side": "... or onto its top face near one end, fingers along it (the side grasp)",
               "stage": "... or onto its top face 5 cm from one end, fingers across it (to stand it at the staging spot)",
               }[grasp] + f", the block {'across' if base == 1 else 'along'} the base's heading"
        out.append(f"\n ; {how}\n"
                   f" (:action approach{sfx}{way}\n"
                   "  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)\n"
                   f"  :precondition (and (base_block_{base} ?b ?p) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) "
                   f"{free}\n"
                   "                     (table_block_1 ?t ?p) (loc_block_0 ?m ?p))\n"
                   f"  :effect (and (gripper_block_{o} ?g ?p) (base_gripper_0 ?b ?g)\n"
                   f"               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_{o} ?g)) "
                   "(not (base_gripper_2 ?b ?g))))\n")
    out.append("\n ; take hold\n"
               f" (:action grasp{sfx}\n"
               "  :parameters (?g - gripper ?p - block)\n"
               f"  :precondition (and (gripper_block_{o} ?g ?p) {EMPTY})\n"
               f"  :effect (and (gripper_block_{h} ?g ?p) (free_gripper_block_{o} ?g) (not (gripper_block_{o} ?g ?p)) "
               f"(not (free_gripper_block_{h} ?g))))\n")
    for base, way in APPROACHES[grasp]:
        out.append("\n ; pull the held block a few cm up off the table (straight up, out from between its neighbours)\n"
                   f" (:action pull_up{sfx}{way}\n"
                   "  :parameters (?b - base ?g - gripper ?p - block ?t - table)\n"
                   f"  :precondition (and (gripper_block_{h} ?g ?p) (base_gripper_0 ?b ?g) (table_block_1 ?t ?p) "
                   f"(base_block_{base} ?b ?p))\n"
                   f"  :effect (and (table_block_0 ?t ?p) (base_block_0 ?b ?p) (not (table_block_1 ?t ?p)) "
                   f"(not (base_block_{base} ?b ?p))))\n")
    out.append("\n ; raise the held block to the driving pose\n"
               f" (:action lift{sfx}\n"
               "  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)\n"
               f"  :precondition (and (gripper_block_{h} ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) "
               "(loc_block_0 ?m ?p))\n"
               "  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))\n")
    return "".join(out)


STAGING_ACTIONS = f"""
 ; drive, holding a block by the palm grasp near one end with the hand raised, to an end of the table, the
 ; staging spot ahead (a block whose place has no room for the side grasp is stood there first,
 ; and taken again by the top grasp)
 (:action drive_to_staging
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_8 ?g ?p) (base_gripper_2 ?b ?g))
  :effect (and (base_table_1 ?b ?t) (not (base_table_0 ?b ?t))@RESETS_T@))

 ; stand the held block on end at the staging spot, while it is empty: turned a quarter about its
 ; width, the held end up, the palm then against a wide face, the fingers across it (level); any
 ; block of the supply can be taken so, where the side grasp finds no room between neighbours
 (:action stand_at_staging
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_8 ?g ?p) (base_gripper_2 ?b ?g) (base_table_1 ?b ?t) (table_block_0 ?t ?p)
                     (loc_block_0 ?m ?p) (free_table_block_3 ?t))
  :effect (and (table_block_3 ?t ?p) (base_gripper_0 ?b ?g)
               (not (table_block_0 ?t ?p)) (not (free_table_block_3 ?t)) (not (base_gripper_2 ?b ?g))))

 ; the open hand goes down onto the upper end of the block standing at the staging spot (the top grasp)
 (:action approach_top
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (base_table_1 ?b ?t) (base_gripper_2 ?b ?g) (gripper_block_0 ?g ?p) (table_block_3 ?t ?p)
                     {" ".join(f"(free_gripper_block_{k} ?g)" for k in range(1, 9))})
  :effect (and (gripper_block_5 ?g ?p) (base_gripper_0 ?b ?g)
               (not (gripper_block_0 ?g ?p)) (not (free_gripper_block_5 ?g)) (not (base_gripper_2 ?b ?g))))

 ; take hold
 (:action grasp_top
  :parameters (?g - gripper ?p - block)
  :precondition (and (gripper_block_5 ?g ?p) {EMPTY})
  :effect (and (gripper_block_6 ?g ?p) (free_gripper_block_5 ?g) (not (gripper_block_5 ?g ?p)) (not (free_gripper_block_6 ?g))))

 ; lift the held block a few cm off the staging spot
 (:action pull_up_top
  :parameters (?b - base ?g - gripper ?p - block ?t - table)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_0 ?b ?g) (table_block_3 ?t ?p))
  :effect (and (table_block_0 ?t ?p) (free_table_block_3 ?t) (not (table_block_3 ?t ?p))))

 ; raise the held block to the driving pose
 (:action lift_top
  :parameters (?b - base ?g - gripper ?p - block ?t - table ?m - loc)
  :precondition (and (gripper_block_6 ?g ?p) (base_gripper_0 ?b ?g) (table_block_0 ?t ?p) (loc_block_0 ?m ?p))
  :effect (and (base_gripper_2 ?b ?g) (not (base_gripper_0 ?b ?g))))
"""


def _end_actions(grasp: str) -> str:
    o, h = GRASPS[grasp]
    sfx = SUFFIX[grasp]
    what = {"palm": "a placed block", "side": "a block stood on end (the side grasp)",
            "top": "a block stood on end (the top grasp)", "stage": "a block stood at the staging spot"}[grasp]
    return (f"\n ; let go of {what}\n"
            f" (:action release{sfx}\n"
            "  :parameters (?b - base ?g - gripper ?p - block)\n"
            f"  :precondition (and (gripper_block_{h} ?g ?p) (base_gripper_0 ?b ?g))\n"
            f"  :effect (and (gripper_block_{o} ?g ?p) (free_gripper_block_{h} ?g) (not (gripper_block_{h} ?g ?p)) "
            f"(not (free_gripper_block_{o} ?g))))\n"
            "\n ; raise the open hand from the block it let go of to the driving pose\n"
            f" (:action retreat{sfx}\n"
            "  :parameters (?b - base ?g - gripper ?p - block)\n"
            f"  :precondition (and (gripper_block_{o} ?g ?p) (free_gripper_block_{h} ?g) (base_gripper_0 ?b ?g))\n"
            f"  :effect (and (gripper_block_0 ?g ?p) (free_gripper_block_{o} ?g) (base_gripper_2 ?b ?g)\n"
            f"               (not (gripper_block_{o} ?g ?p)) (not (base_gripper_0 ?b ?g))))\n")


OLD_DRIVES = {(1, "palm"): ("drive_along_marker", "until the marker lies flat in reach along the base's heading "
                            "(to lay the block across the marker)"),
              (2, "palm"): ("drive_across_marker", "... or across it (to lay the block along the marker)")}


def _drive(k: int, grasp: str, rotation: tuple[float, ...], n_locs: int) -> str:
    name, why = OLD_DRIVES.get((k, grasp), (f"drive_to_marker_{k}{'' if grasp == 'palm' else '_' + grasp}",
                                            f"until base_loc_{k} holds (the marker "
                                            f"{'on end' if es.on_end(rotation) else 'lying flat'}, the heading "
                                            f"{es.heading_text(rotation)})"))
    held = GRASPS[grasp][1]
    pre = [f"(gripper_block_{held} ?g ?p)", "(base_gripper_2 ?b ?g)"]
    add = [f"(base_loc_{k} ?b ?m)"]
    dele = ["(base_loc_0 ?b ?m)"] + [f"(base_loc_{j} ?b ?m)" for j in range(1, n_locs + 1) if j != k]
    text = action_text(f"drive, holding a block ({grasp} grasp) with the hand raised, {why}", name,
                       "?b - base ?g - gripper ?p - block ?m - loc", pre, add, dele)
    return text.replace("\n               (not", _resets(n_locs, "p", "m") + "\n               (not", 1)


WAY_GRASP = {"flat": "palm", "end": "side", "top": "top"}
"""The grasp a block is put at a place with, per way."""


def _placement(k: int, level: int, way: str, base: int, above: list[int], new: bool) -> str:
    """Put the held block at slot ``k``: laid flat (palm grasp) or stood on end (side or top grasp)."""
    on_table = level == 0
    held = GRASPS[WAY_GRASP[way]][1]
    table = "table_block_1" if way == "flat" else "table_block_2"
    pre = [f"(gripper_block_{held} ?g ?p)", "(base_gripper_2 ?b ?g)", f"(base_loc_{base} ?b ?m)",
           "(loc_block_0 ?m ?p)", "(table_block_0 ?t ?p)", f"(free_loc_block_{k} ?m)"]
    pre += [f"(free_loc_block_{t} ?m)" for t in above]
    add = [f"(loc_block_{k} ?m ?p)", "(base_gripper_0 ?b ?g)"] + ([f"({table} ?t ?p)"] if on_table else [])
    dele = ["(loc_block_0 ?m ?p)", f"(free_loc_block_{k} ?m)", "(base_gripper_2 ?b ?g)"] \
        + (["(table_block_0 ?t ?p)"] if on_table else [])
    where = "on the table" if on_table else f"at level {level}"
    what = "on it or in the hand's way" if way in ("flat", "top") else "on it"
    room = f", while slots {', '.join(map(str, above))} {what} are empty" if above else ""
    verb = {"flat": "lay the held block", "end": "stand the held block on end",
            "top": "stand the held block (top grasp) on end"}[way]
    name = {"flat": "place", "end": "stand", "top": "stand_top"}[way] + f"_at_slot_{k}" + (f"_{base}" if new else "")
    whence = f" from base_loc_{base}" if new else ""
    return action_text(f"{verb} at slot {k} ({where}){room}{whence}", name,
                       "?b - base ?g - gripper ?p - block ?t - table ?m - loc", pre, add, dele)


def expert_pddl() -> str:
    slots, flat_above = em.model_slots()
    model = es.end_model()
    number = model.number()
    n_slots = len(slots) + len(model.new)
    n_locs = len(model.bases)
    above = {number[es.flat_place(s)]: {number[es.flat_place(t)] for t in flat_above[s]} for s in slots}
    for p, on in model.above.items():
        above.setdefault(number[p], set()).update(number[t] for t in on)
    rotation = {k: r for (r, _), k in model.bases.items()}
    placements = sorted({(number[p], w.kind, b) for p, w, b in model.actions()})  # a place two structures share
    drives = sorted({(1, "palm"), (2, "palm")} | {(b, WAY_GRASP[kind]) for _, kind, b in placements})
    out = [PDDL_HEAD, _predicates(n_slots, n_locs), FIXED_ACTIONS.replace("@RESETS_P@", _resets(n_locs, "p", "", "t")),
           _grasp_actions("palm"), _grasp_actions("side"), _grasp_actions("stage"),
           STAGING_ACTIONS.replace("@RESETS_T@", _resets(n_locs, "p", "", "t"))]
    out += [_drive(k, g, rotation[k], n_locs) for k, g in drives]
    hand = em.hand_room(slots)
    for k, s in enumerate(slots, start=1):
        level = round(s.z / st.BH)
        room = {number[es.flat_place(t)] for t in hand[s]}  # the hand's room (expert_model.in_hand_room)
        out.append(_placement(k, level, "flat", 1 if s.across else 2, sorted(set(above.get(k, ())) | room), False))
    level = {number[p]: v for p, v in model.level.items()}
    in_the_way = {number[p]: {number[t] for t in ts} for p, ts in model.in_the_way.items()}
    for k, kind, b in sorted(placements):
        room = in_the_way.get(k, set()) if kind == "top" else set()  # the hand's room (end_slots.in_top_hand_room)
        out.append(_placement(k, level[k], kind, b, sorted(set(above.get(k, ())) | room), True))
    out += [_end_actions("palm"), _end_actions("side"), _end_actions("top"), _end_actions("stage"), ")\n"]
    return "".join(out)
