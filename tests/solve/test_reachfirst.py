"""The reach-first relaxation: which relations say where the robot stands, and the model without them."""
import pytest

from lamp_pddl.domains import get_domain
from lamp_pddl.expert import load_any_model
from lamp_pddl.registry import create_backend
from lamp_pddl.solve.reachfirst import default_share, placement_predicates, solve_reach_first, without_predicates
from lamp_pddl.solve.results import SolveResult


def _scene_and_grippers(domain: str, task: str):
    t = get_domain(domain).test_tasks()[task]()
    b = create_backend()
    b.load(t.scene)
    return t, set(b.grippers)


def test_the_base_to_anything_and_the_hand_to_the_scenery_are_placement_relations():
    task, grippers = _scene_and_grippers("cafe", "cafe2_s2_l0")
    model = load_any_model("expert:cafe")
    drop = placement_predicates(model, task.scene, grippers)
    assert {"base_can_1", "base_table_1", "base_counter_1", "free_base_table_1"} <= drop
    # the hand's approach and grasp poses, and the arm's pose relative to the base, stay
    assert not {p for p in drop if p.startswith(("gripper_can", "base_gripper", "table_can", "counter_can"))}
    relaxed = without_predicates(model, drop)
    assert 0 < len(relaxed.actions) < len(model.actions)  # the drives change nothing else: they go
    for a in relaxed.actions:
        atoms = a.preconditions + a.add_effects + a.delete_effects
        assert not {p for p, _ in atoms} & drop and not {r[0] for r in a.resets} & drop
        assert {v for _, args in atoms for v in args} | {r[2] for r in a.resets} == {v for v, _ in a.parameters}


def test_a_fixed_arm_domain_has_no_placement_relations():
    task, grippers = _scene_and_grippers("packing", "pack2_layout0")
    assert placement_predicates(load_any_model("expert:packing"), task.scene, grippers) == set()


def test_the_whole_model_gets_the_rest_of_the_time_and_both_attempts_count():
    task, grippers = _scene_and_grippers("cafe", "cafe2_s2_l0")
    model = load_any_model("expert:cafe")
    calls = []

    def solve(m, limit, **config):
        calls.append((len(m.actions), limit, config))
        status = "timeout" if len(calls) == 1 else "solved"
        return SolveResult(status, 2, plans_tried=1, samples=5, replans=1,
                           times={"abstraction": 0.1, "task_planning": 1.0, "refinement": 2.0, "total": 3.1})

    r = solve_reach_first(solve, model, task, grippers, 100.0, 0.4)
    relaxed = without_predicates(model, placement_predicates(model, task.scene, grippers))
    # the relaxed model gets the solve's own top-k plans, each given up at a quarter of its time
    # without progress
    assert calls[0] == (len(relaxed.actions), 40.0, {"max_plan_share": 0.25})
    assert calls[1][0] == len(model.actions) and 99.0 < calls[1][1] <= 100.0 and calls[1][2] == {}
    assert (r.status, r.plans_tried, r.samples, r.replans, r.relaxed) == ("solved", 2, 10, 2, ())
    assert r.times["task_planning"] == pytest.approx(2.0) and "reach-first attempt: timeout" in r.detail


def test_a_relaxed_attempt_that_used_the_time_ends_the_solve_without_the_whole_model():
    task, grippers = _scene_and_grippers("cafe", "cafe2_s2_l0")
    model = load_any_model("expert:cafe")
    calls = []

    def solve(m, limit, **config):
        calls.append(limit)
        return SolveResult("timeout", 2, plans_tried=1, samples=5, times={"total": 3.0}, detail="no plan refined")

    r = solve_reach_first(solve, model, task, grippers, 0.5, 1.0)  # less than a second: nothing left after it
    assert calls == [0.5]
    assert (r.status, r.plans_tried, r.samples) == ("timeout", 1, 5)
    assert r.detail.startswith("reach-first attempt: timeout after 3.0 s; the whole model not tried")
    assert r.detail.endswith("; no plan refined")


def test_a_relaxed_solve_names_the_relations_it_left_out():
    task, grippers = _scene_and_grippers("cafe", "cafe2_s2_l0")
    model = load_any_model("expert:cafe")
    r = solve_reach_first(lambda m, limit, **config: SolveResult("solved", 2), model, task, grippers, 100.0, 0.4)
    assert set(r.relaxed) == placement_predicates(model, task.scene, grippers)


def test_reach_first_solves_a_cafe_task_with_real_motion_and_the_trajectory_validates(tmp_path, capsys):
    # every base motion of this solve comes from the refiner's whole-body reach: the relaxed
    # expert model has no drive left
    import json

    from lamp_pddl.cli.main import main

    task = get_domain("cafe").test_tasks()["cafe2_s2_l0"]()
    task.save(tmp_path / "task.yaml")
    assert main(["solve", "expert:cafe", str(tmp_path / "task.yaml"), "-o", str(tmp_path / "out"), "--timeout", "60",
                 "--reach-first", "0.5", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["status"] == "solved" and "base_table_1" in r["relaxed_predicates"]
    assert r["validation"]["valid"] is True
    plan = (tmp_path / "out" / "plan.txt").read_text()
    assert "drive" not in plan
    assert main(["validate", str(tmp_path / "task.yaml"), str(tmp_path / "out" / "trajectory.npz")]) == 0
    assert main(["solve", "expert:cafe", str(tmp_path / "task.yaml"), "-o", str(tmp_path / "bad"),
                 "--reach-first", "1.5"]) == 2
    assert "--reach-first: must be a share of the timeout in [0, 1], got 1.5" in capsys.readouterr().err


def test_it_is_on_for_a_learned_model_and_off_for_a_hand_written_one():
    from dataclasses import replace

    expert = load_any_model("expert:cafe")
    assert default_share(expert) == 0.0
    assert default_share(replace(expert, config={"seed": 0})) == 1.0  # a learner's config names no expert
