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
when a replan or first plan finds nothing with them within its share of the remaining time
(:func:`~lamp_pddl.solve.repair.without_learned_resets`; ``learned_resets_dropped``).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lamp_pddl.dataset import Trajectory
from lamp_pddl.learn.objects import ROBOT
from lamp_pddl.registry import BACKENDS
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.blocked import block_steps, unblocked
from lamp_pddl.solve.goals import GoalTranscriptionError, goal_poses, transcribe
from lamp_pddl.solve.planners import PlannerTimeout
from lamp_pddl.solve.prefixes import FailedPrefixes
from lamp_pddl.solve.progress import SolveProgress
from lamp_pddl.solve.realizable import drop_unrealizable, holding_relations
from lamp_pddl.solve.refine import RefineConfig, Refiner
from lamp_pddl.solve.reduce import reduce_plan
from lamp_pddl.solve.relaxation import relax, relaxation_order
from lamp_pddl.solve.repair import resets_for, with_resets, without_learned_resets
from lamp_pddl.solve.results import SolveResult
from lamp_pddl.task import physical_objects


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


class Solver:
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
        times["abstraction"] = time.monotonic() - t0
        result = SolveResult("unsolvable", n_objects, times=times, domain=domain, problem=problem,
                             dropped_goals=tuple(f"({p} {' '.join(args)})" for p, args in unreachable))
        robot_types = {o.type for o in view.objects if o.role == ROBOT}
        domain, result.unrealizable = drop_unrealizable(domain, robot_types, holding_relations(self.model))
        refiner = Refiner(backend, view, RefineConfig(**{**cfg.refine.__dict__, "deadline": deadline,
                                                          "seed": cfg.seed}), goal_poses=goal_poses(task))
        self.progress.result, self.progress.refiner = result, refiner
        order = relaxation_order(self.model, domain)
        learned_resets = any(op.resets for op in domain.operators)
        steps = 0
        dropped: list[str] = []
        while True:
            model_domain = without_learned_resets(domain, {}) if result.learned_resets_dropped else domain
            planning_domain = with_resets(relax(model_domain, set(dropped)) if dropped else model_domain,
                                          result.repairs)
            found_any = False
            model_before = (result.n_repairs, result.learned_resets_dropped)
            bound = _rebind(problem, planning_domain)
            first = None
            self.progress.phase = "task planning"
            if steps < min(cfg.max_relaxations, len(order)):
                # a relaxation step remains: a first plan within a share of the time, or relax
                t = time.monotonic()
                first, late = self._first_plan(planning_domain, bound, max(1.0, (deadline - t) * cfg.plan_share))
                times["task_planning"] += time.monotonic() - t
                if first is not None:
                    result.detail = ""  # a slower level's "no plan within ..." is history now
                else:
                    result.detail = late or result.detail
                    if time.monotonic() > deadline:
                        return self._end(result, "timeout", dropped, t0, refiner)
                    if late and learned_resets and not result.learned_resets_dropped:
                        result.learned_resets_dropped = True  # the cheaper simplification first
                        continue
                    dropped += order[steps]
                    steps += 1
                    continue
            t = time.monotonic()
            tried: set[tuple[str, ...]] = set()
            failed = FailedPrefixes()  # per planning model: a repair changes what a plan needs
            try:
                for plan in _after(first, lambda: self.planner.plans(planning_domain, bound, cfg.k,
                                                                     max(1.0, deadline - time.monotonic()))):
                    # plans differing only in steps the goal does not need reduce to the same
                    # steps; those were refined with the whole sample budget already, and the
                    # time is better spent on a plan that differs (a learned Keva pi's first
                    # three top-k plans were one plan, refined three times)
                    plan = reduce_plan(plan, bound.init, bound.goal)
                    times["task_planning"] += time.monotonic() - t
                    if _seen(tried, plan):
                        t = time.monotonic()
                        continue
                    steps_pddl = tuple(op.pddl() for op in plan)
                    if failed.exhausted(steps_pddl):  # its start failed twice already (prefixes.py)
                        result.plans_skipped += 1
                        t = time.monotonic()
                        continue
                    found_any = True
                    result.plans_tried += 1
                    t = time.monotonic()
                    # a plan is dropped when it stalls for an equal share of the remaining time for
                    # it and each one still to come, but never less than min_plan_share of it:
                    # further plans mostly repeat the first one's prefix, and a plan cut off while
                    # it still advances wastes what it sampled
                    share = (deadline - t) * max(1.0 / max(1, cfg.k - result.plans_tried + 1), cfg.min_plan_share)
                    ctx = _Context(view, planning_domain, problem, refiner, deadline, backend, share, learned_resets)
                    done = self._refine(ctx, plan, task.initial, [], [], 0, result)
                    if done is None and ctx.failed_at is not None and time.monotonic() <= deadline:
                        failed.record(steps_pddl, ctx.failed_at)
                    self.progress.phase = "task planning"
                    times["refinement"] += time.monotonic() - t
                    result.samples = refiner.stats.samples
                    if done is not None:
                        return self._finish(result, done[0], done[1], backend, task, dropped, t0)
                    if time.monotonic() > deadline and result.plans_tried < cfg.k:
                        return self._end(result, "timeout", dropped, t0, refiner)
                    if (result.n_repairs, result.learned_resets_dropped) != model_before:
                        break  # the rest of these plans may rely on what the repair took away
                    t = time.monotonic()
                times["task_planning"] += time.monotonic() - t
            except PlannerTimeout as exc:
                times["task_planning"] += time.monotonic() - t
                result.detail = str(exc)
                return self._end(result, "timeout", dropped, t0, refiner)
            if found_any and (result.n_repairs, result.learned_resets_dropped) != model_before:
                continue  # plan again with the repaired (or simplified) actions, at the same relaxation
            if found_any:
                return self._end(result, "refinement_failed", dropped, t0, refiner)
            if steps >= min(cfg.max_relaxations, len(order)) or time.monotonic() > deadline:
                return self._end(result, "unsolvable" if time.monotonic() <= deadline else "timeout", dropped, t0,
                                 refiner)
            dropped += order[steps]
            steps += 1

    def _first_plan(self, domain, problem, timeout: float):
        """``(plan, None)``: the planner's first plan within ``timeout``; ``(None, None)``: there
        is none; ``(None, why)``: none came in time."""
        plans = self.planner.plans(domain, problem, 1, timeout)
        try:
            return next(iter(plans), None), None
        except PlannerTimeout as exc:
            return None, str(exc)
        finally:
            close = getattr(plans, "close", None)
            if close is not None:
                close()

    def _refine(self, ctx: "_Context", plan, start, prefix_plan, prefix_segments, depth: int, result):
        """Refine ``plan`` from ``start``; where the refined world leaves the model's prediction,
        replan from the abstraction of what is really there (up to ``max_replans`` times).

        That includes the end: a refined plan whose last state's abstraction misses a goal atom
        is not done. Each step's own effects are checked as it is refined, but what a step does
        besides them is not; without the learned resets a placement leaves its can "on the
        counter" in the model after it went to a table, and the plan never puts it back."""
        self.progress.phase = "refining"
        segments = ctx.refiner.refine(plan, start, deadline=ctx.deadline, stall=ctx.stall)
        if depth == 0:  # failed on its own: neither diverged nor blocked (prefixes.py)
            ctx.failed_at = ctx.refiner.furthest if segments is None and ctx.refiner.divergence is None \
                and ctx.refiner.blocked is None else None
        if segments is None and ctx.refiner.first_failed:
            ctx.dead_start = (start, plan[0])
        if segments is not None:
            end = segments[-1].states[-1] if segments else start
            _, now = self._abstraction(ctx, end)
            if ctx.problem.goal <= now.init:
                return prefix_plan + list(plan), prefix_segments + segments
            ctx.refiner.stats.fail("goal false in the refined final state")
            div = (sum(len(x.states) for x in segments), segments, end)
        else:
            div = ctx.refiner.divergence
        if div is None or depth >= self.config.max_replans or time.monotonic() > ctx.deadline:
            return None
        _, done_segments, state = div
        if segments is None and ctx.refiner.blocked is not None:
            ctx.blocked.append(ctx.refiner.blocked)
        if segments is None and ctx.refiner.observed is not None:
            step, items = ctx.refiner.observed
            new = resets_for(ctx.domain, step.name, items) - result.repairs.get(step.name, frozenset())
            if new:
                result.repairs[step.name] = result.repairs.get(step.name, frozenset()) | new
                ctx.domain = with_resets(ctx.domain, {step.name: new})
        done_plan = prefix_plan + list(plan[:len(done_segments)])
        _, now = self._abstraction(ctx, state)
        result.replans += 1
        self.progress.phase = "replanning"
        # first steps that no sample realised from this state: the replans from here leave them
        # out. The top-k replans of a Cafe solve began with the same drive (a variant seen in 7
        # demos) three times, and each spent its whole sample budget on it, 10 s each
        dead: list = []
        try:
            while True:
                domain = ctx.domain
                tried: set[tuple[str, ...]] = set()  # per domain: a repair changes what a plan predicts
                here = _rebind_init(ctx.problem, domain, now.init)
                stream = self._replans(ctx, *block_steps(domain, here, ctx.blocked + dead), result)
                if stream is None:
                    continue  # the learner's resets are out: plan again without them
                for plan2 in stream:
                    plan2 = reduce_plan(unblocked(plan2, domain), here.init, here.goal)
                    if _seen(tried, plan2):
                        continue
                    ctx.dead_start = None
                    got = self._refine(ctx, plan2, state, done_plan, prefix_segments + done_segments, depth + 1,
                                       result)
                    if got is not None:
                        return got
                    self.progress.phase = "replanning"
                    if time.monotonic() > ctx.deadline:
                        return None
                    if ctx.domain is not domain:
                        break  # repaired further on: plan again from here with the repaired actions
                    if ctx.dead_start is not None and ctx.dead_start[0] is state and plan2:
                        dead.append(plan2[0])
                        break  # plan again from here without that first step
                else:
                    return None
        except PlannerTimeout:
            return None

    @staticmethod
    def _abstraction(ctx: "_Context", state):
        """``(domain, problem)`` whose initial state is the learned abstraction of ``state``."""
        links = ctx.backend.forward_kinematics(np.array(state.joints))
        return ctx.view.problem(ctx.problem.name, ctx.view.abstract(state, links), frozenset())

    def _replans(self, ctx: "_Context", domain, problem, result: SolveResult):
        """The replans from ``problem``'s state, or None after leaving the learner's resets out.

        While they are in, the first plan must come within ``replan_share`` of the remaining time
        (a search they leave without guidance would otherwise take all of it); further plans have
        all of it, as without them. Raises :class:`PlannerTimeout` when no plan comes in time."""
        cfg = self.config

        def plans():
            return self.planner.plans(domain, problem, cfg.replan_k, max(1.0, ctx.deadline - time.monotonic()))

        if not ctx.learned_resets or result.learned_resets_dropped:
            return plans()
        first, late = self._first_plan(domain, problem, max(1.0, (ctx.deadline - time.monotonic()) * cfg.replan_share))
        if first is not None:
            return _after(first, plans)
        if late is None or time.monotonic() > ctx.deadline:
            return iter(())
        result.learned_resets_dropped = True
        ctx.domain = without_learned_resets(ctx.domain, result.repairs)
        return None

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


