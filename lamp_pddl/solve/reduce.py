"""Drop the steps a task plan does not need (greedy action elimination, Fink & Yang 1992).

A satisficing planner's plan may hold steps that change nothing the goal or a later step needs:
Fast Downward's first Cafe plan drives to one can, then to another, then back to the first.
Such a step costs refinement time, and worse, it may be abstractly harmless but geometrically
impossible (a drive "until the bowl on the side table is in reach" after that bowl was put on
the dining table). Removing a step, and then every later step it made inapplicable, keeps the
plan valid whenever the goal still holds at the end; this is repeated until no step can go.
The result is a subsequence of the plan, so nothing a refiner has not been asked before.
"""
from __future__ import annotations


def _run(plan: list, start: frozenset, skip: int) -> tuple[list, frozenset]:
    """``plan[skip + 1:]`` from ``start`` (the state before step ``skip``), without every step
    that is then inapplicable: the kept steps and the end state."""
    state, kept = start, []
    for step in plan[skip + 1:]:
        if not step.applicable(state):
            continue
        state = step.apply(state, check=False)
        kept.append(step)
    return kept, state


def _prefix_states(plan: list, init: frozenset) -> list[frozenset]:
    """The state before each step of the (valid) ``plan``."""
    states = [init]
    for step in plan[:-1]:
        states.append(step.apply(states[-1], check=False))
    return states


def reduce_plan(plan: list, init: frozenset, goal: frozenset) -> list:
    """The shortest plan greedy elimination reaches from ``plan`` (ground operators applied
    from ``init``), still reaching ``goal``. ``plan`` itself must be valid; it is returned
    unchanged when no step can go. The steps before the one dropped are untouched, so their
    states are computed once per plan, not once per try (half the work on a 200-step plan)."""
    plan = list(plan)
    states = _prefix_states(plan, init)
    i = 0
    while i < len(plan):
        kept, end = _run(plan, states[i], i)
        if goal <= end:
            plan = plan[:i] + kept  # step i (and what only it enabled) was not needed: retry from i
            states = states[:i + 1] + _prefix_states(kept, states[i])[1:]
        else:
            i += 1
    return plan
