"""The typed PDDL structs: printing, validation, grounding and STRIPS semantics."""
import random

import pytest

from lamp_pddl.errors import PddlNameError
from lamp_pddl.pddl import (Domain, GroundAtom, LiftedAtom, LiftedOperator, Object, Predicate, Problem, Reset,
                            Type, Variable, is_subtype)

from cans import (C, C1, C2, CAN, DOMAIN, EMPTY, FROM, G, G1, GRIPPER, HOLDING, MOVE, ON, PICK,  # noqa: E402,F401
                  PROBLEM, S, S1, S2, SURFACE, TO)

DOMAIN_PDDL = """\
(define (domain cans)
 (:requirements :strips :typing :negative-preconditions :equality)
 (:types
    can - object
    gripper - object
    surface - object
 )
 (:predicates
    (hand-empty ?x0 - gripper)
    (holding ?x0 - gripper ?x1 - can)
    (on ?x0 - can ?x1 - surface)
 )
 (:action move
  :parameters (?g - gripper ?c - can ?from - surface ?to - surface)
  :precondition (and (hand-empty ?g) (on ?c ?from) (not (on ?c ?to)) (not (= ?from ?to)))
  :effect (and (on ?c ?to) (not (on ?c ?from))))
 (:action pick
  :parameters (?g - gripper ?c - can ?s - surface)
  :precondition (and (hand-empty ?g) (on ?c ?s))
  :effect (and (holding ?g ?c) (not (hand-empty ?g)) (not (on ?c ?s))))
)
"""

PROBLEM_PDDL = """\
(define (problem two-cans)
 (:domain cans)
 (:objects
    c1 - can
    c2 - can
    g1 - gripper
    s1 - surface
    s2 - surface
 )
 (:init
    (hand-empty g1)
    (on c1 s1)
    (on c2 s1)
 )
 (:goal (and
    (holding g1 c1)
    (on c2 s2)
 ))
)
"""


def test_domain_and_problem_print_expected_pddl():
    assert DOMAIN.to_pddl() == DOMAIN_PDDL
    assert PROBLEM.to_pddl() == PROBLEM_PDDL
    assert ON.pddl() == "(on ?x0 - can ?x1 - surface)" and ON.arity == 2
    assert str(FROM) == "?from" and ON(C, FROM).pddl() == "(on ?c ?from)" and ON(C1, S1).pddl() == "(on c1 s1)"


def test_requirements_only_when_used():
    plain = Domain("plain", (GRIPPER, CAN, SURFACE), (HOLDING, ON, EMPTY), (PICK,))
    assert plain.requirements == (":strips", ":typing")
    assert "(:requirements :strips :typing)\n" in plain.to_pddl() and "(not (=" not in plain.to_pddl()


def test_predicate_call_builds_lifted_or_ground_atoms_and_checks_arguments():
    assert isinstance(ON(C, S1), LiftedAtom) and isinstance(ON(C1, S1), GroundAtom)
    with pytest.raises(ValueError, match="predicate on takes 2 arguments, got 1"):
        ON(C1)
    with pytest.raises(ValueError, match="predicate on argument 1 c2 has type can, expected surface"):
        ON(C1, C2)
    with pytest.raises(ValueError, match="predicate on argument 0"):
        GroundAtom(ON, (C, S1))  # a Variable in a ground atom
    with pytest.raises(PddlNameError):
        Predicate("On", (CAN,))


def test_lifted_atom_ground():
    assert ON(C, S).ground({C: C1, S: S2}) == ON(C1, S2)
    with pytest.raises(ValueError, match=r"no object for \?s"):
        ON(C, S).ground({C: C1})


def test_operator_validation():
    with pytest.raises(ValueError, match=r"operator bad: \(on \?c \?s\) in add_effects uses \?s, not a parameter"):
        LiftedOperator("bad", (C,), set(), {ON(C, S)}, set())
    with pytest.raises(ValueError, match="both add_effects and delete_effects"):
        LiftedOperator("bad", (C, S), set(), {ON(C, S)}, {ON(C, S)})
    with pytest.raises(ValueError, match="two parameters of operator bad named .c."):
        LiftedOperator("bad", (C, Variable("c", CAN)), set(), set(), set())
    with pytest.raises(ValueError, match="predicate holding, not declared"):
        Domain("d", (GRIPPER, CAN, SURFACE), (ON, EMPTY), (PICK,))
    with pytest.raises(ValueError, match="two types, predicates, operators or constants named 'can'"):
        Domain("d", (GRIPPER, CAN, SURFACE), (HOLDING, ON, EMPTY, Predicate("can", ())), (PICK,))


