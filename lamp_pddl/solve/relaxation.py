"""Predicate-abstraction relaxation (paper App. F): what to drop when a model admits no plan.

Precondition predicates go one at a time, least supported by the demonstrations first (a
relation seen in few demos is the least trustworthy constraint), free relations last; every
precondition atom of a dropped predicate is removed. Refinement rejects what the relaxed model
allows and the world does not.
"""
from __future__ import annotations

from dataclasses import replace


def relax(domain, drop: set[str]):
    """``domain`` with every precondition atom of the predicates in ``drop`` removed."""
    from lamp_pddl.pddl.structs import Domain

    ops = [replace(op, preconditions=frozenset(a for a in op.preconditions if a.predicate.name not in drop))
           for op in domain.operators]
    return Domain(domain.name, domain.types, domain.predicates, tuple(ops), domain.constants)


def relaxation_order(model, domain) -> list[str]:
    """Precondition predicates, least supported by the demos first (free relations last)."""
    support = model.relation_support()
    used = sorted({a.predicate.name for op in domain.operators for a in op.preconditions})
    return sorted(used, key=lambda p: (p.startswith("free_"), support.get(p, 1.0), p))
