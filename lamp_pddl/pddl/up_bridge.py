"""Conversion between :mod:`lamp_pddl.pddl.structs` and unified-planning (planners, PDDL files).

Why a bridge instead of using UP's model throughout: UP objects carry an environment and
compare by identity-like rules, and a re-read problem's objects are not the original's (so
plans must be mapped through *names*). Our structs are plain values; UP is used at the edges:
to call planners and to read/write PDDL.

What PDDLWriter would change, and what we do about it (checked on unified-planning 1.3.0):

* It names the domain ``<problem name>-domain`` and the problem ``<name>-problem``: the
  writers put our own names back into the two ``(define ...)`` headers.
* It keeps one namespace for all parameters and renames a parameter whose name is already
  taken by a different (name, type) pair (``?x - can`` after ``?x - gripper`` becomes
  ``?x_0``). Predicate signatures are written first, so :func:`to_up` gives them names that
  no operator variable of another type uses (``can0``, ``can1``, ... per type). Operator
  variables keep their names unless two operators use one name with different types; then
  the later one is renamed in the file (harmless: only the variable's spelling changes).
  Types, predicates, actions and objects are checked to be written under our exact names.
* It declares as ``:constants`` the objects that actions mention, in set order (so the
  order followed ``PYTHONHASHSEED``): the writers hand it our constants, sorted.
* It omits an empty ``:precondition``, which the `pddl` package cannot parse: the domain
  writer puts ``:precondition (and )`` back.
"""
from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Sequence
from pathlib import Path

import unified_planning.model as upm
from unified_planning.environment import get_environment
from unified_planning.io import PDDLReader, PDDLWriter
from unified_planning.plans import ActionInstance, SequentialPlan

from lamp_pddl.files import write_atomic
from lamp_pddl.pddl.structs import (Domain, GroundAtom, GroundOperator, LiftedAtom, LiftedOperator, Object,
                                    Predicate, Problem, Reset, Type, Variable, _sorted_atoms)

__all__ = ["from_up", "plan_from_up", "plan_to_up", "read_pddl", "to_up", "write_domain_pddl",
           "write_problem_pddl"]


def _environment():
    """UP's global environment (planners use it by default), with its banner silenced."""
    env = get_environment()
    env.credits_stream = None
    return env


def _signature_names(domain: Domain) -> dict[tuple[str, int], str]:
    """(type name, k) -> a fluent-signature parameter name no operator variable of another type uses."""
    used: dict[str, set[str]] = {}
    for op in domain.operators:
        for v in op.parameters:
            used.setdefault(v.name, set()).add(v.type.name)
    names = {}
    for p in domain.predicates:
        for t in set(p.types):
            for k in range(p.types.count(t)):
                name = f"{t.name}{k}"
                while used.get(name, {t.name}) != {t.name}:
                    name += "_"
                names[(t.name, k)] = name
                used.setdefault(name, set()).add(t.name)
    return names


class KindOnceProblem(upm.Problem):
    """A UP problem whose kind, once :meth:`freeze_kind` is called, is not computed again.

    UP derives a problem's kind by walking every action and expression, and asks for it about
    seven times per solve (the engine's support check, the PDDL writer, Fast Downward's
    options): 0.06 s each on a learned 8-can Cafe problem, 0.4 s of every 3.9-s plan. A
    planner freezes it just before solving; the problem must not change after that."""

    _frozen_kind = None

    @property
    def kind(self):
        return self._frozen_kind if self._frozen_kind is not None else super().kind

    def freeze_kind(self) -> None:
        self._frozen_kind = None
        self._frozen_kind = super().kind


