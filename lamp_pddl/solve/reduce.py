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


def _run(plan: list, init: frozenset, skip: int) -> tuple[list, frozenset]:
    """``plan`` without step ``skip`` and without every later step that is then inapplicable."""
    state, kept = init, []
    for i, step in enumerate(plan):
        if i == skip or not step.applicable(state):
            continue
        state = step.apply(state, check=False)
        kept.append(step)
    return kept, state


def reduce_plan(plan: list, init: frozenset, goal: frozenset) -> list:
    """The shortest plan greedy elimination reaches from ``plan`` (ground operators applied
    from ``init``), still reaching ``goal``. ``plan`` itself must be valid; it is returned
    unchanged when no step can go."""
    plan = list(plan)
    i = 0
    while i < len(plan):
        kept, end = _run(plan, init, i)
        if goal <= end and len(kept) < len(plan):
            plan = kept  # step i (and what only it enabled) was not needed: retry from i
        else:
            i += 1
    return plan
