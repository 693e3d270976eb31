"""Keva domain: structures, training tasks, test tasks and scripted demonstrations are sound."""
import time

import numpy as np
import pytest

from lamp_pddl.dataset import Dataset
from lamp_pddl.demos import DemoConfig, generate_dataset
from lamp_pddl.domains import get_domain
from lamp_pddl.domains.keva import PIECES, structures as st
from lamp_pddl.geometry import Pose
from lamp_pddl.registry import create_backend
from lamp_pddl.scene import WorldState
from lamp_pddl.support import check_support
from lamp_pddl.shapes import Marker
from lamp_pddl.task import Task, goal_satisfied, physical_objects
from lamp_pddl.validate import validate_trajectory

DOMAIN = get_domain("keva")


@pytest.fixture(scope="module")
def backend():
    return create_backend("pinocchio")


def planks(task: Task, state: WorldState | None = None) -> dict[str, Pose]:
    """The planks' poses (the goal marker left out)."""
    state = state or task.initial
    return {m.name: state.poses[m.name] for m in physical_objects(task.scene)}


def goal_state(task: Task) -> WorldState:
    """Every plank at its slot (slot i for plank i); the marker stays."""
    slots = [p for _, p in task.goal.world_slots()]
    names = list(planks(task))
    assert len(slots) == len(names)
    return WorldState({**task.initial.poses, **dict(zip(names, slots))}, task.initial.joints, {"gripper": None})


def assert_sound(backend, task: Task, state: WorldState) -> None:
    """Collision-free (resting contacts allowed) and every plank statically supported."""
    backend.load(task.scene)
    assert not backend.in_collision(state), backend.colliding_pairs(state)
    fixed = [(f.spec, f.pose) for f in task.scene.fixed]
    for name, pose in state.poses.items():
        rest = fixed + [(task.scene.body(n), p) for n, p in state.poses.items() if n != name]
        verdict = check_support(task.scene.body(name), pose, rest)
        assert verdict.supported, f"{task.name}: {verdict.reason}"


def test_registered_with_robots():
    assert DOMAIN.name == "keva" and DOMAIN.training_robot == "free_gripper" and DOMAIN.test_robot == "panda"
    assert DOMAIN.training_scene() == DOMAIN.training_scene()


def test_structures_compose_from_primitives():
    f = st.frame(0.3, -0.1, yaw=0.4)
    assert len(st.pi(f)) == 3 and len(st.stacked_pi(f, 3)) == 9 and len(st.pi_tower(f)) == 9
    # a stacked pi is the same pi, raised by one pi height per level
    lower, upper = st.stacked_pi(f, 2)[:3], st.stacked_pi(f, 2)[3:]
    for a, b in zip(lower, upper):
        assert np.allclose(np.subtract(b.position, a.position), [0, 0, st.pi_height()])
        assert a.distance(b)[1] < 1e-9
    # the top pi of a pi tower stands on the two lower cross planks
    tower = st.pi_tower(Pose())
    assert np.isclose(tower[6].position[2] - st.L / 2, tower[2].position[2] + st.T / 2)
    assert all(np.isclose(p.position[2], st.T / 2) for p in st.flat_tower(f, 1))


@pytest.mark.parametrize("seed", range(40))
def test_training_tasks_share_the_scene_and_are_sound(seed, backend):
    task = DOMAIN.training_task(np.random.default_rng([0, seed]))
    assert task.scene == DOMAIN.training_scene() and task.scene.robot.model == "free_gripper"
    assert_sound(backend, task, task.initial)
    assert not goal_satisfied(task, task.initial)[0]
    # the structure with the moved plank added is sound too: move a free plank into the open slot
    filled = {n for n, p in planks(task).items()
              if any(p.is_close(s, 1e-9, 1e-9) for _, s in task.goal.world_slots())}
    slot = [s for _, s in task.goal.world_slots() if not any(p.is_close(s, 1e-9, 1e-9)
                                                             for p in planks(task).values())]
    assert len(slot) == 1
    free = sorted(set(planks(task)) - filled)[0]
    done = task.initial.with_pose(free, slot[0])
    assert_sound(backend, task, done)
    assert goal_satisfied(task, done)[0]