def to_up(domain: Domain, problem: Problem | None = None) -> upm.Problem:
    """A UP problem for ``domain`` (and ``problem``'s objects, init and goal, if given).

    The UP problem is named after ``problem`` if given, else after ``domain``; constants
    become ordinary objects (UP has no constants; our writers declare them as ``:constants``).
    """
    if problem is not None and problem.domain != domain:
        raise ValueError(f"problem {problem.name} belongs to domain {problem.domain.name}, not to {domain.name}")
    env = _environment()
    up = KindOnceProblem(problem.name if problem else domain.name, env)
    utypes: dict[str, upm.Type] = {}

    def utype(t: Type) -> upm.Type:
        if t.name not in utypes:
            father = utype(domain.type_named(t.parent)) if t.parent else None
            utypes[t.name] = env.type_manager.UserType(t.name, father)
        return utypes[t.name]

    for t in domain.types:  # UP has no public call to declare a type that nothing uses yet (1.3.0, pinned)
        up._add_user_type(utype(t))
    sig = _signature_names(domain)
    fluents = {}
    for p in domain.predicates:
        counts: dict[str, int] = {}
        params = []
        for t in p.types:
            k = counts[t.name] = counts.get(t.name, -1) + 1
            params.append(upm.Parameter(sig[(t.name, k)], utype(t), env))
        fluents[p.name] = upm.Fluent(p.name, env.type_manager.BoolType(), params, env)
        up.add_fluent(fluents[p.name], default_initial_value=False)
    objects = {o.name: upm.Object(o.name, utype(o.type), env)
               for o in domain.constants + (problem.objects if problem else ())}
    up.add_objects(list(objects.values()))
    em = env.expression_manager
    for op in domain.operators:
        action = upm.InstantaneousAction(op.name, {v.name: utype(v.type) for v in op.parameters}, _env=env)
        args = {v: action.parameter(v.name) for v in op.parameters}

        def fexp(atom: LiftedAtom):
            return fluents[atom.predicate.name](*(args[a] if isinstance(a, Variable) else objects[a.name]
                                                  for a in atom.args))

        for atom in _sorted_atoms(op.preconditions):
            action.add_precondition(fexp(atom))
        for atom in _sorted_atoms(op.negative_preconditions):
            action.add_precondition(em.Not(fexp(atom)))
        for a, b in op.inequalities:
            action.add_precondition(em.Not(em.Equals(args[a], args[b])))
        for atom in _sorted_atoms(op.add_effects):
            action.add_effect(fexp(atom), True)
        for atom in _sorted_atoms(op.delete_effects):
            action.add_effect(fexp(atom), False)
        for r in op.resets:
            var = upm.Variable("reset_other", utype(r.other_type), env)
            cells = r.args(var)
            pair = [args[c] if isinstance(c, Variable) else c for c in cells]
            cond = em.And(fluents[r.predicate.name](*pair),
                          *[em.Not(em.Equals(var, args[v])) for v in op.parameters if v.type == r.other_type],
                          *[em.Not(fluents[p.name](args[v], var)) for p, v in r.unless])
            action.add_effect(fluents[r.predicate.name](*pair), False, cond, forall=[var])
            action.add_effect(fluents[r.none.name](*pair), True, cond, forall=[var])
        up.add_action(action)
    if problem is not None:
        for atom in _sorted_atoms(problem.init):
            up.set_initial_value(fluents[atom.predicate.name](*(objects[o.name] for o in atom.objects)), True)
        for atom in _sorted_atoms(problem.goal):
            up.add_goal(fluents[atom.predicate.name](*(objects[o.name] for o in atom.objects)))
    return up


def _unsupported(where: str, what: str) -> ValueError:
    return ValueError(f"{where}: {what} is not supported (lamp_pddl reads typed STRIPS with negative "
                      "preconditions, (not (= ?a ?b)) and resets (forall + when) only)")


def _conjuncts(node) -> list:
    return [c for arg in node.args for c in _conjuncts(arg)] if node.is_and() else [node]


def _cell(arg, var):
    """``var`` for the universal variable, a parameter's name, or None for anything else."""
    if arg.is_variable_exp():
        return var if arg.variable() == var else None
    return arg.parameter().name if arg.is_parameter_exp() else None


