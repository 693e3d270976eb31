"""Plan generators on a small typed problem: distinct plans, real Fast Downward and K*, hard kills."""
import sys
import time

import pytest

from lamp_pddl.pddl.structs import Domain, LiftedOperator, Object, Predicate, Problem, Type, Variable
from lamp_pddl.solve.planners import PLANNERS, KStarPlanner, OneshotPlanner, run_killable

ROOM, BALL = Type("room"), Type("ball")
AT = Predicate("in-room", (BALL, ROOM))
B, FROM, TO = Variable("b", BALL), Variable("from", ROOM), Variable("to", ROOM)
MOVE = LiftedOperator("move", (B, FROM, TO), {AT(B, FROM)}, {AT(B, TO)}, {AT(B, FROM)})
DOMAIN = Domain("balls", (ROOM, BALL), (AT,), (MOVE,))
R1, R2, R3, B1, B2 = Object("r1", ROOM), Object("r2", ROOM), Object("r3", ROOM), Object("b1", BALL), Object("b2", BALL)
PROBLEM = Problem("two", DOMAIN, (R1, R2, R3, B1, B2), {AT(B1, R1), AT(B2, R1)}, {AT(B1, R2), AT(B2, R2)})


def _valid(plan) -> bool:
    state = PROBLEM.init
    for step in plan:
        if not step.applicable(state):
            return False
        state = step.apply(state)
    return PROBLEM.goal <= state


@pytest.mark.parametrize("planner", [OneshotPlanner(), KStarPlanner()], ids=["oneshot", "kstar"])
def test_plans_are_valid_and_distinct(planner):
    plans = list(planner.plans(DOMAIN, PROBLEM, 4, 60))
    assert len(plans) == 4
    assert all(_valid(p) for p in plans)
    assert len({tuple(s.pddl() for s in p) for p in plans}) == 4


def test_kstar_returns_the_optimal_plans_first():
    plans = list(KStarPlanner().plans(DOMAIN, PROBLEM, 3, 60))
    assert [len(p) for p in plans][0] == 2


def test_registry_names_both_generators():
    assert {"kstar", "oneshot"} <= set(PLANNERS.names())


def test_run_killable_kills_the_child_at_the_timeout():
    t0 = time.monotonic()
    code, _, _ = run_killable([sys.executable, "-c", "import time; time.sleep(30)"], 1.0)
    assert code is None and time.monotonic() - t0 < 5
