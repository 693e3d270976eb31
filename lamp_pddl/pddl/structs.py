"""The typed PDDL model every stage shares: types, objects, atoms, operators, domains, problems.

Why our own structs instead of unified-planning's model: the inventor builds and compares
thousands of atoms and operators, so they must be cheap, hashable *values* (frozen dataclasses,
equal when their contents are equal) with no hidden environment; and the paper's own code
numbered relations by set order, so here every printer sorts and nothing depends on set order
or ``PYTHONHASHSEED``. Conversion to unified-planning (planners, PDDL files) is in
:mod:`lamp_pddl.pddl.up_bridge`. Learned classifiers and samplers are not stored here; other
modules look them up by predicate name.

Semantics: typed STRIPS with negative preconditions, plus :class:`Reset` effects (the learner's
exclusions, the solver's repairs). ``Type.parent`` None means ``object``.
An argument fits a parameter type when its type is that type or a descendant. An atom built
without a domain knows only each type's direct parent, so it accepts what it cannot decide;
Domain and Problem check every atom again against the full hierarchy.
Bad input raises ``ValueError`` (bad names: :class:`~lamp_pddl.errors.PddlNameError`).
"""
from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cached_property

from lamp_pddl.scene import check_pddl_name

_ATOM_SETS = ("preconditions", "negative_preconditions", "add_effects", "delete_effects")


def is_subtype(actual: "Type", expected: "Type", types: Mapping[str, "Type"] | None = None,
               unknown: bool = False) -> bool:
    """True if ``actual`` is ``expected`` or a descendant; ancestors are looked up in ``types``.

    ``unknown`` is the answer when the chain reaches an ancestor that ``types`` lacks.
    """
    types, seen, t = types or {}, set(), actual
    while t.name not in seen:
        if t.name == expected.name:
            return t.parent == expected.parent
        seen.add(t.name)
        if t.parent is None or t.parent == expected.name:
            return t.parent is not None
        if t.parent not in types:
            return unknown
        t = types[t.parent]
    return False


def _sorted_atoms(atoms: Iterable["LiftedAtom | GroundAtom"]) -> list:
    return sorted(atoms, key=lambda a: (a.predicate.name, tuple(str(x) for x in a.args)))


def _unique(kind: str, names: Iterable[str]) -> None:
    seen: set[str] = set()
    for n in names:
        if n in seen:
            raise ValueError(f"two {kind} named {n!r}")
        seen.add(n)


def _check_named(item, kind: str) -> None:
    check_pddl_name(item.name, f"{kind}.name")
    if not isinstance(item.type, Type):
        raise ValueError(f"{kind} {item.name}: type must be a Type, got {item.type!r}")


@dataclass(frozen=True, order=True)
class Type:
    """An object type; ``parent`` is the parent type's name (None: directly under ``object``)."""

    name: str
    parent: str | None = None

    def __post_init__(self):
        check_pddl_name(self.name, "type.name")
        if self.parent is not None:
            check_pddl_name(self.parent, f"type {self.name}.parent")

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, order=True)
class Object:
    """A named object (problem object, or domain constant)."""

    name: str
    type: Type

    def __post_init__(self):
        _check_named(self, "object")

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, order=True)
class Variable:
    """A typed operator parameter; ``name`` has no '?' (``str()`` adds it)."""

    name: str
    type: Type

    def __post_init__(self):
        _check_named(self, "variable")

    def __str__(self) -> str:
        return f"?{self.name}"


def _check_args(predicate: "Predicate", args: tuple, kinds: tuple[type, ...],
                types: Mapping[str, Type] | None = None) -> None:
    """Arity and types of ``args`` against ``predicate``; the error names both."""
    if len(args) != predicate.arity:
        raise ValueError(f"predicate {predicate.name} takes {predicate.arity} arguments, got {len(args)}: "
                         f"{' '.join(str(a) for a in args) or '()'}")
    for i, (arg, expected) in enumerate(zip(args, predicate.types)):
        if not isinstance(arg, kinds):
            raise ValueError(f"predicate {predicate.name} argument {i} ({arg!r}) must be one of "
                             f"{', '.join(k.__name__ for k in kinds)}")
        if not is_subtype(arg.type, expected, types, unknown=types is None):
            raise ValueError(f"predicate {predicate.name} argument {i} {arg} has type {arg.type.name}, "
                             f"expected {expected.name}")