def test_ground_checks_types_and_distinctness():
    step = MOVE.ground((G1, C1, S1, S2))
    assert step.name == "move" and step.pddl() == "(move g1 c1 s1 s2)"
    assert step.preconditions == {EMPTY(G1), ON(C1, S1)} and step.negative_preconditions == {ON(C1, S2)}
    assert step.add_effects == {ON(C1, S2)} and step.delete_effects == {ON(C1, S1)}
    with pytest.raises(ValueError, match=r"\?from and \?to must be different objects, both are s1"):
        MOVE.ground((G1, C1, S1, S1))
    with pytest.raises(ValueError, match=r"parameter \?c - can cannot take"):
        MOVE.ground((G1, S1, S1, S2))
    with pytest.raises(ValueError, match="takes 4 objects, got 3"):
        MOVE.ground((G1, C1, S1))
    loose = LiftedOperator("move", MOVE.parameters, MOVE.preconditions, MOVE.add_effects, MOVE.delete_effects,
                           distinct_parameters=False)
    assert loose.ground((G1, C1, S1, S1)).objects == (G1, C1, S1, S1) and "(= " not in loose.pddl()
    # without two same-type parameters the flag means nothing: normalised, so equal operators compare equal
    assert LiftedOperator("pick", PICK.parameters, PICK.preconditions, PICK.add_effects, PICK.delete_effects,
                          distinct_parameters=False) == PICK


def test_applicable_and_apply_follow_strips_semantics():
    state = PROBLEM.init
    move = MOVE.ground((G1, C2, S1, S2))
    assert move.applicable(state)
    state = move.apply(state)
    assert state == {EMPTY(G1), ON(C1, S1), ON(C2, S2)}
    assert not move.applicable(state)
    with pytest.raises(ValueError, match=r"\(move g1 c2 s1 s2\) is not applicable: \(on c2 s1\) is missing"):
        move.apply(state)
    assert not MOVE.ground((G1, C1, S1, S2)).applicable(state | {ON(C1, S2)})  # negative precondition
    pick = PICK.ground((G1, C1, S1))
    state = pick.apply(state)
    assert PROBLEM.goal <= state and HOLDING(G1, C1) in state and EMPTY(G1) not in state
    # delete then add: an atom both deleted and added stays true
    self_move = LiftedOperator("self", (C, FROM, TO), set(), {ON(C, TO)}, {ON(C, FROM)}, distinct_parameters=False)
    assert ON(C1, S1) in self_move.ground((C1, S1, S1)).apply(frozenset({ON(C1, S1)}))


def test_all_ground_operators_are_legal_and_ordered():
    steps = DOMAIN.all_ground_operators(PROBLEM.objects)
    # move: 1 gripper x 2 cans x 2 ordered pairs of distinct surfaces; pick: 1 x 2 x 2
    assert [s.pddl() for s in steps] == [
        "(move g1 c1 s1 s2)", "(move g1 c1 s2 s1)", "(move g1 c2 s1 s2)", "(move g1 c2 s2 s1)",
        "(pick g1 c1 s1)", "(pick g1 c1 s2)", "(pick g1 c2 s1)", "(pick g1 c2 s2)"]
    assert steps == DOMAIN.all_ground_operators(reversed(PROBLEM.objects))


def test_differently_ordered_inputs_give_equal_domains_and_identical_pddl():
    rng = random.Random(0)
    for _ in range(5):
        types, preds = [GRIPPER, CAN, SURFACE], [HOLDING, ON, EMPTY]
        rng.shuffle(types)
        rng.shuffle(preds)
        pre = [ON(C, FROM), EMPTY(G)]
        rng.shuffle(pre)
        move = LiftedOperator("move", (G, C, FROM, TO), frozenset(pre), {ON(C, TO)}, {ON(C, FROM)},
                              negative_preconditions={ON(C, TO)})
        ops = [PICK, move]
        rng.shuffle(ops)
        domain = Domain("cans", tuple(types), tuple(preds), tuple(ops))
        objects = list(PROBLEM.objects)
        rng.shuffle(objects)
        problem = Problem("two-cans", domain, tuple(objects), PROBLEM.init, PROBLEM.goal)
        assert domain == DOMAIN and hash(domain) == hash(DOMAIN) and problem == PROBLEM
        assert domain.to_pddl() == DOMAIN_PDDL and problem.to_pddl() == PROBLEM_PDDL


def test_lookups_by_name():
    assert DOMAIN.predicate_named("on") is ON and DOMAIN.operator_named("pick") == PICK
    assert DOMAIN.type_named("can") == CAN and PROBLEM.object_named("s2") == S2
    with pytest.raises(KeyError, match="domain cans has no operator 'place'"):
        DOMAIN.operator_named("place")
    assert PROBLEM.objects_of(SURFACE) == (S1, S2) and PROBLEM.objects_of("can") == (C1, C2)


