"""Plan generators on a small typed problem: distinct plans, real Fast Downward, K* and SymK, hard kills."""
import contextlib
import os
import random
import signal
import sys
import time

import pytest

from lamp_pddl.pddl.structs import Domain, LiftedOperator, Object, Predicate, Problem, Type, Variable
from lamp_pddl.solve.planners import (
    FAST_DOWNWARD_SEARCHES,
    PLANNERS,
    KStarPlanner,
    OneshotPlanner,
    PlannerTimeout,
    SymKPlanner,
    run_killable,
)

ROOM, BALL = Type("room"), Type("ball")
AT = Predicate("in-room", (BALL, ROOM))
B, FROM, TO = Variable("b", BALL), Variable("from", ROOM), Variable("to", ROOM)
MOVE = LiftedOperator("move", (B, FROM, TO), {AT(B, FROM)}, {AT(B, TO)}, {AT(B, FROM)})
DOMAIN = Domain("balls", (ROOM, BALL), (AT,), (MOVE,))
R1, R2, R3, B1, B2 = Object("r1", ROOM), Object("r2", ROOM), Object("r3", ROOM), Object("b1", BALL), Object("b2", BALL)
PROBLEM = Problem("two", DOMAIN, (R1, R2, R3, B1, B2), {AT(B1, R1), AT(B2, R1)}, {AT(B1, R2), AT(B2, R2)})


def _reaches(problem, plan) -> bool:
    """Is ``plan`` applicable step by step from ``problem``'s initial state, ending in its goal?"""
    state = problem.init
    for step in plan:
        if not step.applicable(state):
            return False
        state = step.apply(state)
    return problem.goal <= state


def _valid(plan) -> bool:
    return _reaches(PROBLEM, plan)


# One ball that can move only once (``fresh`` is used up): exactly one plan, or none without ``fresh``.
FRESH = Predicate("fresh", (BALL,))
MOVE_ONCE = LiftedOperator("move", (B, FROM, TO), {AT(B, FROM), FRESH(B)}, {AT(B, TO)}, {AT(B, FROM), FRESH(B)})
ONCE = Domain("once", (ROOM, BALL), (AT, FRESH), (MOVE_ONCE,))
ONE_PLAN = Problem("one", ONCE, (R1, R2, R3, B1), {AT(B1, R1), FRESH(B1)}, {AT(B1, R2)})
NO_PLAN = Problem("none", ONCE, (R1, R2, R3, B1), {AT(B1, R1)}, {AT(B1, R2)})

GENERATORS = pytest.mark.parametrize("planner", [OneshotPlanner(), KStarPlanner(), SymKPlanner()],
                                     ids=["oneshot", "kstar", "symk"])


def _puzzle(n: int = 5, seed: int = 0, moves: int = 400, swap_goal: bool = False):
    """A scrambled n*n sliding-tile puzzle: optimal search on the 24-puzzle takes far longer than a test.

    ``swap_goal``: tiles 1 and 2 trade places in the goal, an odd permutation that no sequence
    of slides reaches."""
    tile, pos = Type("tile"), Type("pos")
    at, blank, adj = Predicate("tile-at", (tile, pos)), Predicate("blank", (pos,)), Predicate("adj", (pos, pos))
    t, a, b = Variable("t", tile), Variable("from", pos), Variable("to", pos)
    slide = LiftedOperator("slide", (t, a, b), {at(t, a), blank(b), adj(a, b)}, {at(t, b), blank(a)},
                           {at(t, a), blank(b)})
    domain = Domain("puzzle", (tile, pos), (at, blank, adj), (slide,))
    cells = [(i, j) for i in range(n) for j in range(n)]
    cell = {c: Object(f"p{c[0]}_{c[1]}", pos) for c in cells}
    tiles = [Object(f"t{i}", tile) for i in range(1, n * n)]
    goal_layout = dict(zip(cells, tiles + [None]))
    layout, hole, rng = dict(goal_layout), cells[-1], random.Random(seed)
    for _ in range(moves):
        c = rng.choice([c for c in cells if abs(c[0] - hole[0]) + abs(c[1] - hole[1]) == 1])
        layout[hole], layout[c], hole = layout[c], None, c
    init = {adj(cell[c], cell[d]) for c in cells for d in cells if abs(c[0] - d[0]) + abs(c[1] - d[1]) == 1}
    init |= {at(x, cell[c]) for c, x in layout.items() if x} | {blank(cell[hole])}
    if swap_goal:
        goal_layout[cells[0]], goal_layout[cells[1]] = goal_layout[cells[1]], goal_layout[cells[0]]
    goal = {at(x, cell[c]) for c, x in goal_layout.items() if x}
    return domain, Problem("scrambled", domain, tuple(cell.values()) + tuple(tiles), init, goal)