def _read_resets(effects: list, params: tuple[Variable, ...], predicates: dict, where: str) -> tuple[Reset, ...]:
    """The :class:`Reset` effects among an action's universal effects, in exactly the form
    :meth:`Reset.pddl` prints: ``(forall (?o - t) (when (and (p ?x ?o) (not (= ?o ?y))...
    (not (h ?g ?o))...) (and (not (p ?x ?o)) (p_0 ?x ?o))))`` with an inequality for every
    parameter of type t. Anything else universal is refused, naming the action."""
    groups: dict[tuple, list] = {}
    for eff in effects:
        groups.setdefault((tuple(eff.forall), eff.condition), []).append(eff)
    form = "(forall (?o - t) (when (and (p ?x ?o) (not (= ?o ?y)) ...) (and (not (p ?x ?o)) (p_0 ?x ?o))))"
    out = []
    by_name = {v.name: v for v in params}
    for (variables, cond), effs in groups.items():
        first = effs[0]
        if len(variables) != 1 or len(effs) != 2 or any(not e.is_assignment() for e in effs):
            raise _unsupported(where, f"the universal effect {first} (only resets of the form {form})")
        var = variables[0]
        gone = next((e for e in effs if e.value.is_false()), None)
        new = next((e for e in effs if e.value.is_true()), None)
        parts = _conjuncts(cond)
        ok = gone is not None and new is not None and bool(parts) and parts[0] == gone.fluent \
            and new.fluent.fluent() != gone.fluent.fluent()
        cells = [_cell(a, var) for a in gone.fluent.args] if ok else []
        ok = ok and len(cells) == 2 and cells.count(var) == 1 and None not in cells \
            and cells == [_cell(a, var) for a in new.fluent.args]
        if ok:
            pos = 1 - cells.index(var)
            same = {v.name for v in params if v.type.name == var.type.name}
            unequal, unless = set(), []
            for c in parts[1:]:
                inner = c.arg(0) if c.is_not() else None
                if inner is not None and inner.is_equals() and sorted(_cell(a, var) is var for a in inner.args) \
                        == [False, True] and None not in [_cell(a, var) for a in inner.args]:
                    unequal.add(next(_cell(a, var) for a in inner.args if _cell(a, var) is not var))
                elif inner is not None and inner.is_fluent_exp() and inner.arg(0).is_parameter_exp() \
                        and inner.arg(1).is_variable_exp() and inner.arg(1).variable() == var:
                    unless.append((predicates[inner.fluent().name], by_name[inner.arg(0).parameter().name]))
                else:
                    ok = False
            ok = ok and unequal == same
        if not ok:
            raise _unsupported(where, f"the universal effect {first} (only resets of the form {form})")
        try:
            out.append(Reset(predicates[gone.fluent.fluent().name], predicates[new.fluent.fluent().name],
                             by_name[cells[pos]], pos, tuple(unless)))
        except ValueError as exc:
            raise _unsupported(where, f"the reset {first} ({exc})") from None
    return tuple(out)


