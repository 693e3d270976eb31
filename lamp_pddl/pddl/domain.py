"""Domains and problems: the typed PDDL model's top level (see :mod:`lamp_pddl.pddl.structs`).

Kept apart from the atoms and operators only for size; :mod:`lamp_pddl.pddl.structs`
re-exports both, so ``from lamp_pddl.pddl.structs import Domain, Problem`` keeps working.
"""
from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property

from lamp_pddl.pddl.structs import (GroundAtom, GroundOperator, LiftedOperator, Object, Predicate, Type, Variable,
                                    _check_args, _sorted_atoms, _unique, is_subtype)
from lamp_pddl.scene import check_pddl_name


@dataclass(frozen=True, order=True)
class Domain:
    """Types, predicates, operators and constants, each kept sorted by name.

    Sorting at construction makes domains built from differently ordered inputs equal and
    print byte-identical PDDL. Names must be unique across types, predicates, operators and
    constants (unified-planning keeps one namespace for them).
    """

    name: str
    types: tuple[Type, ...]
    predicates: tuple[Predicate, ...]
    operators: tuple[LiftedOperator, ...]
    constants: tuple[Object, ...] = ()

    def __post_init__(self):
        check_pddl_name(self.name, "domain.name")
        kinds = ("types", "predicates", "operators", "constants")
        for attr in kinds:
            object.__setattr__(self, attr, tuple(sorted(getattr(self, attr), key=lambda x: x.name)))
            _unique(attr, (x.name for x in getattr(self, attr)))
        _unique("types, predicates, operators or constants", (x.name for k in kinds for x in getattr(self, k)))
        for t in self.types:
            if t.parent is not None and (t.parent not in self.type_by_name or
                                         is_subtype(self.type_by_name[t.parent], t, self.type_by_name)):
                raise ValueError(f"domain {self.name}: type {t.name} has an undeclared or cyclic parent {t.parent}")
        uses = [(f"constant {c.name}", c.type) for c in self.constants]
        uses += [(f"predicate {p.name}", t) for p in self.predicates for t in p.types]
        uses += [(f"operator {op.name} parameter {v}", v.type) for op in self.operators for v in op.parameters]
        for where, t in uses:
            if t not in self.types:
                raise ValueError(f"domain {self.name}: {where} has type {t!r}, not among the domain's types")
        for op in self.operators:
            for atom in op.preconditions | op.negative_preconditions | op.add_effects | op.delete_effects:
                if atom.predicate not in self.predicates:
                    raise ValueError(f"domain {self.name}: operator {op.name} uses predicate "
                                     f"{atom.predicate.name}, not declared (or declared differently)")
                _check_args(atom.predicate, atom.args, (Variable, Object), self.type_by_name)
                for a in atom.args:
                    if isinstance(a, Object) and a not in self.constants:
                        raise ValueError(f"domain {self.name}: operator {op.name} uses object {a.name}, "
                                         "not a domain constant")

    @cached_property
    def type_by_name(self) -> dict[str, Type]:
        return {t.name: t for t in self.types}

    @cached_property
    def _by_name(self) -> dict[str, dict]:
        return {k: {x.name: x for x in getattr(self, k)} for k in ("types", "predicates", "operators", "constants")}

    def _lookup(self, kind: str, name: str):
        table = self._by_name[kind]
        if name not in table:
            raise KeyError(f"domain {self.name} has no {kind[:-1]} {name!r} (known: {', '.join(table) or 'none'})")
        return table[name]

    def type_named(self, name: str) -> Type:
        return self._lookup("types", name)

    def predicate_named(self, name: str) -> Predicate:
        return self._lookup("predicates", name)

    def operator_named(self, name: str) -> LiftedOperator:
        return self._lookup("operators", name)

    def constant_named(self, name: str) -> Object:
        return self._lookup("constants", name)

    def is_subtype(self, actual: Type, expected: Type) -> bool:
        return is_subtype(actual, expected, self.type_by_name)

    @property
    def requirements(self) -> tuple[str, ...]:
        """``:strips :typing``, plus ``:negative-preconditions`` / ``:equality`` / conditional
        effects (for resets) only when used."""
        req = [":strips", ":typing"]
        req += [":negative-preconditions"] if any(op.negative_preconditions for op in self.operators) else []
        resets = any(op.resets for op in self.operators)
        req += [":equality"] if resets or any(op.inequalities for op in self.operators) else []
        req += [":conditional-effects", ":universal-preconditions"] if resets else []
        return tuple(req)

    def to_pddl(self) -> str:
        """The domain file text (our own printer; deterministic)."""
        out = [f"(define (domain {self.name})", f" (:requirements {' '.join(self.requirements)})"]
        if self.types:
            out += [" (:types"] + [f"    {t.name} - {t.parent or 'object'}" for t in self.types] + [" )"]
        if self.constants:
            out += [" (:constants"] + [f"    {c.name} - {c.type.name}" for c in self.constants] + [" )"]
        out += [" (:predicates"] + [f"    {p.pddl()}" for p in self.predicates] + [" )"]
        out += [op.pddl() for op in self.operators]
        return "\n".join(out) + "\n)\n"

    def all_ground_operators(self, objects: Iterable[Object]) -> list[GroundOperator]:
        """Every legal grounding over ``objects`` and the constants, by operator then object names."""
        pool = sorted(set(objects) | set(self.constants), key=lambda o: o.name)
        result = []
        for op in self.operators:
            pairs = [(op.parameters.index(a), op.parameters.index(b)) for a, b in op.inequalities]
            choices = [[o for o in pool if self.is_subtype(o.type, v.type)] for v in op.parameters]
            result += [op.ground(combo, self.types) for combo in itertools.product(*choices)
                       if all(combo[i] != combo[j] for i, j in pairs)]
        return result