@dataclass
class _Context:
    view: TaskView
    domain: Any
    problem: Any
    refiner: Refiner
    deadline: float
    backend: Any
    stall: float | None = None
    """Seconds a refinement may go without reaching a new step (see :meth:`Refiner.refine`)."""
    learned_resets: bool = False
    """The model's actions have resets of the learner's (see :attr:`SolveResult.learned_resets_dropped`)."""
    blocked: list = field(default_factory=list)
    """Ground steps refinement showed cannot follow their predecessor (:mod:`lamp_pddl.solve.blocked`)."""
    dead_start: tuple | None = None
    """(state, step) of the last refinement that failed at its first step (see :meth:`Solver._refine`)."""
    failed_at: int | None = None
    """The furthest step of the top-level plan whose refinement just failed on its own (see :meth:`Solver._refine`)."""


def _after(first, plans):
    """``first`` (if any), then the plans of ``plans()`` without a leading repeat of it: the
    generator plans again from scratch, and its first plan is usually the one already tried.
    ``plans`` is called only when its plans are wanted, after ``first`` was refined, so that its
    time limit is what remains then (not what remained before that refinement)."""
    if first is None:
        yield from plans()
        return
    yield first
    for i, plan in enumerate(plans()):
        if i == 0 and [op.pddl() for op in plan] == [op.pddl() for op in first]:
            continue
        yield plan


def _seen(tried: set[tuple[str, ...]], plan) -> bool:
    """Was ``plan`` (its ground steps) refined already from here? Records it if not."""
    key = tuple(op.pddl() for op in plan)
    if key in tried:
        return True
    tried.add(key)
    return False


def _rebind_init(problem, domain, init):
    from lamp_pddl.pddl.structs import Problem

    return Problem(problem.name, domain, problem.objects, init, problem.goal)


def _rebind(problem, domain):
    """``problem`` re-attached to a (relaxed) domain with the same predicates and types."""
    from lamp_pddl.pddl.structs import Problem

    return Problem(problem.name, domain, problem.objects, problem.init, problem.goal)