@GENERATORS
def test_plans_are_valid_and_distinct(planner):
    plans = list(planner.plans(DOMAIN, PROBLEM, 4, 60))
    assert len(plans) == 4
    assert all(_valid(p) for p in plans)
    assert len({tuple(s.pddl() for s in p) for p in plans}) == 4


@pytest.mark.parametrize("planner", [KStarPlanner(), SymKPlanner(), SymKPlanner("fw")],
                         ids=["kstar", "symk", "symk-bd"])
def test_top_k_planners_return_the_optimal_plans_first(planner):
    plans = list(planner.plans(DOMAIN, PROBLEM, 3, 60))
    assert [len(p) for p in plans][0] == 2
    assert [len(p) for p in plans] == sorted(len(p) for p in plans)


@pytest.mark.parametrize("k", [1, 3])
def test_symk_returns_exactly_k_plans(k):
    plans = list(SymKPlanner().plans(DOMAIN, PROBLEM, k, 60))
    assert len(plans) == k and all(_valid(p) for p in plans)


@GENERATORS
def test_fewer_plans_than_k_then_none_without_error(planner):
    assert [[s.pddl() for s in p] for p in planner.plans(ONCE, ONE_PLAN, 4, 60)] == [["(move b1 r1 r2)"]]
    assert list(planner.plans(ONCE, NO_PLAN, 4, 60)) == []


def test_symk_default_forward_search_gives_the_same_plans_every_run():
    runs = [[[s.pddl() for s in p] for p in SymKPlanner().plans(DOMAIN, PROBLEM, 6, 60)] for _ in range(2)]
    assert runs[0] == runs[1]


def test_symk_timeout_raises_and_leaves_no_process(tmp_path, monkeypatch, marked_processes):
    monkeypatch.chdir(tmp_path)  # the Fast Downward driver would write output.sas here
    domain, problem = _puzzle()
    t0 = time.monotonic()
    with pytest.raises(PlannerTimeout):
        list(SymKPlanner().plans(domain, problem, 1, 2.0))
    assert time.monotonic() - t0 < 6
    assert marked_processes(within=2) == []
    assert list(tmp_path.iterdir()) == []


def test_registry_names_all_generators():
    assert {"kstar", "oneshot", "symk"} <= set(PLANNERS.names())
    assert isinstance(PLANNERS.get("symk")(), SymKPlanner)


def test_run_killable_kills_the_child_at_the_timeout():
    t0 = time.monotonic()
    code, _, _ = run_killable([sys.executable, "-c", "import time; time.sleep(30)"], 1.0)
    assert code is None and time.monotonic() - t0 < 5


@contextlib.contextmanager
def _interrupt_after(seconds: float):
    """Raise KeyboardInterrupt in this (the main) thread after ``seconds``, as Ctrl-C or the CLI's
    SIGTERM handler would while a planner runs."""
    def interrupt(_signum, _frame):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def test_an_interrupted_run_killable_kills_its_child_and_grandchild(marked_processes):
    script = "import subprocess, time; subprocess.Popen(['sleep', '60']); time.sleep(60)"
    with pytest.raises(KeyboardInterrupt), _interrupt_after(1.0):
        run_killable([sys.executable, "-c", script], 30)
    assert marked_processes(within=5) == []


