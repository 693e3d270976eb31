"""Per-solve repair of learned actions from side effects refinement observed.

A learned action names only the objects whose relations changed in the demonstrations. In a
one-can Cafe demo, driving the base to the can changes base-can relations of that can alone; in a
two-can task the same drive also takes the *other* can out of reach, and the STRIPS action cannot
say so. Plans then drive to can 2 "keeping" can 1 in reach, no base pose realises that, and
every replan proposes the same shortcut.

When a drive realises its own effects but loses relations later steps rely on, and every lost
relation is between a step object (the base) and an object outside the step, the refiner takes
the drive and reports what it lost. The solver lifts each lost relation to a :class:`Reset` of
the action ("every other can in region k of the base leaves it": ``forall`` + ``when``) and
replans from the real state with the repaired actions, which no longer promise the shortcut.
Repairs live for one solve; the exported ``domain.pddl`` stays the learned model.
"""
from __future__ import annotations

from dataclasses import replace


def liftable(step_bodies: list[str], lost: set, held: str | None = None) -> tuple[tuple[str, int, int], ...] | None:
    """``(predicate, position, parameter index)`` per lost atom, or None if one cannot be lifted.

    ``lost`` holds abstraction atoms ``(predicate, (body, body))``; an atom lifts when exactly one
    of its two bodies is a step object (by index into ``step_bodies``) and its relation is a
    region relation ``t1_t2_k`` (k >= 1) whose pair has a none relation ``t1_t2_0``. A relation
    of the ``held`` body never lifts: it left because it rode along, not as a side effect on
    objects the action does not name.
    """
    out = []
    for pred, args in sorted(lost):
        if held is not None and held in args:
            return None
        inside = [b in step_bodies for b in args]
        stem, _, k = pred.rpartition("_")
        if len(args) != 2 or sum(inside) != 1 or pred.startswith(("free_", "holding_")) or not k.isdigit() \
                or k == "0" or not stem:
            return None
        pos = inside.index(True)
        out.append((pred, pos, step_bodies.index(args[pos])))
    return tuple(out) if out else None


def resets_for(domain, operator_name: str, items) -> frozenset:
    """The :class:`~lamp_pddl.pddl.structs.Reset` effects of ``items`` (from :func:`liftable`)."""
    from lamp_pddl.pddl.structs import Reset

    op = domain.operator_named(operator_name)
    names = {p.name for p in domain.predicates}
    out = set()
    for pred, pos, index in items:
        none = pred.rpartition("_")[0] + "_0"
        if none in names:
            p = domain.predicate_named(pred)
            other = p.types[1 - pos]
            # what a gripper of the action holds moves with the robot: never reset it
            unless = tuple((h, v) for h in domain.predicates if h.name.startswith("holding_") and h.arity == 2
                           and h.types[1] == other for v in op.parameters if v.type == h.types[0])
            out.add(Reset(p, domain.predicate_named(none), op.parameters[index], pos, unless))
    return frozenset(out)


def with_resets(domain, resets: dict[str, frozenset]):
    """``domain`` with each named operator's resets extended by ``resets[name]``."""
    if not resets:
        return domain
    return _resets_replaced(domain, lambda op: set(op.resets) | set(resets.get(op.name, ())))


def without_learned_resets(domain, repairs: dict[str, frozenset]):
    """``domain`` with only the repairs' resets: the learner's exclusions left out.

    The exclusions are true of every demonstration, but together with a repair they can leave
    a heuristic search without guidance: on a learned Cafe replan, lama-first found a plan in
    1.3 s with the exclusions alone and in 0.1 s with the drive repair alone, and none in 150 s
    with both. Without them plans may promise that a can left the counter still stands there;
    refinement finds that out and replans, as it did before the learner had them.
    """
    return _resets_replaced(domain, lambda op: [r for r in op.resets if r in repairs.get(op.name, ())])


def _resets_replaced(domain, resets_of):
    """``domain`` with each operator's resets ``resets_of(operator)``."""
    from lamp_pddl.pddl.structs import Domain

    ops = tuple(replace(op, resets=tuple(resets_of(op))) for op in domain.operators)
    return Domain(domain.name, domain.types, domain.predicates, ops, domain.constants)


def reset_atoms(step, atoms: set, body: dict[str, str]) -> tuple[set, set]:
    """What a repaired plan step's resets delete and add among abstraction ``atoms``
    (``(predicate, bodies)``); ``body`` maps PDDL object names to body names."""
    gone, new = set(), set()
    for pred, none, obj, pos, spared, unless in step.resets:
        spare = {body[o.name] for o in spared}
        for p, args in atoms:
            if p == pred.name and args[pos] == body[obj.name] and args[1 - pos] not in spare \
                    and not any((u.name, (body[g.name], args[1 - pos])) in atoms for u, g in unless):
                gone.add((p, args))
                new.add((none.name, args))
    return gone, new


def describe(operator_name: str, reset) -> str:
    """One line for result.json: ``a8: base_can_2 -> base_can_0 for every other can not held``."""
    held = " not held" if reset.unless else ""
    return f"{operator_name}: {reset.predicate.name} -> {reset.none.name} for every other {reset.other_type.name}{held}"
