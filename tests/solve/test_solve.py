"""Solving unseen, larger packing tasks with a model learned from one-can demos (real FD, Pinocchio, OMPL)."""
import json
import os
import signal
import subprocess
import time

import numpy as np
import pytest

from lamp_pddl.cli.main import main
from lamp_pddl.domains import get_domain
from lamp_pddl.learn.model import load_model
from lamp_pddl.provenance import code_digest
from lamp_pddl.registry import create_backend
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.goals import transcribe
from lamp_pddl.solve.progress import SolveProgress
from lamp_pddl.solve.run import solve_task

PACKING = get_domain("packing")


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    from lamp_pddl.demos import DemoConfig, generate_dataset

    root = tmp_path_factory.mktemp("solve")
    generate_dataset(DemoConfig("packing", 40, seed=0, jobs=2), root / "demos", quiet=True)
    assert main(["learn", str(root / "demos"), "-o", str(root / "model"), "--quiet"]) == 0
    return root / "model"


def test_region_goal_is_the_box_relation_plus_letting_go(model_dir):
    model = load_model(model_dir)
    task = PACKING.test_task(2, 0)
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    goal = transcribe(view, task, b.forward_kinematics(np.array(task.initial.joints)), np.random.default_rng(0))
    box = [a for a in goal if a[0].startswith("box_can_")]
    assert sorted(args for _, args in box) == [("box1", "can1"), ("box1", "can2")]
    assert ("gripper_can_0", ("gripper", "can1")) in goal and ("gripper_can_0", ("gripper", "can2")) in goal


def test_two_cans_solved_and_the_written_trajectory_passes_the_validator(model_dir, tmp_path):
    task = PACKING.test_task(2, 1)
    task_file = task.save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", str(model_dir), str(task_file), "-o", str(out), "--timeout", "120"]) == 0
    result = json.loads((out / "result.json").read_text())
    assert result["status"] == "solved" and result["n_objects"] == 2
    assert result["plan_length"] == len((out / "plan.txt").read_text().splitlines()) >= 8
    times = result["times"]
    assert set(times) == {"abstraction", "task_planning", "refinement", "validation", "total"}
    assert 0 < times["validation"] < times["total"]
    assert times["total"] >= times["abstraction"] + times["task_planning"] + times["refinement"] + times["validation"]
    assert result["code"] == code_digest()
    assert result["planner"] == {"topk": "oneshot", "engine": "fast-downward", "k": 20, "fd_search": "lama-first-typed"}
    assert result["reach_first"] == 1.0  # a learned model's default (packing has no placement relations)
    assert (out / "problem.pddl").read_text().startswith("(define (problem")
    # an independent check of the files, through the CLI
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0


def test_a_goal_the_model_cannot_say_is_an_unsolvable_result_with_its_reason(tmp_path):
    from hand_models import askew_arch

    # the Jenga expert model has no place for an arch's cross block turned 45 degrees: it cannot
    # say where it goes (tests/solve/test_goals.py); the solve says so in result.json, as for any task
    task_file = askew_arch().save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:jenga", str(task_file), "-o", str(out), "--quiet"]) == 1
    result = json.loads((out / "result.json").read_text())
    assert result["status"] == "unsolvable" and result["n_objects"] == 3 and result["plan_length"] == 0
    assert result["detail"].startswith("goal not expressible in the model") and "cannot say" in result["detail"]
    times = result["times"]  # the same keys as any solve's; no planning or refinement was done
    assert times["task_planning"] == times["refinement"] == 0 and 0 < times["abstraction"] <= times["total"]
    assert (out / "plan.txt").read_text() == "" and not (out / "problem.pddl").exists()


def test_the_process_check_sees_a_marked_orphan_and_not_others(marked_processes):
    unmarked = {k: v for k, v in os.environ.items() if k != "LAMP_TEST_MARK"}
    other = subprocess.Popen(["sleep", "30"], env=unmarked)  # another job's process
    # the shell exits at once: its sleep is an orphan, as a planner left by a killed parent
    pid = int(subprocess.run(["sh", "-c", "sleep 30 > /dev/null 2>&1 & echo $!"], capture_output=True,
                             text=True, check=True).stdout)
    try:
        assert [p.split()[0] for p in marked_processes()] == [str(pid)]
    finally:
        os.kill(pid, signal.SIGKILL)
        other.kill()
        other.wait()