def test_type_hierarchy_constants_and_problem_validation():
    thing, cup = Type("thing"), Type("cup", "thing")
    mug = Type("mug", "cup")
    on_top = Predicate("on-top", (thing, SURFACE))
    table = Object("table", SURFACE)
    x = Variable("x", thing)
    put = LiftedOperator("put", (x,), set(), {on_top(x, table)}, set())
    domain = Domain("h", (thing, cup, mug, SURFACE), (on_top,), (put,), (table,))
    assert is_subtype(mug, thing, domain.type_by_name) and not is_subtype(thing, mug, domain.type_by_name)
    assert not is_subtype(SURFACE, thing) and is_subtype(cup, thing)
    m1, c1 = Object("m1", mug), Object("c1", cup)
    problem = Problem("p", domain, (m1, c1), {on_top(m1, table)}, set())
    assert problem.objects_of(thing) == (c1, m1) and problem.objects_of(SURFACE) == (table,)
    assert problem.all_objects == (c1, m1, table)
    assert [s.pddl() for s in domain.all_ground_operators(problem.objects)] == ["(put c1)", "(put m1)"]
    assert "    mug - cup\n" in domain.to_pddl() and " (:constants\n    table - surface\n )" in domain.to_pddl()
    with pytest.raises(ValueError, match="type orphan has an undeclared or cyclic parent"):
        Domain("h", (Type("orphan", "nowhere"),), (), ())
    with pytest.raises(ValueError, match="uses object table, not a domain constant"):
        Domain("h", (thing, SURFACE), (on_top,), (put,))
    with pytest.raises(ValueError, match="uses unknown object s9"):
        Problem("p", domain, (m1,), {on_top(m1, Object("s9", SURFACE))}, set())
    with pytest.raises(ValueError, match="two objects or constants named 'table'"):
        Problem("p", domain, (table,), set(), set())


# a base and cans: driving to one can takes every other can out of reach (a solver repair)
BASE = Type("base")
NEAR, FAR = Predicate("base_can_1", (BASE, CAN)), Predicate("base_can_0", (BASE, CAN))
B, B1 = Variable("b", BASE), Object("b1", BASE)
DRIVE = LiftedOperator("drive", (B, C), {FAR(B, C)}, {NEAR(B, C)}, {FAR(B, C)}, resets=(Reset(NEAR, FAR, B, 0),))


def test_a_reset_prints_a_universal_conditional_effect_and_needs_its_requirements():
    assert DRIVE.pddl().endswith("(forall (?other0 - can) (when (and (base_can_1 ?b ?other0) (not (= ?other0 ?c))) "
                                 "(and (not (base_can_1 ?b ?other0)) (base_can_0 ?b ?other0))))))")
    domain = Domain("reach", (BASE, CAN), (NEAR, FAR), (DRIVE,))
    assert ":conditional-effects" in domain.requirements and ":equality" in domain.requirements
    assert ":conditional-effects" not in DOMAIN.requirements
    assert DRIVE != LiftedOperator("drive", (B, C), {FAR(B, C)}, {NEAR(B, C)}, {FAR(B, C)})


def test_a_reset_applies_to_every_other_object_in_the_relation_only():
    c3 = Object("c3", CAN)
    state = frozenset({NEAR(B1, C1), NEAR(B1, c3), FAR(B1, C2)})
    after = DRIVE.ground((B1, C2)).apply(state)
    assert after == {NEAR(B1, C2), FAR(B1, C1), FAR(B1, c3)}
    # a can out of reach stays out of reach; the target is never reset
    assert DRIVE.ground((B1, C1)).apply(frozenset({FAR(B1, C1), FAR(B1, C2)})) == {NEAR(B1, C1), FAR(B1, C2)}


def test_a_bad_reset_is_refused():
    with pytest.raises(ValueError, match="same types"):
        Reset(NEAR, HOLDING, B, 0)
    with pytest.raises(ValueError, match="cannot be argument 1"):
        Reset(NEAR, FAR, B, 1)
    with pytest.raises(ValueError, match="not a parameter"):
        LiftedOperator("drive", (C,), set(), set(), set(), resets=(Reset(NEAR, FAR, B, 0),))


def test_a_reset_spares_what_a_gripper_of_the_action_holds():
    # a held can moves with the base: driving keeps it in reach
    held = Predicate("holding_gripper_can", (GRIPPER, CAN))
    drive = LiftedOperator("drive", (B, C, G), {FAR(B, C)}, {NEAR(B, C)}, {FAR(B, C)},
                           resets=(Reset(NEAR, FAR, B, 0, ((held, G),)),))
    assert "(not (holding_gripper_can ?g ?other0))" in drive.pddl()
    state = frozenset({NEAR(B1, C1), held(G1, C1), FAR(B1, C2)})
    assert NEAR(B1, C1) in drive.ground((B1, C2, G1)).apply(state)
    assert FAR(B1, C1) in drive.ground((B1, C2, G1)).apply(state - {held(G1, C1)})
    with pytest.raises(ValueError, match="must relate a parameter to the reset object"):
        Reset(NEAR, FAR, B, 0, ((ON, G),))
