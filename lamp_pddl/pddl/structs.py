"""The typed PDDL model every stage shares: types, objects, atoms, operators, domains, problems.

Why our own structs instead of unified-planning's model: the inventor builds and compares
thousands of atoms and operators, so they must be cheap, hashable *values* (frozen dataclasses,
equal when their contents are equal) with no hidden environment; and the paper's own code
numbered relations by set order, so here every printer sorts and nothing depends on set order
or ``PYTHONHASHSEED``. Conversion to unified-planning (planners, PDDL files) is in
:mod:`lamp_pddl.pddl.up_bridge`. Learned classifiers and samplers are not stored here; other
modules look them up by predicate name.

Semantics: typed STRIPS with negative preconditions. ``Type.parent`` None means ``object``.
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

    def __post_init__(self):
        check_pddl_name(self.name, "operator.name")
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
        return GroundOperator(self, objects, *(frozenset(x.ground(sub) for x in getattr(self, attr))
                                               for attr in _ATOM_SETS))


@dataclass(frozen=True, order=True)
class GroundOperator:
    """An operator bound to objects: a plan step. Build it with :meth:`LiftedOperator.ground`."""

    operator: LiftedOperator
    objects: tuple[Object, ...]
    preconditions: frozenset[GroundAtom]
    negative_preconditions: frozenset[GroundAtom]
    add_effects: frozenset[GroundAtom]
    delete_effects: frozenset[GroundAtom]

    @property
    def name(self) -> str:
        return self.operator.name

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
        return frozenset((frozenset(state) - self.delete_effects) | self.add_effects)

    def pddl(self) -> str:
        """The plan-line form ``(pick g c1 s1)``."""
        return "(" + " ".join([self.name] + [o.name for o in self.objects]) + ")"

    def __str__(self) -> str:
        return self.pddl()


from lamp_pddl.pddl.domain import Domain, Problem  # noqa: E402  (re-exported: the model's top level)
