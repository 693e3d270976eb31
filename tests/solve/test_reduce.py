"""Greedy elimination of the steps a task plan does not need (synthetic STRIPS, no planner)."""
from lamp_pddl.pddl.structs import Domain, LiftedOperator, Object, Predicate, Type, Variable
from lamp_pddl.solve.reduce import reduce_plan

PLACE, ROBOT = Type("place"), Type("robot")
AT = Predicate("robot-at", (ROBOT, PLACE))
SEEN = Predicate("seen", (PLACE,))
R, A, B = Variable("r", ROBOT), Variable("a", PLACE), Variable("b", PLACE)
DRIVE = LiftedOperator("drive", (R, A, B), {AT(R, A)}, {AT(R, B), SEEN(B)}, {AT(R, A)})
DOMAIN = Domain("rooms", (PLACE, ROBOT), (AT, SEEN), (DRIVE,))
ROB = Object("rob", ROBOT)
P = {n: Object(n, PLACE) for n in ("hall", "kitchen", "lab", "office")}


def drive(a: str, b: str):
    return DRIVE.ground((ROB, P[a], P[b]))


INIT = frozenset({AT(ROB, P["hall"])})


def test_a_detour_and_what_only_it_enabled_go():
    plan = [drive("hall", "kitchen"), drive("kitchen", "hall"), drive("hall", "lab")]
    assert reduce_plan(plan, INIT, frozenset({AT(ROB, P["lab"])})) == [drive("hall", "lab")]


def test_needed_steps_stay_and_the_plan_still_reaches_the_goal():
    plan = [drive("hall", "kitchen"), drive("kitchen", "lab"), drive("lab", "office")]
    goal = frozenset({SEEN(P["kitchen"]), AT(ROB, P["office"])})
    assert reduce_plan(plan, INIT, goal) == plan
    # seeing the lab is not asked for, but the drive through it is how the office is reached
    assert reduce_plan(plan, INIT, frozenset({AT(ROB, P["office"])})) == plan


def test_a_repeated_visit_is_dropped_but_the_order_kept():
    plan = [drive("hall", "kitchen"), drive("kitchen", "lab"), drive("lab", "kitchen"), drive("kitchen", "lab"),
            drive("lab", "office")]
    goal = frozenset({SEEN(P["lab"]), AT(ROB, P["office"])})
    out = reduce_plan(plan, INIT, goal)
    assert out == [drive("hall", "kitchen"), drive("kitchen", "lab"), drive("lab", "office")]
    state = INIT
    for step in out:
        state = step.apply(state)
    assert goal <= state