@pytest.mark.parametrize("seed", range(12))
def test_training_goal_marker_sits_at_the_first_slot(seed):
    """goal1 (type goal, a Marker) is at anchor @ slots[0]: the first pre-placed plank, or
    the moved plank's target when none is pre-placed."""
    task = DOMAIN.training_task(np.random.default_rng([0, seed]))
    spec = task.scene.body("goal1")
    assert spec.type == "loc" and isinstance(spec.shape, Marker) and "loc" in task.scene.types
    assert [m.name for m in task.scene.movable if isinstance(m.shape, Marker)] == ["goal1"]
    first = task.goal.world_slots()[0][1]
    assert task.initial.poses["goal1"].is_close(first, 1e-12, 1e-12)
    pre_placed = [n for n, p in planks(task).items() if p.is_close(first, 1e-9, 1e-9)]
    assert len(pre_placed) == (1 if len(task.goal.slots) > 1 else 0)


def test_training_draws_every_piece():
    kinds = {DOMAIN.training_task(np.random.default_rng([0, i])).description.split(":")[0] for i in range(200)}
    assert kinds == set(PIECES)


def test_test_tasks(backend, tmp_path):
    tasks = DOMAIN.test_tasks()
    assert len(tasks) >= 12
    sizes = {name: len(physical_objects(build().scene)) for name, build in tasks.items()}
    assert max(sizes.values()) == 30 and min(sizes.values()) == 3
    for name in ("pi_tower_9", "triple_pi_6", "triple_pi_9", "flat_tower_6", "flat_tower_24", "three_towers_24",
                 "flat_three_towers_12", "house_2d_6", "twin_stacked_pi_30", "stonehenge_18", "two_pi_6"):
        assert name in tasks
    for name, build in tasks.items():
        task = build()
        assert task.name == name and task.scene.robot.model == "panda" and task.domain == "keva"
        assert_sound(backend, task, task.initial)
        assert_sound(backend, task, goal_state(task))
        assert goal_satisfied(task, goal_state(task))[0] and not goal_satisfied(task, task.initial)[0]
        # the goal marker anchors the structure at its first slot
        assert task.initial.poses["goal1"].is_close(task.goal.anchor @ task.goal.slots[0][1], 1e-12, 1e-12)
        # the supply lies on the table, clear of the structure, within the Panda's reach
        for pose in planks(task).values():
            assert np.isclose(pose.position[2], st.T / 2) and np.linalg.norm(pose.position[:2]) < 0.75
        assert Task.load(task.save(tmp_path / f"{name}.yaml")) == task


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("keva") / "ds"
    t0 = time.perf_counter()
    summary = generate_dataset(DemoConfig("keva", 20, seed=0), root, quiet=True)
    seconds = time.perf_counter() - t0
    print(f"\nkeva: {summary['demos']} demos in {seconds:.1f} s = {60 * summary['demos'] / seconds:.0f} demos/min "
          f"(1 job), {summary['successful']} successful")
    return root


def test_demos_pass_the_validator(dataset, backend):
    ds = Dataset.open(dataset)
    outcomes = []
    for i, traj in ds:
        if i >= 6:
            break
        task = Task.load(ds.task_path(i))
        backend.load(task.scene)
        result = validate_trajectory(backend, traj, task=task if traj.success else None)
        assert result.valid, f"demo {i} ({task.description}): {result}"
        outcomes.append(traj.success)
    assert any(outcomes)
    assert sum(1 for _, t in ds if t.success) >= 5  # about half of 20 succeed


def test_demos_record_the_goal_marker_and_never_move_it(dataset):
    ds = Dataset.open(dataset)
    assert ds.manifest.scene == DOMAIN.training_scene()
    for i, traj in ds:
        task = Task.load(ds.task_path(i))
        k = traj.bodies.index("goal1")
        assert np.all(traj.held != k)
        assert np.array_equal(traj.poses[:, k], np.repeat(traj.poses[:1, k], traj.n_steps, axis=0))
        assert traj.state(0).poses["goal1"].is_close(task.initial.poses["goal1"], 1e-12, 1e-12)


def test_cli_dataset_records_the_marker_and_validates(tmp_path, capsys):
    """`lamp-pddl demos keva -n 4` then `lamp-pddl validate --dataset`: every demo valid."""
    from lamp_pddl.cli.main import main

    root = tmp_path / "ds"
    assert main(["demos", "keva", "-n", "4", "--seed", "0", "-o", str(root), "--quiet"]) == 0
    ds = Dataset.open(root)
    assert ds.manifest.scene == DOMAIN.training_scene() and "loc" in ds.manifest.scene.types
    assert all("goal1" in traj.bodies for _, traj in ds)
    capsys.readouterr()
    assert main(["validate", "--dataset", str(root)]) == 0
    assert "4 valid, 0 invalid of 4 demos" in capsys.readouterr().out
