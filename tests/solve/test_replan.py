"""lamp_pddl.solve.replan: what counts as task planning time."""
import pytest

from lamp_pddl.solve import replan
from lamp_pddl.solve.planners import PlannerTimeout
from lamp_pddl.solve.replan import timed_plans


@pytest.fixture
def clock(monkeypatch):
    """A clock that moves only when a test says so."""
    now = [0.0]
    monkeypatch.setattr(replan.time, "monotonic", lambda: now[0])
    return now


def _plans(clock, n, cost):
    for k in range(n):
        clock[0] += cost  # the search for plan k
        yield [k]


def test_only_the_time_plans_take_to_come_is_task_planning(clock):
    times = {"task_planning": 0.0}
    got = []
    for plan in timed_plans(_plans(clock, 3, 1.0), times):
        got.append(plan)
        clock[0] += 10.0  # refining it
    assert got == [[0], [1], [2]] and times["task_planning"] == 3.0 and clock[0] == 33.0


def test_a_loop_left_early_does_not_count_what_its_body_did(clock):
    # the solver leaves its plan loop after a repair; its refinement is not planning time
    times = {"task_planning": 0.5}
    for _plan in timed_plans(_plans(clock, 3, 2.0), times):
        clock[0] += 100.0
        break
    assert times["task_planning"] == 2.5


def test_a_search_that_times_out_is_counted_up_to_its_raise(clock):
    def late():
        yield from _plans(clock, 1, 1.0)
        clock[0] += 4.0
        raise PlannerTimeout("no plan within 4 s")

    times = {"task_planning": 0.0}
    with pytest.raises(PlannerTimeout):
        for _plan in timed_plans(late(), times):
            clock[0] += 7.0
    assert times["task_planning"] == 5.0


def test_a_first_plan_probe_counts_its_search_whether_it_finds_one_or_times_out(clock):
    from lamp_pddl.solve.solver import Solver

    class Probe:
        name = "probe"

        def __init__(self, found):
            self.found = found

        def plans(self, domain, problem, k, timeout):
            clock[0] += 3.0
            if not self.found:
                raise PlannerTimeout(f"no plan within {timeout:.0f} s")
            yield ["step"]
            clock[0] += 50.0  # a second plan, never asked for

    times = {"task_planning": 1.0}
    assert Solver(None, Probe(True))._first_plan(None, None, 5.0, times) == (["step"], None)
    assert times["task_planning"] == 4.0
    assert Solver(None, Probe(False))._first_plan(None, None, 5.0, times) == (None, "no plan within 5 s")
    assert times["task_planning"] == 7.0
