"""Predicate-abstraction relaxation (paper App. F): what to drop when a model admits no plan.

The free-volume relations go first, all at once: they are the constraints demos with few
objects cannot calibrate. With one can (or three planks) per demo every region nearly always
has room for another, so "room in region k" is learned as a precondition of actions that put
nothing there, and a scene with more objects falsifies it (the two legs under a cross plank fill
the plank's region that its retreat demands room in). Then the other precondition predicates go
one at a time, least supported by the demonstrations first (a relation seen in few demos is the
least trustworthy constraint). Every precondition atom of a dropped predicate is removed;
refinement rejects what the relaxed model allows and the world does not (a fifth can has no
room in a four-can box).
"""
from __future__ import annotations

from dataclasses import replace


def relax(domain, drop: set[str]):
    """``domain`` with every precondition atom of the predicates in ``drop`` removed."""
    from lamp_pddl.pddl.structs import Domain

    ops = [replace(op, preconditions=frozenset(a for a in op.preconditions if a.predicate.name not in drop))
           for op in domain.operators]
    return Domain(domain.name, domain.types, domain.predicates, tuple(ops), domain.constants)


def relaxation_order(model, domain) -> list[tuple[str, ...]]:
    """Relaxation steps, each the precondition predicates it drops: every free relation in one
    step, then the others one by one, least supported by the demos first."""
    support = model.relation_support()
    used = sorted({a.predicate.name for op in domain.operators for a in op.preconditions})
    free = tuple(p for p in used if p.startswith("free_"))
    rest = sorted((p for p in used if not p.startswith("free_")), key=lambda p: (support.get(p, 1.0), p))
    return ([free] if free else []) + [(p,) for p in rest]
