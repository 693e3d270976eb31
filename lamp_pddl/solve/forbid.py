"""Forbid found plans: a compilation that makes any oneshot planner return a *new* plan.

The found plans form a trie. A 0-ary fluent per trie node tracks how much of a found plan the
current action sequence has followed (``fp_0`` is the root; leaving the trie sets ``fp_off``).
Every action gets conditional effects that advance the marker along the trie when its grounding
matches a child, or drop it off the trie otherwise; the goal additionally requires that no
node ending a found plan is marked. The planner is therefore free to reuse any prefix, but not
to return a plan it returned before. Generic over unified-planning engines.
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
