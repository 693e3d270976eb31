"""A first attempt that leaves where the robot stands to refinement (``--reach-first``).

A learned mobile-manipulation model says where the base stands relative to cans and tables, and
where the hand is relative to the tables, because the demonstrator drove and reached before each
grasp. Planned literally, a Cafe can takes 13-25 steps (drive to the can, drive to its table,
unfold the arm, hand to the table, approach, grasp, lift, tuck, drive, ...). The refiner does
not need those steps: an arm move whose target the arm cannot reach drives the base to where
whole-body IK puts it (:mod:`lamp_pddl.solve.reach`). Without the robot's placement relations
(the base to any body that is not a robot part, a gripper to the scenery; see
:func:`placement_predicates`) the same model plans five steps per can -- approach, grasp, place,
release, retreat -- and on the seed-0 200-demo Cafe model 8, 16, 20 and 24 cans were solved in
16-62 s, as fast as the hand-written model (``docs/results/structures.md``, "Cafe: an 80-demo
model whose plans never drive").

This is a predicate-abstraction relaxation (paper App. F) tried *first*, because it is cheap to
find out: the relaxed model plans and refines its top-k plans for a share of the time
(:data:`RELAXED_ATTEMPT`, :data:`LEARNED_SHARE`), and when that ends without a solve the solve
starts again with the whole model for the rest. It is the default for learned models
(:func:`default_share`); hand-written expert models are planned as written. Measured on the
200-demo models (``docs/results/experiments/reach-first``): with half the time and 20 relaxed plans, learned Cafe
solved 40 of 42 runs (24 without) and Dinner 38 (40 without), because the relaxed Dinner plans
of 6 or more objects did not refine and cost those tasks half their time. Those plans had put
glasses at bowls' markers, which :mod:`lamp_pddl.solve.placeable` rules out; with it, Cafe
solved 41 of 42 and Dinner 42 of 42 (round 4), and with all of the time for the relaxed attempt
(:data:`LEARNED_SHARE`) Cafe 42 of 42 (round 5).
"""
from __future__ import annotations

import time
from dataclasses import replace

from lamp_pddl.learn.objects import _is_marker
from lamp_pddl.learn.relations import free_name, relation_name


def placement_predicates(model, scene, grippers: set[str]) -> set[str]:
    """The model's relations of a robot part to where it stands: the base (any robot part but a
    gripper; ``grippers``: the robot's gripper frames, which are their learner types) to every
    body that is not a robot part, and a gripper to the scenery (fixed bodies and markers).
    Relations of a gripper to movable bodies (approach and grasp poses) and between robot parts
    (arm poses) stay."""
    bodies = {f.spec.type for f in scene.fixed} | {m.type for m in scene.movable}
    static = {f.spec.type for f in scene.fixed} | {m.type for m in scene.movable if _is_marker(m.shape)}
    robot = {t for t in model.types if t not in bodies}
    out: set[str] = set()
    for (t1, t2), regions in sorted(model.regions.items()):
        if t1 in robot and t2 not in robot and (t1 not in grippers or t2 in static):
            out |= {relation_name((t1, t2), k) for k in range(len(regions) + 1)}
            if (t1, t2) in model.free_pairs:
                out |= {free_name((t1, t2), k) for k in range(1, len(regions) + 1)}
    return out


def without_predicates(model, drop: set[str]):
    """``model`` with every atom and reset of the predicates in ``drop`` removed from its actions;
    an action left with no effect goes (a drive that only changed where the base stands)."""
    actions = []
    for a in model.actions:
        pre = tuple(x for x in a.preconditions if x[0] not in drop)
        add = tuple(x for x in a.add_effects if x[0] not in drop)
        dele = tuple(x for x in a.delete_effects if x[0] not in drop)
        resets = tuple(r for r in a.resets if r[0] not in drop)
        if not (add or dele or resets):
            continue
        used = {v for _, args in pre + add + dele for v in args} | {r[2] for r in resets}
        actions.append(replace(a, parameters=tuple(p for p in a.parameters if p[0] in used), preconditions=pre,
                               add_effects=add, delete_effects=dele, resets=resets,
                               changed=tuple(v for v in a.changed if v in used)))
    return replace(model, actions=tuple(actions))