@dataclass(frozen=True, order=True)
class Predicate:
    """A typed predicate symbol; call it with arguments to build an atom."""

    name: str
    types: tuple[Type, ...]

    def __post_init__(self):
        check_pddl_name(self.name, "predicate.name")
        object.__setattr__(self, "types", tuple(self.types))
        if not all(isinstance(t, Type) for t in self.types):
            raise ValueError(f"predicate {self.name}: types must be Type instances, got {self.types!r}")

    @property
    def arity(self) -> int:
        return len(self.types)

    def pddl(self) -> str:
        """The declaration, e.g. ``(on ?x0 - can ?x1 - surface)``."""
        return "(" + " ".join([self.name] + [f"?x{i} - {t.name}" for i, t in enumerate(self.types)]) + ")"

    def __call__(self, *args: Variable | Object) -> "LiftedAtom | GroundAtom":
        """A GroundAtom if every argument is an Object, else a LiftedAtom."""
        return (GroundAtom if all(isinstance(a, Object) for a in args) else LiftedAtom)(self, args)


@dataclass(frozen=True, order=True)
class LiftedAtom:
    """A predicate applied to variables and (as constants) objects."""

    predicate: Predicate
    args: tuple[Variable | Object, ...]

    def __post_init__(self):
        object.__setattr__(self, "args", tuple(self.args))
        _check_args(self.predicate, self.args, (Variable, Object))

    @property
    def variables(self) -> tuple[Variable, ...]:
        return tuple(a for a in self.args if isinstance(a, Variable))

    def pddl(self) -> str:
        return "(" + " ".join([self.predicate.name] + [str(a) for a in self.args]) + ")"

    def ground(self, sub: Mapping[Variable, Object]) -> "GroundAtom":
        """Replace every variable by its object in ``sub`` (constants stay)."""
        missing = [str(v) for v in self.variables if v not in sub]
        if missing:
            raise ValueError(f"cannot ground {self.pddl()}: no object for {', '.join(missing)}")
        return GroundAtom(self.predicate, tuple(sub[a] if isinstance(a, Variable) else a for a in self.args))

    def __str__(self) -> str:
        return self.pddl()


@dataclass(frozen=True, order=True)
class GroundAtom:
    """A predicate applied to objects: one fact of a state."""

    predicate: Predicate
    objects: tuple[Object, ...]

    def __post_init__(self):
        object.__setattr__(self, "objects", tuple(self.objects))
        _check_args(self.predicate, self.objects, (Object,))

    @property
    def args(self) -> tuple[Object, ...]:
        return self.objects

    def pddl(self) -> str:
        return "(" + " ".join([self.predicate.name] + [o.name for o in self.objects]) + ")"

    def __str__(self) -> str:
        return self.pddl()


@dataclass(frozen=True, order=True)
class Reset:
    """A universal side effect: for every object ``?o`` (not a parameter) with
    ``predicate(parameter, ?o)`` true before the action (``parameter`` at ``position``), the action
    makes it false and ``none(parameter, ?o)`` true.

    Why: a learned action names only the objects whose relations changed in the demos. Driving the
    base to one can also takes every other can out of reach, which one-can demos cannot show; the
    solver adds the resets it observes while refining (:mod:`lamp_pddl.solve.repair`). Putting a
    can on one table takes it off every other one, which the learner knows from its vocabulary
    (:meth:`lamp_pddl.learn.relations.Vocabulary.exclusions`). Printed as
    ``(forall (?o - t) (when ...))``, so an operator with resets needs conditional effects.
    """

    predicate: Predicate
    none: Predicate
    parameter: Variable
    position: int
    unless: tuple[tuple[Predicate, Variable], ...] = ()
    """``(p, v)``: spare an ``?o`` with ``p(v, ?o)`` (a can the gripper ``v`` holds moves with the
    base, so driving keeps it in reach)."""

    def __post_init__(self):
        object.__setattr__(self, "unless", tuple(sorted(set(self.unless))))
        for p, v in self.unless:
            if p.arity != 2 or p.types[1] != self.predicate.types[1 - self.position]:
                raise ValueError(f"reset {self.predicate.name}: 'unless' {p.name} must relate a parameter to the "
                                 f"reset object")
        if self.predicate.arity != 2 or self.none.types != self.predicate.types or self.position not in (0, 1):
            raise ValueError(f"reset {self.predicate.name} -> {self.none.name}: needs two binary predicates over "
                             f"the same types and position 0 or 1")
        if not is_subtype(self.parameter.type, self.predicate.types[self.position], unknown=True):
            raise ValueError(f"reset {self.predicate.name}: {self.parameter} - {self.parameter.type.name} cannot be "
                             f"argument {self.position}")

    @property
    def other_type(self) -> Type:
        return self.predicate.types[1 - self.position]

    def args(self, other):
        return (self.parameter, other) if self.position == 0 else (other, self.parameter)

    def pddl(self, parameters: tuple[Variable, ...]) -> str:
        names = {p.name for p in parameters}
        var = next(Variable(n, self.other_type) for n in (f"other{i}" for i in itertools.count()) if n not in names)
        cond = [self.predicate(*self.args(var)).pddl()]
        cond += [f"(not (= {var} {p}))" for p in parameters if p.type == var.type]
        cond += [f"(not {p(v, var).pddl()})" for p, v in self.unless]
        return (f"(forall ({var} - {var.type.name}) (when (and {' '.join(cond)}) "
                f"(and (not {self.predicate(*self.args(var)).pddl()}) {self.none(*self.args(var)).pddl()})))")