@dataclass(frozen=True, order=True)
class Problem:
    """A task in a domain: objects (constants not repeated here), initial state, goal atoms."""

    name: str
    domain: Domain
    objects: tuple[Object, ...]
    init: frozenset[GroundAtom]
    goal: frozenset[GroundAtom]

    def __post_init__(self):
        check_pddl_name(self.name, "problem.name")
        object.__setattr__(self, "objects", tuple(sorted(self.objects, key=lambda o: o.name)))
        object.__setattr__(self, "init", frozenset(self.init))
        object.__setattr__(self, "goal", frozenset(self.goal))
        _unique("objects or constants", (o.name for o in self.all_objects))
        domain = self.domain
        for o in self.objects:
            if o.name in domain._by_name["types"] or o.name in domain._by_name["predicates"] \
                    or o.name in domain._by_name["operators"]:
                raise ValueError(f"problem {self.name}: object {o.name} has the name of a domain type, "
                                 "predicate or operator")
            if o.type not in domain.types:
                raise ValueError(f"problem {self.name}: object {o.name} has type {o.type!r}, not in the domain")
        for attr in ("init", "goal"):
            for atom in getattr(self, attr):
                if not isinstance(atom, GroundAtom) or atom.predicate not in domain.predicates:
                    raise ValueError(f"problem {self.name}: {attr} atom {atom} is not a GroundAtom of a "
                                     "domain predicate")
                unknown = [o.name for o in atom.objects if self._object_by_name.get(o.name) != o]
                if unknown:
                    raise ValueError(f"problem {self.name}: {attr} atom {atom} uses unknown object {unknown[0]}")
                _check_args(atom.predicate, atom.objects, (Object,), domain.type_by_name)

    @cached_property
    def all_objects(self) -> tuple[Object, ...]:
        """The problem's objects and the domain's constants, sorted by name."""
        return tuple(sorted(self.objects + self.domain.constants, key=lambda o: o.name))

    @cached_property
    def _object_by_name(self) -> dict[str, Object]:
        return {o.name: o for o in self.all_objects}

    def object_named(self, name: str) -> Object:
        """The object or constant called ``name`` (KeyError if none)."""
        if name not in self._object_by_name:
            raise KeyError(f"problem {self.name} has no object or constant {name!r}")
        return self._object_by_name[name]

    def objects_of(self, type: Type | str) -> tuple[Object, ...]:
        """Objects and constants of ``type`` or a subtype, sorted by name."""
        t = self.domain.type_named(type) if isinstance(type, str) else type
        return tuple(o for o in self.all_objects if self.domain.is_subtype(o.type, t))

    def to_pddl(self) -> str:
        """The problem file text (our own printer; deterministic)."""
        out = [f"(define (problem {self.name})", f" (:domain {self.domain.name})"]
        out += [" (:objects"] + [f"    {o.name} - {o.type.name}" for o in self.objects] + [" )"]
        out += [" (:init"] + [f"    {a.pddl()}" for a in _sorted_atoms(self.init)] + [" )"]
        out += [" (:goal (and"] + [f"    {a.pddl()}" for a in _sorted_atoms(self.goal)] + [" ))"]
        return "\n".join(out) + "\n)\n"