def from_up(up_problem: upm.Problem, domain_name: str | None = None, problem_name: str | None = None,
            constant_names: Iterable[str] | None = None) -> tuple[Domain, Problem | None]:
    """Our Domain and Problem from a UP problem in the STRIPS subset :func:`to_up` produces.

    A UP problem has one name; it names the domain unless ``domain_name`` is given, and the
    problem unless ``problem_name`` is. UP has no constants: the objects named in
    ``constant_names`` are, by default the objects that actions mention. The Problem is None
    when there is nothing beyond the domain (no other objects, no true initial fact, no goal).
    Anything outside the subset raises ValueError naming where.
    """
    types: dict[str, Type] = {}

    def our_type(ut) -> Type:
        if not ut.is_user_type():
            raise _unsupported(f"problem {up_problem.name}", f"type {ut}")
        if ut.name not in types:
            types[ut.name] = Type(ut.name, ut.father.name if ut.father is not None else None)
        return types[ut.name]

    for ut in up_problem.user_types:
        our_type(ut)
    predicates = {}
    defaults = up_problem.fluents_defaults
    for f in up_problem.fluents:
        if not f.type.is_bool_type():
            raise _unsupported(f"fluent {f.name}", f"the non-boolean type {f.type}")
        if f in defaults and not defaults[f].is_false():
            raise _unsupported(f"fluent {f.name}", "a default value other than false")
        predicates[f.name] = Predicate(f.name, tuple(our_type(p.type) for p in f.signature))
    objects = {o.name: Object(o.name, our_type(o.type)) for o in up_problem.all_objects}
    constants = {objects[n] for n in constant_names or ()}
    operators = []
    for action in up_problem.actions:
        where = f"action {action.name}"
        if not isinstance(action, upm.InstantaneousAction):
            raise _unsupported(where, f"a {type(action).__name__}")
        params = tuple(Variable(p.name, our_type(p.type)) for p in action.parameters)
        by_name = {v.name: v for v in params}

        def atom(node) -> LiftedAtom:
            if not node.is_fluent_exp():
                raise _unsupported(where, f"the expression {node}")
            args = []
            for arg in node.args:
                if arg.is_parameter_exp():
                    args.append(by_name[arg.parameter().name])
                elif arg.is_object_exp():
                    args.append(objects[arg.object().name])
                    if constant_names is None:
                        constants.add(args[-1])
                else:
                    raise _unsupported(where, f"the argument {arg} in {node}")
            return LiftedAtom(predicates[node.fluent().name], tuple(args))

        pre, neg, pairs = set(), set(), set()
        for cond in (c for p in action.preconditions for c in _conjuncts(p)):
            if cond.is_not() and cond.arg(0).is_equals():
                a, b = cond.arg(0).args
                if not (a.is_parameter_exp() and b.is_parameter_exp()):
                    raise _unsupported(where, f"the inequality {cond}")
                pairs.add(frozenset((a.parameter().name, b.parameter().name)))
            elif cond.is_not():
                neg.add(atom(cond.arg(0)))
            elif not cond.is_true():
                pre.add(atom(cond))
        adds, dels = set(), set()
        universal = [e for e in action.effects if e.is_forall()]
        resets = _read_resets(universal, params, predicates, where)
        for eff in (e for e in action.effects if not e.is_forall()):
            if eff.is_conditional() or not eff.is_assignment():
                raise _unsupported(where, f"the effect {eff} (conditional, forall or numeric)")
            if not (eff.value.is_true() or eff.value.is_false()):
                raise _unsupported(where, f"the effect {eff} (non-constant value)")
            (adds if eff.value.is_true() else dels).add(atom(eff.fluent))
        same_type = {frozenset((a.name, b.name)) for a, b in itertools.combinations(params, 2) if a.type == b.type}
        if pairs and pairs != same_type:
            raise _unsupported(where, "(not (= ..)) on some but not all pairs of same-type parameters")
        operators.append(LiftedOperator(action.name, params, frozenset(pre), frozenset(adds), frozenset(dels),
                                        frozenset(neg), distinct_parameters=bool(pairs) or not same_type,
                                        resets=resets))
    domain = Domain(domain_name or up_problem.name, tuple(types.values()), tuple(predicates.values()),
                    tuple(operators), tuple(constants))

    def ground(node, where: str) -> GroundAtom:
        if not node.is_fluent_exp() or not all(a.is_object_exp() for a in node.args):
            raise _unsupported(where, f"the expression {node}")
        return GroundAtom(predicates[node.fluent().name], tuple(objects[a.object().name] for a in node.args))

    init = frozenset(ground(k, "initial state") for k, v in up_problem.explicit_initial_values.items()
                     if v.is_true())
    goal = frozenset(ground(g, "goal") for node in up_problem.goals for g in _conjuncts(node))
    others = tuple(o for o in objects.values() if o not in constants)
    if not (others or init or goal):
        return domain, None
    return domain, Problem(problem_name or up_problem.name, domain, others, init, goal)


def _check_names(writer: PDDLWriter, up_problem: upm.Problem) -> None:
    """Types, predicates, actions and objects must be written under their own names."""
    items = list(up_problem.user_types) + list(up_problem.fluents) + list(up_problem.actions) \
        + list(up_problem.all_objects)
    for item in items:
        written = writer.get_pddl_name(item)
        if written != item.name:
            raise RuntimeError(f"PDDLWriter renamed {item.name!r} to {written!r}")


