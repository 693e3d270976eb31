"""Drop the steps a task plan does not need (greedy action elimination, Fink & Yang 1992).

A satisficing planner's plan may hold steps that change nothing the goal or a later step needs:
Fast Downward's first Cafe plan drives to one can, then to another, then back to the first.
Such a step costs refinement time, and worse, it may be abstractly harmless but geometrically
impossible (a drive "until the bowl on the side table is in reach" after that bowl was put on
the dining table). Removing a step, and then every later step it made inapplicable, keeps the
plan valid whenever the goal still holds at the end; this is repeated until no step can go.
The result is a subsequence of the plan, so nothing a refiner has not been asked before.

Each try replays the rest of the plan, so a plan of n steps costs O(n^2) step applications
(a 300-step Cafe plan: about 45,000). Two shortcuts give the same result with much less: a try
whose state becomes the plan's own state after some step has succeeded (the rest is the plan's
own rest), and a try that leaves out the last step adding a goal atom while that atom is false
has failed (no later step adds it). The second ends most failing tries at the next placement
instead of the end of the plan.
"""
from __future__ import annotations


def _states(plan: list, init: frozenset) -> list[frozenset]:
    """The state before each step of the (valid) ``plan``, and the end state."""
    states = [init]
    for step in plan:
        states.append(step.apply(states[-1], check=False))
    return states


def _last_goal_adders(plan: list, goal: frozenset) -> dict[int, frozenset]:
    """Step index -> the goal atoms it is the last step to add. Atoms a reset of some step may
    add (its "none" relation) are left out: a reset is a conditional effect, so another step
    may still make them true."""
    reset_made = {r[1] for step in plan for r in step.resets}
    last: dict = {}
    for j, step in enumerate(plan):
        for g in step.add_effects & goal:
            if g.predicate not in reset_made:
                last[g] = j
    out: dict[int, set] = {}
    for g, j in last.items():
        out.setdefault(j, set()).add(g)
    return {j: frozenset(gs) for j, gs in out.items()}


def _try_without(plan: list, states: list[frozenset], skip: int, goal: frozenset,
                 last: dict[int, frozenset] | None) -> list | None:
    """``plan`` without step ``skip`` and every later step that is then inapplicable, if that
    still reaches ``goal``; None if not. ``states``: the plan's own states (:func:`_states`);
    ``last``: :func:`_last_goal_adders`, None to replay every try to the end (no shortcuts)."""
    if last is None:
        state, kept = states[skip], plan[:skip]
        for step in plan[skip + 1:]:
            if step.applicable(state):
                state = step.apply(state, check=False)
                kept.append(step)
        return kept if goal <= state else None
    state = states[skip]
    if not last.get(skip, frozenset()) <= state:
        return None
    kept = plan[:skip]
    for j in range(skip + 1, len(plan)):
        step = plan[j]
        if not step.applicable(state):
            if not last.get(j, frozenset()) <= state:
                return None
            continue
        state = step.apply(state, check=False)
        kept.append(step)
        mine = states[j + 1]
        if hash(state) == hash(mine) and state == mine:  # a frozenset caches its hash
            return kept + plan[j + 1:]
    return kept if goal <= state else None


def reduce_plan(plan: list, init: frozenset, goal: frozenset, shortcuts: bool = True) -> list:
    """The shortest plan greedy elimination reaches from ``plan`` (ground operators applied
    from ``init``), still reaching ``goal``. ``plan`` itself must be valid; it is returned
    unchanged when no step can go. The steps before the one dropped are untouched, so their
    states are computed once per plan, not once per try. ``shortcuts=False`` replays every try
    to the end (the same result, slower: ``benchmarks/bench_reduce.py`` compares them)."""
    plan = list(plan)
    states = _states(plan, init)
    last = _last_goal_adders(plan, goal) if shortcuts else None
    i = 0
    while i < len(plan):
        shorter = _try_without(plan, states, i, goal, last)
        if shorter is None:
            i += 1
            continue
        plan = shorter  # step i (and what only it enabled) was not needed: retry from i
        states = states[:i + 1] + _states(plan[i:], states[i])[1:]
        last = _last_goal_adders(plan, goal) if shortcuts else None
    return plan
