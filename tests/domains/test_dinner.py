"""Dinner Table domain: scene, training and test tasks are sound; scripted demos pass the validator."""
import time
from itertools import combinations

import numpy as np
import pytest

from lamp_pddl.dataset import Dataset
from lamp_pddl.demos import DemoConfig, generate_dataset
from lamp_pddl.domains import get_domain
from lamp_pddl.domains.base import FailurePlan, ScriptedDemo, run_script
from lamp_pddl.domains.cafe.tiago import CARRY_ARM, Grasp, TiagoScript, pick_poses
from lamp_pddl.domains.dinner import GRASPS, marker_of
from lamp_pddl.errors import IKFailure
from lamp_pddl.registry import create_backend
from lamp_pddl.support import check_support
from lamp_pddl.shapes import Marker
from lamp_pddl.task import PoseGoal, Task, goal_satisfied, physical_objects
from lamp_pddl.validate import validate_dataset

DOMAIN = get_domain("dinner")


def _grasp(task, obj):
    spec = task.scene.body(obj)
    return Grasp.for_cylinder(spec.shape, GRASPS[spec.type])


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


def _objects(task, state):
    """Poses of the bowls and glasses (goal markers left out)."""
    return {m.name: state.poses[m.name] for m in physical_objects(task.scene)}


def _table(task, name):
    return next(f for f in task.scene.fixed if f.name == name)


def test_training_scene_is_one_scene_with_a_bowl_and_a_glass():
    scene = DOMAIN.training_scene()
    assert sorted((m.name, m.type) for m in physical_objects(scene)) == [("bowl1", "bowl"), ("glass1", "glass")]
    markers = sorted((m.name, m.type) for m in scene.movable if isinstance(m.shape, Marker))
    assert markers == [("goal_bowl1", "loc"), ("goal_glass1", "loc")] and "loc" in scene.types
    assert sorted(f.name for f in scene.fixed) == ["dining_table", "side_table"]
    assert scene.robot.model == "tiago"
    for seed in range(5):
        assert DOMAIN.training_task(np.random.default_rng(seed)).scene == scene


@pytest.mark.parametrize("seed", range(6))
def test_training_tasks_are_collision_free_supported_and_not_yet_solved(seed):
    task = DOMAIN.training_task(np.random.default_rng(seed))
    _free_and_supported(task, task.initial)
    assert isinstance(task.goal, PoseGoal) and len(task.goal.targets) == 1  # one object moves
    assert not goal_satisfied(task, task.initial)[0]
    goal = DOMAIN.goal_state(task)
    _free_and_supported(task, goal)
    assert goal_satisfied(task, goal) == (True, [])


@pytest.mark.parametrize("seed", range(6))
def test_training_markers_sit_at_the_target_and_at_the_unmoved_start(seed):
    task = DOMAIN.training_task(np.random.default_rng(seed))
    (moved, target), = task.goal.targets
    for obj in ("bowl1", "glass1"):
        expected = target if obj == moved else task.initial.poses[obj]
        assert task.initial.poses[marker_of(obj)].is_close(expected, 1e-12, 1e-12)


def test_both_kinds_are_moved_in_training():
    moved = {DOMAIN.training_task(np.random.default_rng(seed)).goal.targets[0][0] for seed in range(12)}
    assert moved == {"bowl1", "glass1"}


def test_test_tasks_up_to_8_objects_are_sound(tmp_path):
    tasks = DOMAIN.test_tasks()
    assert len(tasks) >= 12
    counts = sorted(len(physical_objects(build().scene)) for build in tasks.values())
    assert counts[0] == 1 and counts[-1] == 8
    for name, build in tasks.items():
        task = build()
        assert task.scene.robot.model == "tiago" and isinstance(task.goal, PoseGoal)
        assert sorted(o for o, _ in task.goal.targets) == sorted(m.name for m in physical_objects(task.scene))
        for obj, target in task.goal.targets:  # one marker per object, at its target
            assert task.initial.poses[marker_of(obj)].is_close(target, 1e-12, 1e-12)
        assert Task.load(task.save(tmp_path / f"{name}.yaml")) == task
        _free_and_supported(task, task.initial)
        assert not goal_satisfied(task, task.initial)[0]
        goal = DOMAIN.goal_state(task)
        _free_and_supported(task, goal)
        assert goal_satisfied(task, goal) == (True, []), name
        side, dining = _table(task, "side_table"), _table(task, "dining_table")
        for state, table in ((task.initial, side), (goal, dining)):
            for obj, pose in _objects(task, state).items():  # on the right table
                rest = [(f.spec, f.pose) for f in task.scene.fixed]
                assert check_support(task.scene.body(obj), pose, rest).supporters == (table.name,), name
            for (a, pa), (b, pb) in combinations(_objects(task, state).items(), 2):  # room for the hand
                gap = np.linalg.norm(np.subtract(pa.position[:2], pb.position[:2]))
                gap -= task.scene.body(a).shape.radius + task.scene.body(b).shape.radius
                assert gap >= 0.09, (name, a, b)