def _writer(up_problem: upm.Problem, domain: Domain) -> PDDLWriter:
    """A PDDLWriter whose ``:constants`` are exactly our constants, sorted.

    On its own PDDLWriter declares as constants the objects that actions mention, collected
    in sets, so their order follows ``PYTHONHASHSEED`` (and unused constants would move to
    the problem file); we hand it our constants as sorted lists instead.
    """
    writer = PDDLWriter(up_problem)
    writer.domain_objects = {up_problem.user_type(t.name): [up_problem.object(c.name) for c in domain.constants
                                                             if c.type == t]
                             for t in domain.types if any(c.type == t for c in domain.constants)}
    return writer


def _set_header(text: str, pattern: str, replacement: str) -> str:
    new, n = re.subn(pattern, replacement, text, count=1)
    if n != 1:
        raise RuntimeError(f"unexpected PDDLWriter output: no {pattern!r} in {text[:80]!r}")
    return new


def write_domain_pddl(domain: Domain, path: str | Path) -> Path:
    """Write ``domain`` through UP's PDDLWriter, atomically, under our own names."""
    up = to_up(domain)
    writer = _writer(up, domain)
    text = writer.get_domain()
    _check_names(writer, up)
    text = _set_header(text, r"\A\(define \(domain [^\s()]+\)", f"(define (domain {domain.name})")
    # PDDLWriter omits an empty :precondition; the `pddl` package and pddl4j reject that
    text = re.sub(r"(\n  :parameters \([^()]*\))\n  :effect", r"\1\n  :precondition (and )\n  :effect", text)
    return write_atomic(path, text)


def write_problem_pddl(domain: Domain, problem: Problem, path: str | Path) -> Path:
    """Write ``problem`` through UP's PDDLWriter, atomically, naming ``domain`` in ``:domain``."""
    up = to_up(domain, problem)
    writer = _writer(up, domain)
    writer.get_domain()  # mangles domain items first, exactly as in the domain file
    text = writer.get_problem()
    _check_names(writer, up)
    text = _set_header(text, r"\A\(define \(problem [^\s()]+\)\s*\(:domain [^\s()]+\)",
                       f"(define (problem {problem.name})\n (:domain {domain.name})")
    return write_atomic(path, text)


def read_pddl(domain_path: str | Path, problem_path: str | Path | None = None) -> tuple[Domain, Problem | None]:
    """Parse PDDL files with UP's PDDLReader and convert with :func:`from_up`.

    With a problem file the reader names everything after the problem and merges the
    domain's constants into the objects, so the domain file is parsed on its own first: its
    name and objects are the domain's name and constants.
    """
    _environment()
    alone = PDDLReader().parse_problem(str(domain_path))
    constants = [o.name for o in alone.all_objects]
    if problem_path is None:
        return from_up(alone, constant_names=constants)
    up = PDDLReader().parse_problem(str(domain_path), str(problem_path))
    domain, problem = from_up(up, domain_name=alone.name, constant_names=constants)
    if problem is None:  # an empty problem is still a problem
        problem = Problem(up.name, domain, (), frozenset(), frozenset())
    return domain, problem


def plan_from_up(up_plan: SequentialPlan, domain: Domain, problem: Problem) -> list[GroundOperator]:
    """Our ground operators for a UP sequential plan, matched by action and object names."""
    steps = []
    for ai in up_plan.actions:
        if not all(p.is_object_exp() for p in ai.actual_parameters):
            raise ValueError(f"plan step {ai} has a parameter that is not an object")
        steps.append(domain.operator_named(ai.action.name).ground(
            [problem.object_named(p.object().name) for p in ai.actual_parameters], domain.types))
    return steps


def plan_to_up(plan: Sequence[GroundOperator], up_problem: upm.Problem) -> SequentialPlan:
    """A UP plan for ``up_problem`` (any problem with our names, e.g. a re-read one)."""
    env = up_problem.environment
    return SequentialPlan([ActionInstance(up_problem.action(step.name),
                                          [up_problem.object(o.name) for o in step.objects]) for step in plan],
                          env)
