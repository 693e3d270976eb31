"""Refinement with replanning: where the refined world leaves the model's prediction, plan again
from the abstraction of what is really there.

The :class:`~lamp_pddl.solve.solver.Solver` refines each top-level plan through
:meth:`Replanning._refine`. A refinement that diverges (a step's real result makes the rest of
the plan inapplicable in the learned abstraction), that shows a drive losing what later steps
need (a side effect the solver repairs into the action, :mod:`lamp_pddl.solve.repair`), or whose
refined end misses the goal, is continued by a replan from the abstraction of the state reached,
up to ``SolveConfig.max_replans`` deep. Steps that no sample realised from a state are left out
of the replans from there (:mod:`lamp_pddl.solve.blocked`).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.blocked import block_steps, unblocked
from lamp_pddl.solve.planners import PlannerTimeout, first_plan
from lamp_pddl.solve.reduce import reduce_plan
from lamp_pddl.solve.refine import Refiner
from lamp_pddl.solve.repair import resets_for, with_resets, without_learned_resets
from lamp_pddl.solve.results import SolveResult


class Replanning:
    """The solver's replanning half; the :class:`~lamp_pddl.solve.solver.Solver` supplies
    ``planner``, ``config`` (a ``SolveConfig``) and ``progress``."""

    def _first_plan(self, domain, problem, timeout: float, times: dict):
        """``(plan, None)``: the planner's first plan within ``timeout``; ``(None, None)``: there
        is none; ``(None, why)``: none came in time. Its time goes to ``times["task_planning"]``."""
        t = time.monotonic()
        try:
            return first_plan(self.planner, domain, problem, timeout)
        finally:
            _count(times, t)

    def _refine(self, ctx: "_Context", plan, start, prefix_plan, prefix_segments, depth: int, result):
        """Refine ``plan`` from ``start``; where the refined world leaves the model's prediction,
        replan from the abstraction of what is really there (up to ``max_replans`` times).

        That includes the end: a refined plan whose last state's abstraction misses a goal atom
        is not done. Each step's own effects are checked as it is refined, but what a step does
        besides them is not; without the learned resets a placement leaves its can "on the
        counter" in the model after it went to a table, and the plan never puts it back."""
        self.progress.phase = "refining"
        segments = ctx.refiner.refine(plan, start, deadline=ctx.deadline, stall=ctx.stall,
                                      end_check=self._end_check(ctx))
        reorder = getattr(ctx.refiner, "reorder", None)  # a refiner of its own need not offer orders
        if reorder is not None:
            ctx.refiner.reorder = None
        if depth == 0:  # failed on its own: neither diverged nor blocked (prefixes.py)
            ctx.failed_at = ctx.refiner.furthest if segments is None and ctx.refiner.divergence is None \
                and ctx.refiner.blocked is None and reorder is None else None
        if segments is None and reorder is not None:  # a crowded step: the same steps in another order
            p, steps, done, state = reorder
            result.reorders += 1
            got = self._refine(ctx, steps, state, prefix_plan + list(plan[:p]), prefix_segments + done, depth,
                               result)
            if depth == 0:  # how far another order got says nothing of this plan's prefixes (prefixes.py)
                ctx.failed_at = None
            return got
        if segments is None and ctx.refiner.first_failed:
            ctx.dead_start = (start, plan[0])
        if segments is not None:
            end = segments[-1].states[-1] if segments else start
            if ctx.problem.goal <= self._abstract_init(ctx, end):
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
        now_init = self._abstract_init(ctx, state)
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
                here = _rebind_init(ctx.problem, domain, now_init)
                stream = self._replans(ctx, *block_steps(domain, here, ctx.blocked + dead), result)
                if stream is None:
                    continue  # the learner's resets are out: plan again without them
                reduced = (reduce_plan(unblocked(p, domain), here.init, here.goal) for p in stream)
                for plan2 in timed_plans(reduced, result.times):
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

    def _end_check(self, ctx: "_Context"):
        """The refiner's check of a refined end (:meth:`Refiner.refine`), or None without a
        geometric goal: where the abstraction holds the goal, what the goal still misses
        geometrically. Where it does not, nothing: the replan below continues from there."""
        if ctx.goal_gaps is None:
            return None

        def check(state):
            _, now = self._abstraction(ctx, state)
            ctx.end_abstraction = (state, now.init)  # the end's, for _refine's goal check after it
            return ctx.goal_gaps(state) if ctx.problem.goal <= now.init else []

        return check

    def _abstract_init(self, ctx: "_Context", state) -> frozenset:
        """The learned abstraction of ``state``; a refined end's is the one its end check made."""
        if ctx.end_abstraction is not None and ctx.end_abstraction[0] is state:
            return ctx.end_abstraction[1]
        return self._abstraction(ctx, state)[1].init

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
        first, late = self._first_plan(domain, problem, max(1.0, (ctx.deadline - time.monotonic()) * cfg.replan_share),
                                       result.times)
        if first is not None:
            return _after(first, plans)
        if late is None or time.monotonic() > ctx.deadline:
            return iter(())
        result.learned_resets_dropped = True
        ctx.domain = without_learned_resets(ctx.domain, result.repairs)
        return None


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
    """(state, step) of the last refinement that failed at its first step (see :meth:`Replanning._refine`)."""
    goal_gaps: Any = None
    """``state -> list of GoalGap``: what the task's goal misses geometrically in a state
    (:func:`lamp_pddl.task.goal_gaps`), or None when the task has no goal to check."""
    end_abstraction: tuple | None = None
    """(state, its abstraction) of the last refined end the end check abstracted."""
    failed_at: int | None = None
    """The furthest step of the top-level plan whose refinement just failed on its own (see
    :meth:`Replanning._refine`)."""


def _count(times: dict, since: float) -> None:
    times["task_planning"] = times.get("task_planning", 0.0) + time.monotonic() - since


def timed_plans(plans, times: dict):
    """``plans``, adding the time each one took to come (planning, plan reduction) to
    ``times["task_planning"]``, also when the search raises (a timeout) or ends.

    Only the generator's own time is counted: whatever the caller does with a plan before
    asking for the next (refining it, replanning inside that) runs outside this clock. A
    hand-kept stopwatch around the loop had counted a plan's refinement as task planning too
    whenever the loop was left early (after a repair), 106 of a 120 s Dinner solve."""
    it = iter(plans)
    while True:
        t = time.monotonic()
        try:
            plan = next(it)
        except StopIteration:
            return
        finally:
            _count(times, t)
        yield plan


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