@dataclass(frozen=True, order=True)
class LiftedOperator:
    """A STRIPS action schema.

    With ``distinct_parameters`` (the paper's convention) any two parameters of the same
    type (exact type, not subtypes) must be bound to different objects: printed as
    ``(not (= ?a ?b))``, enforced by :meth:`ground`. When no two parameters share a type the
    flag means nothing and is normalised to True, so equal operators compare equal.
    """

    name: str
    parameters: tuple[Variable, ...]
    preconditions: frozenset[LiftedAtom]
    add_effects: frozenset[LiftedAtom]
    delete_effects: frozenset[LiftedAtom]
    negative_preconditions: frozenset[LiftedAtom] = frozenset()
    distinct_parameters: bool = True
    resets: tuple[Reset, ...] = ()

    def __post_init__(self):
        check_pddl_name(self.name, "operator.name")
        object.__setattr__(self, "resets", tuple(sorted(set(self.resets))))
        for r in self.resets:
            for v in (r.parameter, *(v for _, v in r.unless)):
                if v not in self.parameters:
                    raise ValueError(f"operator {self.name}: reset {r.predicate.name} uses {v}, not a parameter")
        object.__setattr__(self, "parameters", tuple(self.parameters))
        if not all(isinstance(p, Variable) for p in self.parameters):
            raise ValueError(f"operator {self.name}: parameters must be Variables, got {self.parameters!r}")
        _unique(f"parameters of operator {self.name}", (p.name for p in self.parameters))
        for attr in _ATOM_SETS:
            object.__setattr__(self, attr, frozenset(getattr(self, attr)))
            for atom in getattr(self, attr):
                if not isinstance(atom, LiftedAtom):
                    raise ValueError(f"operator {self.name}: {attr} holds {atom!r}, not a LiftedAtom")
                unknown = [str(v) for v in atom.variables if v not in self.parameters]
                if unknown:
                    raise ValueError(f"operator {self.name}: {atom.pddl()} in {attr} uses "
                                     f"{', '.join(unknown)}, not a parameter")
        for attr, other in (("preconditions", "negative_preconditions"), ("add_effects", "delete_effects")):
            both = getattr(self, attr) & getattr(self, other)
            if both:
                raise ValueError(f"operator {self.name}: {_sorted_atoms(both)[0]} is in both {attr} and {other}")
        if not self.same_type_pairs:
            object.__setattr__(self, "distinct_parameters", True)

    @cached_property
    def same_type_pairs(self) -> tuple[tuple[Variable, Variable], ...]:
        """Parameter pairs (in parameter order) that share a type."""
        return tuple((a, b) for a, b in itertools.combinations(self.parameters, 2) if a.type == b.type)

    @property
    def inequalities(self) -> tuple[tuple[Variable, Variable], ...]:
        """The pairs that must differ: all same-type pairs if ``distinct_parameters``."""
        return self.same_type_pairs if self.distinct_parameters else ()

    def pddl(self) -> str:
        """The ``(:action ...)`` block (atoms sorted, inequalities last)."""
        params = " ".join(f"{p} - {p.type.name}" for p in self.parameters)
        pre = [a.pddl() for a in _sorted_atoms(self.preconditions)]
        pre += [f"(not {a.pddl()})" for a in _sorted_atoms(self.negative_preconditions)]
        pre += [f"(not (= {a} {b}))" for a, b in self.inequalities]
        eff = [a.pddl() for a in _sorted_atoms(self.add_effects)]
        eff += [f"(not {a.pddl()})" for a in _sorted_atoms(self.delete_effects)]
        eff += [r.pddl(self.parameters) for r in self.resets]
        # :precondition is optional in PDDL, but the `pddl` package and pddl4j require it
        return "\n".join([f" (:action {self.name}", f"  :parameters ({params})",
                          f"  :precondition (and {' '.join(pre)})", f"  :effect (and {' '.join(eff)}))"])

    def ground(self, objects: Iterable[Object], types: Iterable[Type] = ()) -> "GroundOperator":
        """Bind the parameters to ``objects`` in order (types and distinctness checked).

        Pass the domain's ``types`` to check deep hierarchies (Domain and the bridge do).
        """
        objects, hierarchy = tuple(objects), {t.name: t for t in types}
        if len(objects) != len(self.parameters):
            raise ValueError(f"operator {self.name} takes {len(self.parameters)} objects, got {len(objects)}")
        for var, obj in zip(self.parameters, objects):
            if not isinstance(obj, Object) or not is_subtype(obj.type, var.type, hierarchy, not hierarchy):
                raise ValueError(f"operator {self.name}: parameter {var} - {var.type.name} cannot take {obj!r}")
        sub = dict(zip(self.parameters, objects))
        for a, b in self.inequalities:
            if sub[a] == sub[b]:
                raise ValueError(f"operator {self.name}: {a} and {b} must be different objects, both are {sub[a]}")
        resets = tuple((r.predicate, r.none, sub[r.parameter], r.position,
                        frozenset(o for v, o in sub.items() if v.type == r.other_type),
                        tuple((p, sub[v]) for p, v in r.unless)) for r in self.resets)
        return GroundOperator(self, objects, *(frozenset(x.ground(sub) for x in getattr(self, attr))
                                               for attr in _ATOM_SETS), resets)