def test_five_cans_into_the_four_can_box_give_up_within_the_timeout(model_dir, tmp_path, marked_processes):
    task = PACKING.impossible_task(5)
    t0 = time.monotonic()
    progress = SolveProgress()
    r = solve_task(load_model(model_dir), task, tmp_path / "out", k=3, timeout=90, progress=progress)
    assert time.monotonic() - t0 < 90 + 15
    # what a progress display showed along the way is the solve's own account
    assert progress.phase == "done" and progress.result is r and progress.result.plans_tried == r.plans_tried
    assert progress.status().startswith("done; ")
    assert r.status in ("unsolvable", "refinement_failed")
    assert r.status != "solved" and not (tmp_path / "out" / "trajectory.npz").exists()
    assert marked_processes() == []


def test_a_first_plan_not_found_within_its_share_counts_as_none_and_repeats_are_skipped():
    # the planner's first plan is probed within a share of the time while a relaxation step
    # remains; a timeout there means "relax", not "give up" (a fake generator: no planner needed)
    from types import SimpleNamespace

    from lamp_pddl.solve.planners import PlannerTimeout
    from lamp_pddl.solve.solver import Solver, _after, _seen

    closed = []

    class Slow:
        name = "slow"

        def plans(self, domain, problem, k, timeout):
            try:
                raise PlannerTimeout(f"no plan within {timeout:.0f} s")
                yield  # a generator, like every plan generator
            finally:
                closed.append(timeout)

    times = {"task_planning": 0.0}
    assert Solver(None, Slow())._first_plan(None, None, 7.0, times) == (None, "no plan within 7 s") and closed == [7.0]
    step = lambda name: SimpleNamespace(pddl=lambda: f"({name})")  # noqa: E731
    first = [step("a"), step("b")]
    again, other = [step("a"), step("b")], [step("c")]
    asked = []

    def later(plans):
        def start():
            asked.append(len(asked))
            return iter(plans)
        return start

    stream = _after(first, later([again, other, again]))
    assert next(stream) is first and asked == []  # the generator starts only when needed
    assert list(stream) == [other, again] and asked == [0]
    assert list(_after(None, later([again, other]))) == [again, other]
    # a plan with the steps of one refined already (from the same state) is not refined again
    tried = set()
    assert not _seen(tried, first) and _seen(tried, again) and not _seen(tried, other) and _seen(tried, other)


def test_a_late_model_as_learned_is_relaxed_keeping_its_resets_and_a_late_relaxed_one_loses_them(model_dir):
    # demos with one can calibrate "room for another can" for one can: a model as learned that
    # has no plan in time is relaxed (planning it again without the learner's resets does not
    # help); a relaxed one gets that cheaper simplification first. A fake generator that never
    # finds a plan in time shows what each level was given
    from lamp_pddl.solve.planners import PlannerTimeout
    from lamp_pddl.solve.solver import SolveConfig, Solver

    asked = []

    class NeverInTime:
        name = "never"

        def plans(self, domain, problem, k, timeout):
            asked.append((timeout, any(a.predicate.name.startswith("free_") for op in domain.operators
                                       for a in op.preconditions), any(op.resets for op in domain.operators)))
            raise PlannerTimeout(f"no plan within {timeout:.0f} s")
            yield

    result = Solver(load_model(model_dir), NeverInTime(), config=SolveConfig(timeout=60)).solve(PACKING.test_task(2, 1))
    assert result.status == "timeout" and len(asked) >= 3
    (t0, free0, resets0), (t1, free1, resets1), (t2, free2, resets2) = asked[:3]
    assert free0 and resets0 and t0 == pytest.approx(0.25 * 60, abs=0.5)  # as learned: a quarter
    assert not free1 and resets1  # then relaxed, its resets kept
    assert t1 == pytest.approx(0.25 * 60, abs=0.5)  # a quarter of what is left (the fake takes no time)
    # late there too: the same level again without the learner's resets, before relaxing on
    assert not free2 and not resets2 and t2 == pytest.approx(t1, abs=1.0) and result.learned_resets_dropped