def test_an_interrupted_fast_downward_search_leaves_no_process(marked_processes, tmp_path, monkeypatch):
    # a 24-puzzle with two tiles swapped: unsolvable (odd permutation), which neither grounding
    # nor the FF heuristic can tell, so the search would run until its 60 s limit
    monkeypatch.chdir(tmp_path)
    domain, problem = _puzzle(swap_goal=True)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt), _interrupt_after(3.0):
        list(OneshotPlanner().plans(domain, problem, 1, 60))
    assert time.monotonic() - t0 < 10
    assert marked_processes(within=5) == []


def test_oneshot_keeps_the_plans_found_when_a_later_search_runs_out_of_time(monkeypatch):
    calls = []
    real = OneshotPlanner._solve

    def solve_then_time_out(self, up_problem, timeout):
        calls.append(timeout)
        if len(calls) > 2:
            raise PlannerTimeout("fast-downward found no plan within 1 s")
        return real(self, up_problem, timeout)

    monkeypatch.setattr(OneshotPlanner, "_solve", solve_then_time_out)
    plans = list(OneshotPlanner().plans(DOMAIN, PROBLEM, 5, 60))
    assert len(plans) == 2 and plans[0] != plans[1]


def test_oneshot_times_out_when_the_first_search_does(monkeypatch):
    def time_out(self, up_problem, timeout):
        raise PlannerTimeout("fast-downward found no plan within 1 s")

    monkeypatch.setattr(OneshotPlanner, "_solve", time_out)
    with pytest.raises(PlannerTimeout):
        list(OneshotPlanner().plans(DOMAIN, PROBLEM, 5, 60))


@GENERATORS
def test_planning_writes_nothing_into_the_working_directory(planner, tmp_path, monkeypatch):
    # the Fast Downward driver writes output.sas into the cwd: two solves in one directory
    # would read each other's tasks (a plan naming actions the problem does not have)
    monkeypatch.chdir(tmp_path)
    assert len(list(planner.plans(DOMAIN, PROBLEM, 2, 60))) == 2
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def fast_downward_commands(monkeypatch):
    """Every command line the test starts (``subprocess.Popen`` still runs them), as strings."""
    import subprocess

    calls = []
    real = subprocess.Popen

    def spy(cmd, *args, **kwargs):
        calls.append(list(map(str, cmd)))
        return real(cmd, *args, **kwargs)

    monkeypatch.setattr(subprocess, "Popen", spy)
    return calls


def test_fast_downward_keeps_its_translator_output_next_to_its_plan_file(tmp_path, monkeypatch,
                                                                         fast_downward_commands):
    # the driver writes output.sas into the cwd (deleting it afterwards): two solves in one
    # directory raced on it and one read the other's task (a plan of actions it does not have)
    calls = fast_downward_commands
    monkeypatch.chdir(tmp_path)
    assert list(OneshotPlanner().plans(DOMAIN, PROBLEM, 1, 60))
    fd = [c for c in calls if any(a.endswith("fast-downward.py") for a in c)]
    assert fd
    for cmd in fd:
        sas, plan = cmd[cmd.index("--sas-file") + 1], cmd[cmd.index("--plan-file") + 1]
        assert os.path.dirname(sas) == os.path.dirname(plan) and not sas.startswith(str(tmp_path))


@pytest.mark.parametrize("search", sorted(FAST_DOWNWARD_SEARCHES))
def test_each_fast_downward_search_runs_as_named_and_finds_a_valid_plan(search, fast_downward_commands):
    calls = fast_downward_commands
    domain, problem = _puzzle(n=3, moves=60)
    plan = next(iter(OneshotPlanner(search=search).plans(domain, problem, 1, 60)))
    state = problem.init
    for step in plan:
        assert step.applicable(state)
        state = step.apply(state)
    assert problem.goal <= state
    cmd = next(c for c in calls if any(a.endswith("fast-downward.py") for a in c))
    if FAST_DOWNWARD_SEARCHES[search] is None:
        assert cmd[cmd.index("--alias") + 1] == search and "--search" not in cmd
    else:
        assert "--alias" not in cmd and "type_based([hff,g()])" in cmd[cmd.index("--search") + 1]


def test_an_unknown_fast_downward_search_is_refused_with_the_names():
    with pytest.raises(ValueError, match="lama-first-typed"):
        OneshotPlanner(search="lama")
