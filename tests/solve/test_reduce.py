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


ITEM = Type("item")
ON, HELD = Predicate("on", (ITEM, PLACE)), Predicate("held", (ROBOT, ITEM))
NEAR, FAR, EMPTY = Predicate("near", (ROBOT, ITEM)), Predicate("far", (ROBOT, ITEM)), Predicate("empty", (ROBOT,))


def _fetch_domain():
    """Fetch-and-carry with a reset: a drive takes the robot away from every item (near -> far),
    as stepping back from one item does, so a goal atom may come from a step or from a reset."""
    from lamp_pddl.pddl.structs import Reset

    i, p = Variable("i", ITEM), Variable("p", PLACE)
    drive = LiftedOperator("drive", (R, A, B), {AT(R, A)}, {AT(R, B)}, {AT(R, A)},
                           resets=(Reset(NEAR, FAR, R, 0),))
    approach = LiftedOperator("approach", (R, i, p), {AT(R, p), ON(i, p), FAR(R, i)}, {NEAR(R, i)}, {FAR(R, i)})
    pick = LiftedOperator("pick", (R, i, p), {NEAR(R, i), ON(i, p), EMPTY(R)}, {HELD(R, i)}, {ON(i, p), EMPTY(R)})
    place = LiftedOperator("place", (R, i, p), {HELD(R, i), AT(R, p)}, {ON(i, p), EMPTY(R)}, {HELD(R, i)})
    leave = LiftedOperator("leave", (R, i), {NEAR(R, i)}, {FAR(R, i)}, {NEAR(R, i)})
    return drive, approach, pick, place, leave


def test_the_shortcuts_give_the_replayed_result_on_long_plans_with_resets():
    # random walks of 10-60 steps over every ground step; the goal is a random part of the end
    # state, far atoms (which the drive's reset adds too) included
    import itertools

    import numpy as np

    rng = np.random.default_rng(1)
    items = [Object(f"item{k}", ITEM) for k in range(3)]
    places = [P[n] for n in sorted(P)]
    drive, approach, pick, place, leave = _fetch_domain()
    steps = ([drive.ground((ROB, a, b)) for a, b in itertools.permutations(places, 2)]
             + [op.ground((ROB, i, p)) for op in (approach, pick, place) for i in items for p in places]
             + [leave.ground((ROB, i)) for i in items])
    init = frozenset({AT(ROB, places[0]), EMPTY(ROB)} | {ON(i, places[k % 4]) for k, i in enumerate(items)}
                     | {FAR(ROB, i) for i in items})
    dropped = 0
    for _ in range(150):
        state, plan = init, []
        for _ in range(int(rng.integers(10, 60))):
            options = [s for s in steps if s.applicable(state)]
            step = options[int(rng.integers(len(options)))]
            plan.append(step)
            state = step.apply(state)
        atoms = sorted(state, key=str)
        goal = frozenset(atoms[k] for k in rng.choice(len(atoms), size=int(rng.integers(1, 5)), replace=False))
        fast = reduce_plan(plan, init, goal)
        assert fast == _naive(plan, init, goal) == reduce_plan(plan, init, goal, shortcuts=False)
        dropped += len(plan) - len(fast)
    assert dropped > 1000  # random walks are mostly detours: the tries that succeed are exercised


def test_a_goal_atom_a_later_reset_adds_does_not_need_the_step_that_added_it():
    # stepping back from the item is not needed: the drive after it takes the robot away anyway
    drive, approach, pick, place, leave = _fetch_domain()
    item = Object("item0", ITEM)
    hall, kitchen = P["hall"], P["kitchen"]
    init = frozenset({AT(ROB, hall), EMPTY(ROB), ON(item, hall), FAR(ROB, item)})
    plan = [approach.ground((ROB, item, hall)), pick.ground((ROB, item, hall)), leave.ground((ROB, item)),
            drive.ground((ROB, hall, kitchen)), place.ground((ROB, item, kitchen))]
    goal = frozenset({ON(item, kitchen), FAR(ROB, item)})
    assert reduce_plan(plan, init, goal) == _naive(plan, init, goal) == plan[:2] + plan[3:]
