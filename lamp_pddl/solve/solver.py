"""The planner: abstraction -> top-k task plans (with relaxation) -> refinement -> validation.

One :class:`Solver` takes its parts by injection (in the spirit of bilevel planning's
SESAME): a :class:`~lamp_pddl.solve.planners.PlanGenerator`, a backend (by registry name) and a
:class:`~lamp_pddl.solve.refine.RefineConfig`. ``solve`` never raises for a task it cannot solve:
it returns a :class:`SolveResult` whose ``status`` is ``solved``, ``unsolvable``, ``timeout`` or
``refinement_failed``, with the metrics as data.

**Predicate-abstraction relaxation** (paper App. F, :mod:`lamp_pddl.solve.relaxation`): when the
learned model admits no plan (or none within ``plan_share`` of the remaining time, while a
relaxation step remains), precondition atoms are dropped -- the free relations first, then
predicate by predicate, least supported by the demonstrations first -- and the relaxed model is
planned again; refinement rejects what is geometrically infeasible.

**Learned resets** (the learner's exclusions) are left out of planning for the rest of a solve
when a replan or a relaxed model's first plan finds nothing with them within its share of the
remaining time (:func:`~lamp_pddl.solve.repair.without_learned_resets`;
``learned_resets_dropped``). The model as learned (no relaxation step taken), late, is relaxed
with its resets kept instead: its free relations were calibrated on demos with few objects, and
where they do not block the goal without deletes (the reachability check relaxes those without
asking the planner) Fast Downward sits on a plateau. A learned Keva pi tower of 9 planks (200
demos, seed 0) had no plan in 30 s, then none in 22 s without the resets, before the
free-relaxed model planned in 4.5 s; relaxed with its resets kept it plans in 8.7 s. No solved
learned Cafe or Dinner run of the committed rows dropped its resets. A cap of a twentieth of the
time for that first plan (6 s) was tried (092e700) and taken out: the learned Dinner model,
relaxed for reach-first, plans 8 objects as learned in about 6 s, and capped, 5 of the 6 runs of
the 8-object tasks were relaxed further and took 31-37 s instead of 14-21 s
(``docs/results/structures.md``).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from lamp_pddl.dataset import Trajectory
from lamp_pddl.learn.objects import ROBOT
from lamp_pddl.registry import BACKENDS
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.blocked import block_steps, unblocked
from lamp_pddl.solve.goals import GoalTranscriptionError, goal_poses, transcribe
from lamp_pddl.solve.placeable import Placeability
from lamp_pddl.solve.planners import PlannerTimeout
from lamp_pddl.solve.prefixes import FailedPrefixes
from lamp_pddl.solve.progress import SolveProgress
from lamp_pddl.solve.realizable import drop_unrealizable, holding_relations
from lamp_pddl.solve.refine import RefineConfig, Refiner
from lamp_pddl.solve.replan import Replanning, _after, _Context, _seen, timed_plans
from lamp_pddl.solve.reduce import reduce_plan
from lamp_pddl.solve.relaxation import Reachability, next_step, relax, relaxation_order, unblocking_step
from lamp_pddl.solve.repair import with_resets, without_learned_resets
from lamp_pddl.solve.results import SolveResult
from lamp_pddl.task import goal_gaps, physical_objects


@dataclass(frozen=True)
class SolveConfig:
    k: int = 20
    timeout: float = 120.0
    seed: int = 0
    max_relaxations: int = 6
    plan_share: float = 0.25
    """While a relaxation step remains, the planner gets this share of the remaining time to
    find a first plan; none by then counts as no plan, and the model is relaxed further (a
    learned model's dead ends can keep Fast Downward searching for the whole timeout)."""
    max_replans: int = 24
    replan_k: int = 3
    replan_share: float = 0.1
    """While the planning model still has the learner's resets, a replan's first plan gets this
    share of the remaining time; none by then, and the solve goes on without them."""
    min_plan_share: float = 0.25
    """Least fraction of the remaining time a plan's refinement may go without reaching a new
    step before the next plan is tried (its stall limit; a plan that keeps advancing goes on)."""
    max_plan_share: float = 1.0
    """Most fraction of it: below 1, even the last plan to try gives up when it stalls that long
    (the reach-first attempt: its time is the whole model's, :mod:`lamp_pddl.solve.reachfirst`)."""
    refine: RefineConfig = field(default_factory=RefineConfig)


def task_problem(model, task, backend, seed: int = 0):
    """The task through the model: ``(view, domain, problem, unreachable goal atoms)``.

    ``backend`` has the task's scene loaded. Goal relations that no action adds and that are
    false initially are left out of the problem (and returned) for the geometric goal check.
    """
    view = TaskView.create(model, task.scene, tuple(backend.link_frames), tuple(backend.grippers))
    links = backend.forward_kinematics(np.array(task.initial.joints))
    init = view.abstract(task.initial, links)
    goal = transcribe(view, task, links, np.random.default_rng(seed))
    addable = {p for a in model.actions for p, _ in a.add_effects}
    unreachable = sorted(g for g in goal if g[0] not in addable and g not in init)
    domain, problem = view.problem(task.name.replace(" ", "_") or "task", init, frozenset(goal) - set(unreachable))
    return view, domain, problem, unreachable


class Solver(Replanning):
    def __init__(self, model, planner, backend: str = "pinocchio", config: SolveConfig = SolveConfig(),
                 progress: SolveProgress | None = None):
        self.model = model
        self.planner = planner
        self.backend_name = backend
        self.config = config
        self.progress = progress if progress is not None else SolveProgress()
        """What the solve is doing, for a display (:mod:`lamp_pddl.solve.progress`)."""

    def solve(self, task) -> SolveResult:
        cfg = self.config
        t0 = time.monotonic()
        deadline = t0 + cfg.timeout
        times = {"abstraction": 0.0, "task_planning": 0.0, "refinement": 0.0}
        backend = BACKENDS.get(self.backend_name)()
        backend.load(task.scene)
        backend.set_state(task.initial)
        n_objects = len(physical_objects(task.scene))
        try:
            view, domain, problem, unreachable = task_problem(self.model, task, backend, cfg.seed)
        except GoalTranscriptionError as exc:  # the model cannot say the goal: no plan of it can reach it
            times["abstraction"] = times["total"] = time.monotonic() - t0
            return SolveResult("unsolvable", n_objects, times=times, detail=f"goal not expressible in the model: {exc}")
        result = SolveResult("unsolvable", n_objects, times=times, domain=domain, problem=problem,
                             dropped_goals=tuple(f"({p} {' '.join(args)})" for p, args in unreachable))
        robot_types = {o.type for o in view.objects if o.role == ROBOT}
        domain, result.unrealizable = drop_unrealizable(domain, robot_types, holding_relations(self.model))
        placeability = Placeability(view, domain, problem, task.initial,
                                    backend.forward_kinematics(np.array(task.initial.joints)), cfg.seed)
        times["abstraction"] = time.monotonic() - t0
        blocking: list = []  # the unplaceable steps, once a plan has one (placeable.py)
        blocked_once = False
        refiner = Refiner(backend, view, RefineConfig(**{**cfg.refine.__dict__, "deadline": deadline,
                                                          "seed": cfg.seed}), goal_poses=goal_poses(task))
        self.progress.result, self.progress.refiner = result, refiner
        # the validator's own goal check, so a refined end it would refuse is searched on
        gaps = _goal_gaps(task)
        pending = relaxation_order(self.model, domain)  # consumed by next_step
        support = self.model.relation_support()
        learned_resets = any(op.resets for op in domain.operators)
        steps = 0
        dropped: list[str] = []
        reach: tuple = (None, None)  # (planning model it is of, its Reachability)
        while True:
            model_domain = without_learned_resets(domain, {}) if result.learned_resets_dropped else domain
            planning_domain = with_resets(relax(model_domain, set(dropped)) if dropped else model_domain,
                                          result.repairs)
            found_any = False
            model_before = (result.n_repairs, result.learned_resets_dropped)
            bound = _rebind(problem, planning_domain)
            search = block_steps(planning_domain, bound, blocking)  # (domain, problem) the planner sees
            first, unplaceable_plan = None, False
            self.progress.phase = "task planning"
            relaxable = sorted({p for step in pending for p in step} - set(dropped)) \
                if steps < cfg.max_relaxations else []
            unblock = None
            if relaxable:
                if reach[0] != model_before:  # ground once per planning model (12 Jenga blocks: 1.3 s)
                    reach = (model_before, Reachability(with_resets(model_domain, result.repairs), bound))
                unblock = unblocking_step(reach[1], relaxable, support, dropped)
            if unblock is not None:  # no plan reaches the goal even without deletes: no need to ask the planner
                dropped += unblock
                steps += 1
                continue
            if relaxable:
                # a relaxation step remains: a first plan within a share of the time, or relax
                first, late = self._first_plan(*search, max(1.0, (deadline - time.monotonic()) * cfg.plan_share),
                                               times)
                if first is not None and blocking:
                    first = unblocked(first, planning_domain)
                if first is not None:
                    result.detail = ""  # a slower level's "no plan within ..." is history now
                else:
                    result.detail = late or result.detail
                    if time.monotonic() > deadline:
                        return self._end(result, "timeout", dropped, t0, refiner)
                    if late and dropped and learned_resets and not result.learned_resets_dropped:
                        # the cheaper simplification first; a late model as learned is
                        # relaxed, its resets kept (see the module docstring)
                        result.learned_resets_dropped = True
                        continue
                    dropped += next_step(pending, dropped)
                    steps += 1
                    continue
            tried: set[tuple[str, ...]] = set()
            failed = FailedPrefixes()  # per planning model: a repair changes what a plan needs
            # plans differing only in steps the goal does not need reduce to the same steps;
            # those were refined with the whole sample budget already, and the time is better
            # spent on a plan that differs (a learned Keva pi's first three top-k plans were one
            # plan, refined three times)
            reduced = (reduce_plan(unblocked(plan, planning_domain) if blocking else plan, bound.init, bound.goal)
                       for plan in _after(first, lambda: self.planner.plans(
                           *search, cfg.k, max(1.0, deadline - time.monotonic()))))
            try:
                for plan in timed_plans(reduced, times):
                    if _seen(tried, plan):
                        continue
                    steps_pddl = tuple(op.pddl() for op in plan)
                    if failed.exhausted(steps_pddl):  # its start failed twice already (prefixes.py)
                        result.plans_skipped += 1
                        continue
                    if not blocked_once and not all(placeability.placeable(s) for s in plan):
                        blocked_once = True
                        blocking, result.unplaceable = placeability.unplaceable_steps()
                        unplaceable_plan = True
                        break
                    found_any = True
                    result.plans_tried += 1
                    t, planning_before = time.monotonic(), times["task_planning"]
                    # a plan is dropped when it stalls for an equal share of the remaining time for
                    # it and each one still to come, but never less than min_plan_share of it:
                    # further plans mostly repeat the first one's prefix, and a plan cut off while
                    # it still advances wastes what it sampled
                    share = (deadline - t) * min(cfg.max_plan_share, max(1.0 / max(1, cfg.k - result.plans_tried + 1),
                                                                        cfg.min_plan_share))
                    ctx = _Context(view, planning_domain, problem, refiner, deadline, backend, share, learned_resets,
                                   blocked=list(blocking), goal_gaps=gaps)
                    done = self._refine(ctx, plan, task.initial, [], [], 0, result)
                    if done is None and ctx.failed_at is not None and time.monotonic() <= deadline:
                        failed.record(steps_pddl, ctx.failed_at)
                    self.progress.phase = "task planning"
                    # the replans inside it are task planning (timed_plans counted them there)
                    times["refinement"] += time.monotonic() - t - (times["task_planning"] - planning_before)
                    result.samples = refiner.stats.samples
                    if done is not None:
                        return self._finish(result, done[0], done[1], backend, task, dropped, t0)
                    if time.monotonic() > deadline and result.plans_tried < cfg.k:
                        return self._end(result, "timeout", dropped, t0, refiner)
                    if (result.n_repairs, result.learned_resets_dropped) != model_before:
                        break  # the rest of these plans may rely on what the repair took away
                    if result.plans_tried >= cfg.k:
                        break  # without asking the generator again (it would plan the same first plan)
            except PlannerTimeout as exc:
                result.detail = str(exc)
                return self._end(result, "timeout", dropped, t0, refiner)
            if unplaceable_plan:
                continue  # plan again without the unplaceable steps
            if found_any and (result.n_repairs, result.learned_resets_dropped) != model_before:
                continue  # plan again with the repaired (or simplified) actions, at the same relaxation
            if found_any:
                return self._end(result, "refinement_failed", dropped, t0, refiner)
            if not relaxable or time.monotonic() > deadline:
                return self._end(result, "unsolvable" if time.monotonic() <= deadline else "timeout", dropped, t0,
                                 refiner)
            dropped += next_step(pending, dropped)
            steps += 1

    def _end(self, result: SolveResult, status: str, dropped, t0, refiner) -> SolveResult:
        self.progress.phase = "done"
        result.status = status
        result.relaxed = tuple(dropped)
        result.samples = refiner.stats.samples
        result.times["total"] = time.monotonic() - t0
        if not result.detail and refiner.stats.failures:
            result.detail = "refinement failures: " + ", ".join(f"{k} x{v}" for k, v in
                                                                sorted(refiner.stats.failures.items()))
        return result

    def _finish(self, result, plan, segments, backend, task, dropped, t0) -> SolveResult:
        from lamp_pddl.validate import validate_trajectory

        states = [task.initial] + [s for seg in segments for s in seg.states]
        links = [backend.forward_kinematics(np.array(task.initial.joints))] + [lk for seg in segments
                                                                               for lk in seg.links]
        traj = Trajectory.from_states(states, links, True, {"plan": [op.pddl() for op in plan]})
        result.trajectory = traj
        result.plan = plan
        backend.set_state(task.initial)
        self.progress.phase = "validating"
        t = time.monotonic()
        check = validate_trajectory(backend, traj, task=task)
        # after the deadline too (a solve's timeout bounds the search, not the final check), so
        # its time is reported on its own: a 100-step Cafe plan has 30,000 steps to check
        result.times["validation"] = time.monotonic() - t
        result.validation = check.to_dict()
        result.status = "solved" if check.valid else "refinement_failed"
        if not check.valid:
            result.detail = f"refined trajectory invalid at step {check.step} [{check.check}] {check.reason}"
        result.relaxed = tuple(dropped)
        result.times["total"] = time.monotonic() - t0
        self.progress.phase = "done"
        return result


def _rebind(problem, domain):
    """``problem`` re-attached to a (relaxed) domain with the same predicates and types."""
    from lamp_pddl.pddl.structs import Problem

    return Problem(problem.name, domain, problem.objects, problem.init, problem.goal)


def _goal_gaps(task):
    """``state -> goal gaps`` by the validator's own goal check (its support settings), so a
    refined end the validation would refuse is searched on; None without a goal."""
    from lamp_pddl.validate import ValidationConfig

    if task.goal is None:
        return None
    support = ValidationConfig().support
    return lambda state: goal_gaps(task, state, support)
