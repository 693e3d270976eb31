"""Forbid found plans: a compilation that makes any oneshot planner return a *new* plan.

The found plans form a trie. A 0-ary fluent per trie node tracks how much of a found plan the
current action sequence has followed (``fp_0`` is the root; leaving the trie sets ``fp_off``).
Every action gets conditional effects that advance the marker along the trie when its grounding
matches a child, or drop it off the trie otherwise; the goal additionally requires that no
node ending a found plan is marked. The planner is therefore free to reuse any prefix, but not
to return a plan it returned before. Generic over unified-planning engines.

:func:`forbid_supersequences` forbids more: every plan that holds the steps of a found plan in
their order, with anything in between. Forbidding the exact plans only, the next plan is the
last one with a useless two-step loop appended (pick a plank up and put it back), which reduces
(:mod:`lamp_pddl.solve.reduce`) to the plan already refined: twenty such "top-k" plans of a
learned Keva pi were one plan. Forbidding the supersequences of each found plan's reduced
steps, the next plan leaves out one of them or orders them differently (the same placements
in another order is a different plan geometrically: which can goes into the box first).
"""
from __future__ import annotations


def forbid_plans(domain, problem, plans: list[list]):
    """A unified-planning problem equal to ``problem`` except that every plan in ``plans`` is invalid."""
    from unified_planning.model import Fluent
    from unified_planning.shortcuts import And, BoolType, Equals, Not, Or

    from lamp_pddl.pddl.up_bridge import to_up

    up = to_up(domain, problem)
    children: list[dict[tuple, int]] = [{}]
    ends: set[int] = set()
    for plan in plans:
        node = 0
        for step in plan:
            key = (step.operator.name, tuple(o.name for o in step.objects))
            if key not in children[node]:
                children.append({})
                children[node][key] = len(children) - 1
            node = children[node][key]
        ends.add(node)
    marks = [Fluent(f"fp_{i}", BoolType()) for i in range(len(children))]
    for f in marks:
        up.add_fluent(f, default_initial_value=False)
    up.set_initial_value(marks[0](), True)
    for action in up.actions:
        params = action.parameters
        for n, kids in enumerate(children):
            matches = []
            for (name, objs), child in sorted(kids.items(), key=lambda kv: kv[1]):
                if name != action.name:
                    continue
                cond = And(*[Equals(p, up.object(o)) for p, o in zip(params, objs)]) if objs else True
                matches.append(cond)
                action.add_effect(marks[child](), True, condition=And(marks[n](), cond))
                action.add_effect(marks[n](), False, condition=And(marks[n](), cond))
            leave = And(marks[n](), Not(Or(*matches))) if matches else marks[n]()
            action.add_effect(marks[n](), False, condition=leave)
    for n in sorted(ends):
        up.add_goal(Not(marks[n]()))
    return up


def forbid_supersequences(domain, problem, plans: list[list]):
    """A unified-planning problem equal to ``problem`` except that every plan holding one of
    ``plans`` as a subsequence (its steps in order, anything in between) is invalid.

    Per forbidden plan, 0-ary fluents ``fs_<i>_<j>`` mark how many of its steps the actions so
    far have matched in order (matching each step as early as possible decides whether a
    sequence holds another as a subsequence); the goal requires no plan fully matched.
    """
    from unified_planning.model import Fluent
    from unified_planning.shortcuts import And, BoolType, Equals, Not

    from lamp_pddl.pddl.up_bridge import to_up

    up = to_up(domain, problem)
    for i, plan in enumerate(plans):
        marks = [Fluent(f"fs_{i}_{j}", BoolType()) for j in range(len(plan) + 1)]
        for f in marks:
            up.add_fluent(f, default_initial_value=False)
        up.set_initial_value(marks[0](), True)
        for j, step in enumerate(plan):
            action = up.action(step.operator.name)
            objs = [o.name for o in step.objects]
            cond = And(*[Equals(p, up.object(o)) for p, o in zip(action.parameters, objs)]) if objs else True
            action.add_effect(marks[j + 1](), True, condition=And(marks[j](), cond))
            action.add_effect(marks[j](), False, condition=And(marks[j](), cond))
        up.add_goal(Not(marks[len(plan)]()))
    return up