def test_test_task_sizes_are_checked():
    for nb, ng in ((5, 0), (0, 5), (0, 0), (-1, 2)):
        with pytest.raises(ValueError):
            DOMAIN.test_task(nb, ng)


@pytest.mark.parametrize("obj", ["bowl1", "glass1"])
def test_grasps_leave_the_hand_clear_and_are_within_reach(obj, object_in_hand):
    """The object at its grasp offset touches neither palm nor fingers, is graspable, and carries.

    (Needs a collision model of the hand's own links: the URDF's 0.2 m hand_safety_box would
    cover every point within the backend's 3 cm grasp reach of the tool point.)"""
    task = DOMAIN.training_task(np.random.default_rng(0))
    grasp = _grasp(task, obj)
    b = _backend(task)
    q = object_in_hand(b, obj, grasp, task.initial.joints)
    assert not b.in_collision(), b.colliding_pairs()
    b.grasp("gripper", obj)
    carry = np.array(q)
    carry[3:] = CARRY_ARM[grasp.kind]
    assert not b.config_collides(carry)


def test_every_test_object_is_graspable_among_its_neighbours():
    """Initial and goal layouts: each object has a base placement with collision-free arm IK."""
    for name, build in DOMAIN.test_tasks().items():
        task = build()
        for state, table in ((task.initial, "side_table"), (DOMAIN.goal_state(task), "dining_table")):
            b = _backend(task, state)
            script = TiagoScript(ScriptedDemo(b, np.random.default_rng(0)))
            for obj, pose in _objects(task, state).items():
                try:
                    script.plan_poses(_table(task, table), np.array(pose.position[:2]),
                                      pick_poses(_grasp(task, obj), pose.position))
                except IKFailure as exc:
                    pytest.fail(f"{name}: {obj} cannot be grasped: {exc}")


def _full_demo(index: int) -> np.ndarray:
    rng = np.random.default_rng([0, index])
    task = DOMAIN.training_task(rng)
    b = _backend(task)
    demo = ScriptedDemo(b, rng)
    segments = DOMAIN.demonstrate(demo, task)
    run_script(demo, segments, FailurePlan(None, len(segments)))
    return demo.recorder.trajectory(True).joints


def test_a_demo_does_not_depend_on_what_ran_before_it():
    """`lamp-pddl demos --jobs N` writes the same files for any N only if demo i depends on
    (seed, i) alone, not on the planning done earlier in the same worker process."""
    first = _full_demo(1)
    _full_demo(0)
    again = _full_demo(1)
    assert first.shape == again.shape and np.array_equal(first, again)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("dinner") / "ds"
    t0 = time.perf_counter()
    summary = generate_dataset(DemoConfig("dinner", 10, seed=0), root, quiet=True)
    rate = 60.0 * summary["demos"] / (time.perf_counter() - t0)
    return root, summary, rate


def test_every_demo_passes_the_validator(dataset):
    root, _, _ = dataset
    rows = validate_dataset(root)
    ds = Dataset.open(root)
    for r in rows:
        assert Task.load(ds.task_path(r["demo"])).scene == DOMAIN.training_scene()
        assert r["valid"], f"demo {r['demo']}: {r}"
        traj = ds.read_demo(r["demo"])
        for marker in ("goal_bowl1", "goal_glass1"):  # recorded, never held, never moved
            k = traj.bodies.index(marker)
            assert np.all(traj.held != k) and np.all(traj.poses[:, k] == traj.poses[0, k])
    n = len(rows)
    assert n == 10


def test_some_demos_succeed(dataset):
    root, summary, rate = dataset
    print(f"\ndinner: {rate:.1f} demos/min (10 demos, 1 job), {summary['successful']}/{summary['demos']} successful")
    assert summary["successful"] >= 1 and summary["errors"] <= 2