@dataclass(frozen=True, order=True)
class GroundOperator:
    """An operator bound to objects: a plan step. Build it with :meth:`LiftedOperator.ground`."""

    operator: LiftedOperator
    objects: tuple[Object, ...]
    preconditions: frozenset[GroundAtom]
    negative_preconditions: frozenset[GroundAtom]
    add_effects: frozenset[GroundAtom]
    delete_effects: frozenset[GroundAtom]
    resets: tuple = ()
    """Per :class:`Reset`: (predicate, none, bound object, position, parameter objects it spares,
    ``unless`` bound: (predicate, object))."""

    @property
    def name(self) -> str:
        return self.operator.name

    @cached_property
    def _resets_by_name(self) -> dict:
        """The resets by their predicate's name: :meth:`reset_atoms` looks at each atom once."""
        by_name: dict = {}
        for r in self.resets:
            by_name.setdefault(r[0].name, []).append(r)
        return by_name

    def reset_atoms(self, state) -> tuple[frozenset[GroundAtom], frozenset[GroundAtom]]:
        """What the resets delete and add in ``state`` (conditions read in the state before).

        Plan reduction and the refiner's abstract simulation apply steps hundreds of thousands
        of times on states of hundreds of atoms, so atoms are screened by predicate name before
        the (dataclass) equality that decides.
        """
        if not self.resets:
            return frozenset(), frozenset()
        by_name = self._resets_by_name
        gone, new = set(), set()
        for a in state:
            resets = by_name.get(a.predicate.name)
            if resets is None:
                continue
            for pred, none, obj, pos, spared, unless in resets:
                other = a.objects[1 - pos]
                if a.predicate == pred and a.objects[pos] == obj and other not in spared \
                        and not any(GroundAtom(p, (g, other)) in state for p, g in unless):
                    gone.add(a)
                    new.add(GroundAtom(none, a.objects))
        return frozenset(gone), frozenset(new)

    def applicable(self, state: frozenset[GroundAtom]) -> bool:
        """Every precondition holds and no negative precondition does."""
        return self.preconditions <= state and not (self.negative_preconditions & state)

    def apply(self, state: frozenset[GroundAtom], check: bool = True) -> frozenset[GroundAtom]:
        """The successor state: deletes first, then adds (so an atom both deleted and added stays).

        Raises ValueError naming the first failed precondition unless ``check`` is False.
        """
        if check and not self.applicable(state):
            missing = _sorted_atoms(self.preconditions - state) + _sorted_atoms(self.negative_preconditions & state)
            raise ValueError(f"{self.pddl()} is not applicable: {missing[0]} "
                             f"{'is missing' if missing[0] in self.preconditions else 'holds'}")
        gone, new = self.reset_atoms(state)
        return frozenset((frozenset(state) - self.delete_effects - gone) | new | self.add_effects)

    def pddl(self) -> str:
        """The plan-line form ``(pick g c1 s1)``."""
        return "(" + " ".join([self.name] + [o.name for o in self.objects]) + ")"

    def __str__(self) -> str:
        return self.pddl()


from lamp_pddl.pddl.domain import Domain, Problem  # noqa: E402, F401  (re-exported: the model's top level)
