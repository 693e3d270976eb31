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


def _naive(plan, init, goal):
    """The elimination replayed from ``init`` on every try (what reduce_plan computes faster)."""
    plan = list(plan)
    i = 0
    while i < len(plan):
        state, kept = init, []
        for j, step in enumerate(plan):
            if j != i and step.applicable(state):
                state = step.apply(state, check=False)
                kept.append(step)
        if goal <= state:
            plan = kept
        else:
            i += 1
    return plan


def test_reusing_the_states_before_the_dropped_step_gives_the_replayed_result():
    import numpy as np

    rng = np.random.default_rng(0)
    names = sorted(P)
    # looking around changes nothing a later step needs: it goes alone, unlike a drive
    look = LiftedOperator("look", (R, A), {AT(R, A)}, {SEEN(A)}, set())
    for _ in range(200):
        here, plan = "hall", []
        for _ in range(int(rng.integers(1, 12))):
            if rng.random() < 0.3:
                plan.append(look.ground((ROB, P[here])))
                continue
            there = [n for n in names if n != here][int(rng.integers(len(names) - 1))]
            plan.append(drive(here, there))
            here = there
        seen = {SEEN(P[names[int(k)]]) for k in rng.integers(len(names), size=int(rng.integers(0, 3)))}
        state = INIT
        for step in plan:
            state = step.apply(state)
        goal = frozenset({AT(ROB, P[here])} | (seen & state))
        assert reduce_plan(plan, INIT, goal) == _naive(plan, INIT, goal)
