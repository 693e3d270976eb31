"""Plan steps refinement showed cannot follow their predecessor: left out when planning again.

A placement is refined with the next step in view: when a release follows, the placement's
samples must also give the release its effects (where the open hand ends up relative to the
bodies around it). When every sample gives the placement its own effects but none the
release's, the samples are not to blame but the release the plan chose: a learned Keva pi
placed its cross plank from a centred top grasp, and the plan's release said "the open hand 8 cm
off one leg", which no such placement gives. Backtracking over earlier samples cannot change
that, and the top-k plans all kept that release, so the solver replans from the placement's
start state without that ground release (:func:`block_steps`), and the planner picks another
release ("the open hand above the plank"), which refines at once.

Blocking is per ground step (operator and objects), as a negative precondition on a fresh
predicate ``blocked_<operator>`` true of the blocked objects in the initial state, so any PDDL
planner honours it. :func:`unblocked` maps plan steps back to the model's own operators.
"""
from __future__ import annotations


def blocked_name(operator_name: str) -> str:
    return f"blocked_{operator_name}"


def block_steps(domain, problem, steps: list):
    """``(domain, problem)`` in which no ground step of ``steps`` is applicable."""
    from dataclasses import replace

    from lamp_pddl.pddl.structs import Domain, GroundAtom, LiftedAtom, Predicate, Problem

    if not steps:
        return domain, problem
    names = sorted({s.operator.name for s in steps})
    taken = {p.name for p in domain.predicates}
    preds = {}
    for name in names:
        op = domain.operator_named(name)
        pred_name = blocked_name(name)
        if pred_name in taken:
            raise ValueError(f"domain {domain.name} already has a predicate {pred_name}")
        preds[name] = Predicate(pred_name, tuple(v.type for v in op.parameters))
    ops = []
    for op in domain.operators:
        if op.name in preds:
            atom = LiftedAtom(preds[op.name], tuple(op.parameters))
            op = replace(op, negative_preconditions=frozenset(op.negative_preconditions) | {atom})
        ops.append(op)
    new_domain = Domain(domain.name, domain.types, tuple(domain.predicates) + tuple(preds[n] for n in names),
                        tuple(ops), domain.constants)
    facts = frozenset(GroundAtom(preds[s.operator.name], tuple(s.objects)) for s in steps)
    return new_domain, Problem(problem.name, new_domain, problem.objects, problem.init | facts, problem.goal)


def unblocked(plan: list, domain) -> list:
    """``plan`` (steps of a :func:`block_steps` domain) as steps of ``domain``."""
    return [domain.operator_named(s.operator.name).ground(s.objects, domain.types) for s in plan]