def test_a_replan_the_learned_resets_keep_from_coming_in_time_goes_on_without_them(tmp_path):
    # a fake generator standing in for a search the learner's resets leave without guidance:
    # it finds nothing in time while an operator has a reset the solve did not observe itself
    from types import SimpleNamespace

    from hand_models import REACH_EXPERT, cafe_two_cans
    from lamp_pddl.solve.planners import PlannerTimeout
    from lamp_pddl.solve.repair import resets_for, with_resets
    from lamp_pddl.solve.solver import SolveConfig, SolveResult, Solver, _Context

    _, _, _, domain, problem = cafe_two_cans(tmp_path, REACH_EXPERT)
    learned = with_resets(domain, {"drive": resets_for(domain, "drive", (("base_can_1", 0, 0),))})
    asked = []

    class StallsOnLearnedResets:
        name = "stalls"

        def plans(self, d, p, k, timeout):
            asked.append((k, round(timeout), any(op.resets for op in d.operators)))
            if any(op.resets for op in d.operators):
                raise PlannerTimeout(f"no plan within {timeout:.0f} s")
            yield [SimpleNamespace(pddl=lambda: "(drive base1 can1)")]

    solver = Solver(None, StallsOnLearnedResets(), config=SolveConfig(replan_k=3, replan_share=0.1))
    ctx = _Context(None, learned, problem, None, time.monotonic() + 100, None, learned_resets=True)
    result = SolveResult("unsolvable", 2)
    assert solver._replans(ctx, ctx.domain, problem, result) is None
    assert result.learned_resets_dropped and result.to_json()["learned_resets_dropped"]
    assert not any(op.resets for op in ctx.domain.operators)  # the learned ones are out
    assert asked == [(1, 10, True)]  # the first plan within a tenth of the 100 s left
    assert [[s.pddl() for s in plan] for plan in solver._replans(ctx, ctx.domain, problem, result)] == \
        [["(drive base1 can1)"]]
    assert asked[1] == (3, 100, False)  # then the whole time, as without learned resets
    # a reset the solve observed itself stays in when the learned ones go
    result2 = SolveResult("unsolvable", 2, repairs={"drive": learned.operator_named("drive").resets})
    ctx2 = _Context(None, learned, problem, None, time.monotonic() + 100, None, learned_resets=True)
    assert solver._replans(ctx2, learned, problem, result2) is None
    assert ctx2.domain.operator_named("drive").resets == learned.operator_named("drive").resets
    with pytest.raises(PlannerTimeout):  # and with nothing left to leave out, a timeout is one
        list(solver._replans(ctx2, ctx2.domain, problem, result2))


def test_a_refined_plan_whose_end_misses_the_goal_is_replanned_from_there(model_dir):
    # a stand-in refiner that "refines" every plan without moving anything: the can stays out
    # of the box, so the end's abstraction misses the goal and the solver replans from it
    import dataclasses

    from hand_models import packing_scene
    from lamp_pddl.solve.motions import Segment
    from lamp_pddl.solve.refine import RefineStats
    from lamp_pddl.solve.solver import SolveConfig, SolveResult, Solver, _Context

    backend, view, task, domain, problem, _ = packing_scene(load_model(model_dir), 1)
    links = backend.forward_kinematics(np.array(task.initial.joints))

    class StaysPut:
        divergence = blocked = observed = None

        def __init__(self):
            self.stats = RefineStats()

        def refine(self, plan, start, deadline=None, stall=None, end_check=None):
            return [Segment([start], [links]) for _ in plan]

    asked = []

    class EmptyPlans:
        name = "empty"

        def plans(self, d, p, k, timeout):
            asked.append(p.init)
            yield []

    solver = Solver(None, EmptyPlans(), config=SolveConfig(max_replans=1))
    refiner = StaysPut()
    ctx = _Context(view, domain, problem, refiner, time.monotonic() + 60, backend)
    result = SolveResult("unsolvable", 1)
    assert not problem.goal <= problem.init
    assert solver._refine(ctx, [], task.initial, [], [], 0, result) is None
    assert result.replans == 1 and asked == [problem.init]  # replanned once, from where it ended
    assert refiner.stats.failures == {"goal false in the refined final state": 2}
    # an end that does meet the goal is the solution
    met = dataclasses.replace(problem, goal=frozenset(sorted(problem.init, key=lambda a: a.pddl())[:2]))
    done = solver._refine(dataclasses.replace(ctx, problem=met), [], task.initial, [], [], 0, result)
    assert done == ([], []) and result.replans == 1


def test_the_fast_downward_search_is_chosen_by_name_and_an_unknown_one_is_refused(capsys):
    from lamp_pddl.solve.run import make_planner

    assert make_planner("oneshot", "fast-downward", "lama-first").search == "lama-first"
    assert make_planner().search == "lama-first-typed"
    with pytest.raises(SystemExit):
        main(["solve", "m", "t.yaml", "-o", "o", "--fd-search", "astar"])
    assert "lama-first-typed" in capsys.readouterr().err


def test_a_plugged_in_planner_that_runs_an_engine_is_given_it_and_one_that_does_not_is_not(monkeypatch):
    from lamp_pddl.solve.planners import PLANNERS
    from lamp_pddl.solve.run import make_planner

    class WithEngine:
        runs_an_engine = True

        def __init__(self, engine, search):
            self.engine, self.search = engine, search

    class OwnPlanner:
        def __init__(self):
            self.made = True

    monkeypatch.setitem(PLANNERS._specs, "test-with-engine", WithEngine)
    monkeypatch.setitem(PLANNERS._specs, "test-own", OwnPlanner)
    p = make_planner("test-with-engine", "enhsp", "lama-first")
    assert (p.engine, p.search) == ("enhsp", "lama-first")
    assert make_planner("test-own", "enhsp").made
    assert make_planner("agenda").inner.search == "lama-first-typed"  # agenda passes them on


