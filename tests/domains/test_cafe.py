"""Cafe domain: scene, training and test tasks are sound; scripted demos pass the validator."""
import time
from itertools import combinations

import numpy as np
import pytest

from lamp_pddl.dataset import Dataset
from lamp_pddl.demos import DemoConfig, generate_dataset
from lamp_pddl.domains import get_domain
from lamp_pddl.domains.base import ScriptedDemo
from lamp_pddl.domains.cafe.route import route
from lamp_pddl.domains.cafe.tiago import CARRY_ARM, Grasp, TiagoScript, pick_poses
from lamp_pddl.errors import IKFailure
from lamp_pddl.registry import create_backend
from lamp_pddl.support import check_support
from lamp_pddl.task import RegionGoal, Task, goal_satisfied
from lamp_pddl.validate import validate_dataset

DOMAIN = get_domain("cafe")
GRASP = Grasp.for_cylinder(DOMAIN.training_scene().body("can1").shape, "side")


def _backend(task, state=None):
    b = create_backend("pinocchio")
    b.load(task.scene)
    b.set_state(state or task.initial)
    return b


def _free_and_supported(task, state):
    b = _backend(task, state)
    assert not b.in_collision(), b.colliding_pairs()
    others = [(f.spec, f.pose) for f in task.scene.fixed]
    for name, pose in state.poses.items():
        rest = others + [(task.scene.body(n), p) for n, p in state.poses.items() if n != name]
        assert check_support(task.scene.body(name), pose, rest).supported, name


def _supporting(task, pose):
    x, y, _ = pose.position
    for f in task.scene.fixed:
        if np.all(np.abs(np.array([x, y]) - f.pose.position[:2]) <= np.array(f.spec.shape.size[:2]) / 2):
            return f
    raise AssertionError(f"nothing under {pose}")


def test_training_scene_is_one_scene_with_one_can():
    scene = DOMAIN.training_scene()
    assert [m.name for m in scene.movable] == ["can1"] and scene.robot.model == "tiago"
    assert sorted(f.name for f in scene.fixed) == ["counter", "table1", "table2", "table3", "table4", "table5"]
    for seed in range(5):
        assert DOMAIN.training_task(np.random.default_rng(seed)).scene == scene


@pytest.mark.parametrize("seed", range(6))
def test_training_tasks_are_collision_free_supported_and_not_yet_solved(seed):
    task = DOMAIN.training_task(np.random.default_rng(seed))
    _free_and_supported(task, task.initial)
    (can, target), = task.goal.on
    assert isinstance(task.goal, RegionGoal) and can == "can1"
    assert _supporting(task, task.initial.poses[can]).name != target
    assert not goal_satisfied(task, task.initial)[0]


def test_test_tasks_2_to_24_cans_are_sound(tmp_path):
    tasks = DOMAIN.test_tasks()
    assert len(tasks) >= 12
    counts = sorted(len(build().scene.movable) for build in tasks.values())
    assert counts[0] == 2 and counts[-1] >= 20 and {8, 16, 18, 20} <= set(counts)
    for (n, k, s), (name, build) in zip(DOMAIN.LAYOUTS, tasks.items()):
        task = build()
        assert task.name == name and task.scene.robot.model == "tiago" and len(task.scene.movable) == n
        assert Task.load(task.save(tmp_path / f"{name}.yaml")) == task
        _free_and_supported(task, task.initial)
        assert not goal_satisfied(task, task.initial)[0]
        goal = DOMAIN.goal_state(n, k, s)
        _free_and_supported(task, goal)
        assert goal_satisfied(task, goal) == (True, []), name
        assert len({body for _, body in task.goal.on}) <= k
        for state in (task.initial, goal):  # room for the hand between neighbours
            for a, b in combinations(state.poses.values(), 2):
                assert np.linalg.norm(np.subtract(a.position, b.position)) >= 0.18, name


def test_test_task_sizes_are_checked():
    with pytest.raises(ValueError):
        DOMAIN.test_task(4, 1)
    with pytest.raises(ValueError):
        DOMAIN.test_task(100, 2)


def test_route_goes_around_footprints():
    box = (np.array([0.0, 0.0]), np.array([0.3, 0.5]))
    bounds = (np.array([-3.0, -3.0]), np.array([3.0, 3.0]))
    legs = route((-1.0, 0.1), (1.0, -0.1), [box], 0.25, bounds)
    assert len(legs) == 4 and np.allclose(legs[0], (-1.0, 0.1)) and np.allclose(legs[-1], (1.0, -0.1))
    for a, b in zip(legs[:-1], legs[1:]):  # no leg enters the grown footprint
        for t in np.linspace(0, 1, 101):
            p = a + t * (b - a)
            assert np.any(np.abs(p) >= box[1] + 0.25 - 1e-9)
    assert len(route((-1.0, 0.9), (1.0, 0.9), [box], 0.25, bounds)) == 2  # clear: one straight leg
    # a start parked inside the grown footprint may leave it directly
    assert len(route((0.0, 0.7), (0.0, 2.0), [box], 0.25, bounds)) == 2


def test_side_grasp_leaves_the_hand_clear_and_is_within_reach(object_in_hand):
    """The can at the grasp offset touches neither palm nor fingers, is graspable, and carries.

    (Needs a collision model of the hand's own links: the URDF's 0.2 m hand_safety_box would
    cover every point within the backend's 3 cm grasp reach of the tool point.)"""
    task = DOMAIN.training_task(np.random.default_rng(0))
    b = _backend(task)
    q = object_in_hand(b, "can1", GRASP, task.initial.joints)
    assert not b.in_collision(), b.colliding_pairs()
    b.grasp("gripper", "can1")
    carry = np.array(q)
    carry[3:] = CARRY_ARM["side"]
    assert not b.config_collides(carry)


def test_every_test_can_is_graspable_among_its_neighbours():
    """Initial and goal layouts: each can has a base placement with collision-free arm IK."""
    for n, k, s in DOMAIN.LAYOUTS:
        task = DOMAIN.test_task(n, k, s)
        for state in (task.initial, DOMAIN.goal_state(n, k, s)):
            b = _backend(task, state)
            script = TiagoScript(ScriptedDemo(b, np.random.default_rng(0)))
            for can, pose in state.poses.items():
                try:
                    script.plan_poses(_supporting(task, pose), np.array(pose.position[:2]),
                                      pick_poses(GRASP, pose.position))
                except IKFailure as exc:
                    pytest.fail(f"{task.name}: {can} cannot be grasped: {exc}")


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("cafe") / "ds"
    t0 = time.perf_counter()
    summary = generate_dataset(DemoConfig("cafe", 10, seed=0), root, quiet=True)
    rate = 60.0 * summary["demos"] / (time.perf_counter() - t0)
    return root, summary, rate


def test_every_demo_passes_the_validator(dataset):
    root, _, _ = dataset
    rows = validate_dataset(root)
    for r in rows:
        assert Task.load(Dataset.open(root).task_path(r["demo"])).scene == DOMAIN.training_scene()
        assert r["valid"], f"demo {r['demo']}: {r}"
    n = len(rows)
    assert n == 10


def test_some_demos_succeed(dataset):
    root, summary, rate = dataset
    print(f"\ncafe: {rate:.1f} demos/min (10 demos, 1 job), {summary['successful']}/{summary['demos']} successful")
    assert summary["successful"] >= 1 and summary["errors"] <= 2
