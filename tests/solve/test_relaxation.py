"""Predicate-abstraction relaxation: which preconditions go first, and that dropping them opens plans."""
from types import SimpleNamespace

from lamp_pddl.pddl.structs import Domain, LiftedOperator, Object, Predicate, Problem, Type, Variable
from lamp_pddl.solve.planners import OneshotPlanner
from lamp_pddl.solve.relaxation import relax, relaxation_order

G, C = Type("gripper"), Type("can")
NEAR = Predicate("gripper_can_1", (G, C))  # seen in few demos
HOLD = Predicate("gripper_can_2", (G, C))
FREE = Predicate("free_gripper_can_2", (G,))
g, c = Variable("g", G), Variable("c", C)
PICK = LiftedOperator("a1", (g, c), {NEAR(g, c), FREE(g)}, {HOLD(g, c)}, {FREE(g)})
DOMAIN = Domain("d", (G, C), (NEAR, HOLD, FREE), (PICK,))
G1, C1 = Object("gripper1", G), Object("can1", C)
PROBLEM = Problem("p", DOMAIN, (G1, C1), {FREE(G1)}, {HOLD(G1, C1)})  # NEAR never holds: no plan
MODEL = SimpleNamespace(relation_support=lambda: {"gripper_can_1": 0.2, "gripper_can_2": 0.9})


def test_free_relations_first_all_at_once_then_the_least_supported_relation():
    assert relaxation_order(MODEL, DOMAIN) == [("free_gripper_can_2",), ("gripper_can_1",)]
    more = Predicate("free_gripper_can_1", (G,))
    pick = LiftedOperator("a1", (g, c), {NEAR(g, c), FREE(g), more(g), HOLD(g, c)}, {HOLD(g, c)}, {FREE(g)})
    domain = Domain("d", (G, C), (NEAR, HOLD, FREE, more), (pick,))
    assert relaxation_order(MODEL, domain) == [("free_gripper_can_1", "free_gripper_can_2"), ("gripper_can_1",),
                                               ("gripper_can_2",)]


def test_dropping_the_first_predicate_makes_the_problem_solvable():
    assert list(OneshotPlanner().plans(DOMAIN, PROBLEM, 1, 30)) == []
    relaxed = relax(DOMAIN, {"gripper_can_1"})
    plans = list(OneshotPlanner().plans(relaxed, Problem("p", relaxed, PROBLEM.objects, PROBLEM.init, PROBLEM.goal),
                                        1, 30))
    assert [[s.pddl() for s in p] for p in plans] == [["(a1 gripper1 can1)"]]
