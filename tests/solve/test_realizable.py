"""Actions no robot motion can carry out are left out of planning (synthetic operators)."""
from types import SimpleNamespace

import numpy as np

from lamp_pddl.pddl.structs import Domain, LiftedOperator, Predicate, Type, Variable
from lamp_pddl.solve.realizable import drop_unrealizable, holding_relations, realizable

G, P = Type("gripper"), Type("plank")
NEAR = Predicate("gripper_plank_1", (G, P))
GRIP = Predicate("gripper_plank_2", (G, P))  # a holding region (grasp channel 1)
PAR = Predicate("plank_plank_2", (P, P))
APART = Predicate("plank_plank_0", (P, P))
FREE = Predicate("free_plank_plank_2", (P,))
g, a, b = Variable("g", G), Variable("a", P), Variable("b", P)


def _op(name, pre, add, dele=()):
    return LiftedOperator(name, (g, a, b), set(pre), set(add), set(dele))


# two resting planks "become parallel" (a settling plank): nothing the robot does
SETTLE = _op("settle", {APART(a, b), NEAR(g, a)}, {PAR(a, b)}, {APART(a, b), FREE(a)})
# the same relation reached while the gripper holds plank a: the refiner moves a
PLACE = _op("place", {APART(a, b), GRIP(g, a)}, {PAR(a, b)}, {APART(a, b)})
APPROACH = _op("approach", set(), {NEAR(g, a)})
DOMAIN = Domain("d", (G, P), (NEAR, GRIP, PAR, APART, FREE), (APPROACH, PLACE, SETTLE))


def test_an_action_is_realizable_through_a_robot_part_or_a_held_object():
    holding = {"gripper_plank_2"}
    assert realizable(APPROACH, {"gripper"}, holding)
    assert realizable(PLACE, {"gripper"}, holding)
    assert not realizable(SETTLE, {"gripper"}, holding)
    # without knowing gripper_plank_2 is a holding relation, the placement moves nothing either
    assert not realizable(PLACE, {"gripper"}, set())


def test_unrealizable_operators_are_dropped_and_named():
    domain, dropped = drop_unrealizable(DOMAIN, {"gripper"}, {"gripper_plank_2"})
    assert dropped == ("settle",)
    assert [op.name for op in domain.operators] == ["approach", "place"]
    assert domain.predicates == DOMAIN.predicates
    same, none = drop_unrealizable(domain, {"gripper"}, {"gripper_plank_2"})
    assert same is domain and none == ()


def test_holding_relations_are_the_grasp_channel_regions():
    region = lambda channel: SimpleNamespace(channel=channel, centroid=np.zeros(3))  # noqa: E731
    model = SimpleNamespace(regions={("gripper", "plank"): [region(0), region(1)], ("plank", "plank"): [region(-1)]})
    assert holding_relations(model) == {"gripper_plank_2"}
