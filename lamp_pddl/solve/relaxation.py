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

That order is blind to *why* there is no plan. When the goal is out of reach even with every
delete effect ignored (:class:`Reachability`), a cheap fixpoint names the predicates that block
it, and :func:`unblocking_step` drops those first, least supported first: a model learned from 22
Dinner demos says "glass on the side table" only where its few glasses stood, so a test glass
elsewhere is on no table and no pick applies; the support order spent its six steps on bowl and
base relations while the blocking one came seventh.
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


GROUND_LIMIT = 20_000
"""Most ground operators :class:`Reachability` grounds; a larger problem is checked with every
argument ignored (a coarser test, as cheap for 24 cans as for 2)."""


class Reachability:
    """Delete-free reachability of a problem's atoms, with the precondition atoms of chosen
    predicates dropped: an over-approximation, so a goal atom it does not reach has no plan.

    Ground when the problem has at most :data:`GROUND_LIMIT` ground operators (a 40-demo Dinner
    model says one glass is on no table; ignoring arguments, the other glass on the side table
    would hide that), else with arguments ignored. Operators the problem has no objects for never
    apply; negative preconditions count as satisfiable; a reset adds its none-relation for every
    object it could touch."""

    def __init__(self, domain, problem):
        objects = _objects_by_type(domain, problem)
        self.ground: list | None = None
        """The ground operators as ``(precondition atoms, added atoms)``; None: arguments ignored."""
        if _n_ground(domain, objects) <= GROUND_LIMIT:
            atom = lambda a: (a.predicate.name, tuple(o.name for o in a.objects))  # noqa: E731
            self.ground = _ground(domain, objects)
            self.ops = self.ground
        else:
            atom = lambda a: (a.predicate.name,)  # noqa: E731
            self.ops = sorted({(tuple(sorted({atom(a) for a in op.preconditions})),
                                tuple(sorted({atom(a) for a in op.add_effects} | {(r.none.name,) for r in op.resets})))
                               for op in domain.operators if _groundings(op, objects)})
        self.init, self.goal = frozenset(map(atom, problem.init)), frozenset(map(atom, problem.goal))
        self.waiting: dict[tuple, list[int]] = {}
        for i, (pre, _) in enumerate(self.ops):
            for a in set(pre):
                self.waiting.setdefault(a, []).append(i)

    def reached(self, drop=frozenset()) -> set[tuple]:
        """The reachable atoms (``(predicate, object names)``, or ``(predicate,)`` when arguments
        are ignored)."""
        missing = [len({a for a in pre if a[0] not in drop}) for pre, _ in self.ops]
        reached: set[tuple] = set()
        queue: list[tuple] = []

        def add(atoms):
            for a in atoms:
                if a not in reached:
                    reached.add(a)
                    queue.append(a)

        add(self.init)
        for i, n in enumerate(missing):
            if n == 0:
                add(self.ops[i][1])
        while queue:
            atom = queue.pop()
            if atom[0] in drop:  # not counted in ``missing``
                continue
            for i in self.waiting.get(atom, ()):
                missing[i] -= 1
                if missing[i] == 0:
                    add(self.ops[i][1])
        return reached

    def blocking(self, reached: set[tuple]) -> set[str]:
        """Predicates with a precondition atom outside ``reached``."""
        return {a[0] for pre, _ in self.ops for a in pre if a not in reached}


def _objects_by_type(domain, problem) -> dict[str, list[str]]:
    """The names of the objects of each type (with its subtypes), the domain's constants too."""
    parents = {t.name: t.parent for t in domain.types}
    out: dict[str, list[str]] = {}
    for o in sorted(set(problem.objects) | set(domain.constants)):
        t = o.type.name
        while t is not None:
            out.setdefault(t, []).append(o.name)
            t = parents.get(t)
    return out


def _groundings(op, objects) -> int:
    """How many groundings of ``op`` the objects allow at most (0: none, as when two distinct
    glasses are asked of a scene with one)."""
    n, per_type = 1, {}
    for v in op.parameters:
        n *= len(objects.get(v.type.name, ()))
        per_type[v.type.name] = per_type.get(v.type.name, 0) + 1
    if op.distinct_parameters and any(k > len(objects.get(t, ())) for t, k in per_type.items()):
        return 0
    return n


def _n_ground(domain, objects) -> int:
    return sum(_groundings(op, objects) for op in domain.operators)


def _ground(domain, objects) -> list[tuple[tuple, tuple]]:
    """``(precondition atoms, added atoms)`` of every ground operator, atoms as ``(predicate,
    object names)``. Not :meth:`~lamp_pddl.pddl.domain.Domain.all_ground_operators`: its checked
    dataclasses took 12.0 s for a 12-block Jenga tower's 18,018 groundings, these tuples 1.3 s."""
    from itertools import product

    out = []
    for op in domain.operators:
        names = [v.name for v in op.parameters]
        pairs = [(names.index(a.name), names.index(b.name)) for a, b in op.inequalities]
        for combo in product(*(objects.get(v.type.name, []) for v in op.parameters)):
            if any(combo[i] == combo[j] for i, j in pairs):
                continue
            sub = dict(zip(names, combo))
            arg = lambda x: sub.get(x.name, x.name)  # noqa: E731  (a constant stands for itself)
            pre = tuple((a.predicate.name, tuple(map(arg, a.args))) for a in op.preconditions)
            add = [(a.predicate.name, tuple(map(arg, a.args))) for a in op.add_effects]
            for r in op.resets:  # every object the reset could touch gets its none-relation
                add += [(r.none.name, (sub[r.parameter.name], o) if r.position == 0 else (o, sub[r.parameter.name]))
                        for o in objects.get(r.other_type.name, [])]
            out.append((pre, tuple(add)))
    return out


def unblocking_step(reach: Reachability, candidates, support: dict[str, float],
                    dropped=()) -> tuple[str, ...] | None:
    """Precondition predicates among ``candidates`` to drop, besides those ``dropped`` already, so
    that ``reach`` reaches every goal atom, chosen greedily: one that unblocks the goal on its
    own, least supported first, else the one that reaches the most new atoms. None when the goal
    is not blocked that way (only a search can tell), or no drop of candidates unblocks it."""
    goal = reach.goal
    drop: list[str] = list(dropped)
    reached = reach.reached(frozenset(drop))
    while not goal <= reached:
        best = None
        for p in sorted(set(candidates) & reach.blocking(reached) - set(drop)):
            after = reach.reached(frozenset(drop + [p]))
            key = (not goal <= after, 0 if goal <= after else -len(after), support.get(p, 1.0), p)
            if len(after) > len(reached) and (best is None or key < best[0]):
                best = (key, p, after)
        if best is None:
            return None
        drop.append(best[1])
        reached = best[2]
    return tuple(drop[len(dropped):]) or None


def next_step(pending: list, dropped) -> tuple[str, ...] | None:
    """The next step of ``pending`` (a :func:`relaxation_order`, consumed) that drops a predicate
    not yet in ``dropped``, without those already dropped; None when none is left."""
    while pending:
        step = tuple(p for p in pending.pop(0) if p not in dropped)
        if step:
            return step
    return None