LEARNED_SHARE = 1.0
"""The default share for a learned model (see :func:`default_share`): all of the time, so the
whole model gets what the relaxed attempt leaves when it runs out of plans, not when it runs out
of time. With half the time (0.5, before) no relaxed attempt that timed out was followed by a
solve of the whole model in the committed Cafe, Dinner and Jenga rows (the whole model's plans of
100 or more steps took Fast Downward 50-70 s), and three relaxed attempts that had only run out
of time, traced with all of it, solved (the seed-1 Cafe models: ``cafe24_s6_l0`` at 200 demos in
103 s, ``cafe16_s6_l0`` and ``cafe20_s6_l0`` at 160 demos in 96 and 132 s, validation included).
The whole model's rescues came after relaxed attempts that failed within 35 s. In the Cafe
evaluation with all of the time (round 5 of ``docs/results/experiments/reach-first``) the
learned models solved 30, 42, 42, 40 and 42 of 42 runs at 40-200 demos, against 30, 42, 41, 39
and 41 with half; none lost."""


def default_share(model) -> float:
    """:data:`LEARNED_SHARE` for a learned model, 0 (off) for a hand-written expert model, whose
    placement relations are written to be planned with (and are the baseline as written)."""
    return 0.0 if "expert" in model.config else LEARNED_SHARE


RELAXED_ATTEMPT = {"max_plan_share": 0.25}
"""How the relaxed model is solved (:class:`~lamp_pddl.solve.solver.SolveConfig` fields): the
solve's own top-k plans, each given up when it goes a quarter of the time left without reaching
a new step. The attempt's time is the whole model's loss when it fails. Its first plan only
(``k`` 1, rounds 2 and 3 of the experiment) had cut the time that relaxed Dinner plans wasted
by putting a glass at a bowl's place (a traced ``dinner_b3g3_l0``, seed 0: five plans in 60 s,
four of them stuck at their fourth step); placeable rules those plans out. With one plan, a
task whose first relaxed plan fails goes to the whole model, which can take longer than the
rest of the time (a traced ``cafe20_s6_l0``, seed 1, 200 demos, beside an evaluation: the first
relaxed plan failed after 28 s and the whole model's 174-step plan took Fast Downward 68 s; with
top-k the second relaxed plan refined in 33 s). Round 4, both on one machine: 41 of 42 Cafe and
42 of 42 Dinner runs either way, and the two whose first relaxed plan failed took 34 s instead
of 70-78 s."""


MIN_SECOND_ATTEMPT = 1.0
"""Seconds the whole model needs left to be tried after a relaxed attempt; with less the solve
ends with the relaxed attempt's result, inside its timeout."""


def solve_reach_first(solve, model, task, grippers: set[str], timeout: float, share: float):
    """``solve(model, timeout, **config)`` (a :class:`~lamp_pddl.solve.results.SolveResult`;
    ``config``: :class:`~lamp_pddl.solve.solver.SolveConfig` fields to change) first with the
    placement relations relaxed, for at most ``share`` of ``timeout`` and as
    :data:`RELAXED_ATTEMPT` says, then, unless that solved the task, with the whole model for the
    rest (when :data:`MIN_SECOND_ATTEMPT` seconds or more are left). The result counts both
    attempts (times, plans, samples); ``relaxed`` names the placement relations when the relaxed
    attempt solved it."""
    drop = placement_predicates(model, task.scene, grippers)
    if not drop:
        return solve(model, timeout)
    t0 = time.monotonic()
    first = solve(without_predicates(model, drop), timeout * share, **RELAXED_ATTEMPT)
    if first.status == "solved":
        first.relaxed = tuple(sorted(drop)) + tuple(first.relaxed)
        return first
    left = timeout - (time.monotonic() - t0)
    attempt = f"reach-first attempt: {first.status} after {first.times.get('total', 0.0):.1f} s"
    if left < MIN_SECOND_ATTEMPT:
        first.detail = "; ".join(x for x in (f"{attempt}; the whole model not tried ({max(0.0, left):.1f} s left)",
                                             first.detail) if x)
        return first
    second = solve(model, left)
    for key in ("abstraction", "task_planning", "refinement"):
        second.times[key] = second.times.get(key, 0.0) + first.times.get(key, 0.0)
    second.times["total"] = time.monotonic() - t0
    second.plans_tried += first.plans_tried
    second.plans_skipped += first.plans_skipped
    second.replans += first.replans
    second.samples += first.samples
    second.detail = "; ".join(x for x in (attempt, second.detail) if x)
    return second
