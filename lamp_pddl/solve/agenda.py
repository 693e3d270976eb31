"""A goal agenda: the first plan built goal object by goal object, then the plans of a full search.

Learned models are many small actions (a Cafe can moves in about fourteen of them), and Fast
Downward's greedy search on their whole goal at once slows down far faster than the plan grows:
on a learned Cafe model from the same start, one can's goal took 13 expanded states, three cans'
85, five cans' 14599, ten cans' 25263, and twenty no plan in 120 s. A replan (after a drive repair,
say) pays that again. A goal agenda (Koehler and Hoffmann, "On reasonable and forced goal
orderings", JAIR 2000) plans for a few goal objects at a time, each stage from where the last
one ended and keeping every goal reached so far, so each search is short.

The groups: every goal atom goes with its *goal object*, the argument of the type with the most
objects in the goal (a can of twenty, not one of the five tables or the gripper), ties to the
last in natural order (a relation between two planks waits for the later plank); groups follow
their objects' natural order, ``chunk`` objects per stage. Nothing about
the domain is assumed: where the order is wrong (a stage finds no plan, or no plan within its
share of the time), the agenda is given up and the full search's plans follow as without it.
The agenda's plan is a valid plan of the whole problem (each stage keeps the earlier goals), so
the solver treats it like any other.
"""
from __future__ import annotations

import time
from collections import Counter
from typing import Iterator

from lamp_pddl.solve.goals import natural_key
from lamp_pddl.solve.planners import PLANNERS, PlannerTimeout, first_plan


def goal_groups(goal) -> list[list]:
    """The goal atoms grouped by goal object (see the module docstring), in the objects' order."""
    objects = {o for a in goal for o in a.objects}
    per_type = Counter(o.type.name for o in objects)
    groups: dict = {}
    for atom in sorted(goal, key=lambda a: a.pddl()):
        key = max(atom.objects, key=lambda o: (per_type[o.type.name], natural_key(o.name)), default=None)
        groups.setdefault(key, []).append(atom)
    return [groups[k] for k in sorted(groups, key=lambda o: (o is not None, natural_key(o.name) if o else ()))]


class GoalAgendaPlanner:
    """``inner``'s plans, with a goal-agenda plan first (see the module docstring).

    ``inner`` is any :class:`~lamp_pddl.solve.planners.PlanGenerator`; each stage asks it for one
    plan. ``chunk`` goal objects are added per stage. The agenda may take ``share`` of the time;
    past that it is given up for the full search."""

    name = "agenda"
    runs_an_engine = True  # as OneshotPlanner's: it hands the engine to its inner planner

    def __init__(self, engine: str = "fast-downward", search: str = "lama-first-typed", inner=None,
                 chunk: int = 3, share: float = 1.0):
        if chunk < 1:
            raise ValueError(f"chunk must be at least 1, not {chunk}")
        if not 0.0 < share <= 1.0:
            raise ValueError(f"share must be in (0, 1], not {share}")
        self.inner = inner if inner is not None else PLANNERS.get("oneshot")(engine, search=search)
        self.chunk = chunk
        self.share = share
        self.stages = 0
        """Stages the last agenda planned (0: it was not tried or fell back at once)."""

    def agenda_plan(self, domain, problem, timeout: float) -> list | None:
        """A plan of the whole problem built stage by stage, or None where a stage found none in time."""
        from lamp_pddl.pddl.structs import Problem

        deadline = time.monotonic() + timeout
        groups = goal_groups(problem.goal)
        self.stages = 0
        if len(groups) <= self.chunk:
            return None  # one stage is the full search
        state, plan, wanted = frozenset(problem.init), [], []
        for start in range(0, len(groups), self.chunk):
            wanted = wanted + [a for g in groups[start:start + self.chunk] for a in g]
            stage = Problem(problem.name, domain, problem.objects, state, frozenset(wanted))
            if stage.goal <= state:
                continue
            left = deadline - time.monotonic()
            if left <= 0.5:
                return None
            part, _late = first_plan(self.inner, domain, stage, left)
            if part is None:  # none, or none in time
                return None
            try:
                for step in part:
                    state = step.apply(state)
            except ValueError:  # the planner's semantics and ours disagree: leave it to the full search
                return None
            plan += part
            self.stages += 1
        return plan if problem.goal <= state else None

    def plans(self, domain, problem, k: int, timeout: float) -> Iterator[list]:
        deadline = time.monotonic() + timeout
        first = self.agenda_plan(domain, problem, timeout * self.share)
        if first is not None:
            yield first
            if k <= 1:
                return
        key = None if first is None else [op.pddl() for op in first]
        try:
            for plan in self.inner.plans(domain, problem, k if first is None else k - 1,
                                         max(1.0, deadline - time.monotonic())):
                if key is not None and [op.pddl() for op in plan] == key:
                    continue
                yield plan
        except PlannerTimeout:
            if first is None:
                raise