def test_a_replan_whose_first_step_no_sample_realises_is_planned_again_without_it(model_dir, monkeypatch):
    # after a divergence the replans from there began with the same unrealisable step (a Cafe
    # drive), each spending the step's whole sample budget: the second replan leaves it out
    from hand_models import packing_scene
    from lamp_pddl.solve.blocked import blocked_name
    from lamp_pddl.solve.motions import Segment
    from lamp_pddl.solve.refine import RefineStats
    from lamp_pddl.solve.solver import SolveConfig, SolveResult, Solver, _Context

    backend, view, task, domain, problem, _ = packing_scene(load_model(model_dir), 1)
    links = backend.forward_kinematics(np.array(task.initial.joints))

    def ground(op):
        return op.ground([next(o for o in problem.all_objects if o.type == v.type) for v in op.parameters],
                         domain.types)

    dead, fine = ground(domain.operators[0]), ground(domain.operators[1])
    assert dead.operator.name != fine.operator.name

    class FailsOnDead:
        blocked = observed = None

        def __init__(self):
            self.stats, self.calls = RefineStats(), []

        def refine(self, plan, start, deadline=None, stall=None, end_check=None):
            self.calls.append([s.operator.name for s in plan])
            self.divergence, self.first_failed = None, False
            if len(self.calls) == 1:  # the first plan diverges at once: replan from the start
                self.divergence = (0, [], start)
                return None
            if plan[0].operator.name == dead.operator.name:
                self.first_failed = True
                return None
            return [Segment([start], [links]) for _ in plan]

    asked = []

    class Plans:
        name = "stand-in"

        def plans(self, d, p, k, timeout):
            blocked = {a.predicate.name for a in p.init if a.predicate.name.startswith("blocked_")}
            asked.append(blocked)
            if blocked_name(dead.operator.name) not in blocked:
                yield [dead, fine]
                yield [dead]
            yield [fine]

    # the stand-in plans are not valid plans of the model: refined as they come
    monkeypatch.setattr("lamp_pddl.solve.replan.reduce_plan", lambda plan, init, goal: list(plan))
    refiner = FailsOnDead()
    solver = Solver(None, Plans(), config=SolveConfig(max_replans=1))
    met = type(problem)(problem.name, problem.domain, problem.objects, problem.init,
                        frozenset(sorted(problem.init, key=lambda a: a.pddl())[:1]))
    ctx = _Context(view, domain, met, refiner, time.monotonic() + 60, backend)
    result = SolveResult("unsolvable", 1)
    done = solver._refine(ctx, [fine], task.initial, [], [], 0, result)
    assert done is not None and [s.operator.name for s in done[0]] == [fine.operator.name]
    # refined: the diverging plan, the plan with the dead first step, then the replan without it
    assert refiner.calls == [[fine.operator.name], [dead.operator.name, fine.operator.name], [fine.operator.name]]
    assert asked == [set(), {blocked_name(dead.operator.name)}]


def test_a_solve_of_k_plans_does_not_ask_the_generator_again_after_its_kth(model_dir, monkeypatch):
    # the reach-first attempt solves with k=1: after its one plan failed to refine, the solver
    # ends instead of running the planner again for a plan list whose first is the one it tried
    from lamp_pddl.solve.run import make_planner
    from lamp_pddl.solve.solver import SolveConfig, Solver

    class Counting:
        name = "counting"

        def __init__(self):
            self.inner, self.asked = make_planner(), []

        def plans(self, domain, problem, k, timeout):
            self.asked.append(k)
            yield from self.inner.plans(domain, problem, k, timeout)

    monkeypatch.setattr(Solver, "_refine", lambda self, ctx, plan, start, *rest: None)  # no plan refines
    asked, tried = {}, {}
    for k in (1, 3):
        planner = Counting()
        r = Solver(load_model(model_dir), planner, config=SolveConfig(k=k, timeout=60)).solve(PACKING.test_task(2, 1))
        assert r.status == "refinement_failed"
        asked[k], tried[k] = planner.asked, r.plans_tried
    # first-plan probes (k=1) until one found a plan, the same for both; the generator of k plans
    # only when more than one is to be tried
    probes = asked[1]
    assert probes == [1] * len(probes) and asked[3] == probes + [3]
    assert tried[1] == 1 and 1 < tried[3] <= 3
