"""Jenga domain: structures, training tasks, test tasks and scripted demonstrations are sound."""
import time

import numpy as np
import pytest

from lamp_pddl.backend import IKConfig
from lamp_pddl.dataset import Dataset
from lamp_pddl.demos import DemoConfig, generate_dataset
from lamp_pddl.domains import get_domain
from lamp_pddl.domains.jenga import (FAR_PARK_X_MIN, PARK_NOISE, PARK_X_MAX, PIECES, REACH, STAGING, SUPPLY_COLUMNS,
                                     SUPPLY_ROWS, TABLE_H, TABLE_SIZE, TABLE_X, TRAIN_SUPPLY, palm_grasp, park,
                                     structures as st)
from lamp_pddl.geometry import Pose
from lamp_pddl.registry import create_backend
from lamp_pddl.scene import WorldState
from lamp_pddl.support import check_support
from lamp_pddl.shapes import Marker
from lamp_pddl.task import Task, goal_satisfied, physical_objects
from lamp_pddl.validate import validate_trajectory

DOMAIN = get_domain("jenga")


@pytest.fixture(scope="module")
def backend():
    return create_backend("pinocchio")


def blocks(task: Task, state: WorldState | None = None) -> dict[str, Pose]:
    """The blocks' poses (the goal marker left out)."""
    state = state or task.initial
    return {m.name: state.poses[m.name] for m in physical_objects(task.scene)}


def goal_state(task: Task) -> WorldState:
    slots = [p for _, p in task.goal.world_slots()]
    names = list(blocks(task))
    assert len(slots) == len(names)
    return WorldState({**task.initial.poses, **dict(zip(names, slots))}, task.initial.joints, {"gripper": None})


def assert_sound(backend, task: Task, state: WorldState) -> None:
    backend.load(task.scene)
    assert not backend.in_collision(state), backend.colliding_pairs(state)
    fixed = [(f.spec, f.pose) for f in task.scene.fixed]
    for name, pose in state.poses.items():
        rest = fixed + [(task.scene.body(n), p) for n, p in state.poses.items() if n != name]
        verdict = check_support(task.scene.body(name), pose, rest)
        assert verdict.supported, f"{task.name}: {verdict.reason}"


def on_table(task: Task, state: WorldState) -> bool:
    spec = task.scene.movable[0]
    pts = np.concatenate([p.transform_points(spec.shape.surface_points(0.05)) for p in blocks(task, state).values()])
    return (np.all(np.abs(pts[:, 0] - TABLE_X) <= TABLE_SIZE[0] / 2 + 1e-9)
            and np.all(np.abs(pts[:, 1]) <= TABLE_SIZE[1] / 2 + 1e-9) and np.all(pts[:, 2] >= TABLE_H - 1e-6))


def test_registered_with_robots():
    assert DOMAIN.name == "jenga" and DOMAIN.training_robot == DOMAIN.test_robot == "tiago"
    assert DOMAIN.training_scene() == DOMAIN.training_scene()


def test_structures_compose_from_primitives():
    tower = st.jenga_tower(Pose(), 4)
    assert len(tower) == 12
    for k in range(4):  # layers of three, crosswise, one block height apart
        layer = tower[3 * k:3 * k + 3]
        assert all(np.isclose(p.position[2], st.BH / 2 + k * st.BH) for p in layer)
        assert np.isclose(abs(layer[0].rotation()[0, 0]), 1.0 if k % 2 == 0 else 0.0, atol=1e-9)
    arch = st.arch(Pose())
    assert np.isclose(arch[2].position[2] - st.BH / 2, arch[0].position[2] + st.BL / 2)
    assert len(st.stacked_arches(Pose(), 3)) == 9 and len(st.wall(Pose(), 3)) == 6


@pytest.mark.parametrize("seed", range(30))
def test_training_tasks_share_the_scene_and_are_sound(seed, backend):
    task = DOMAIN.training_task(np.random.default_rng([0, seed]))
    assert task.scene == DOMAIN.training_scene() and task.scene.robot.model == "tiago"
    assert_sound(backend, task, task.initial)
    assert on_table(task, task.initial) and not goal_satisfied(task, task.initial)[0]
    slot = [s for _, s in task.goal.world_slots() if not any(p.is_close(s, 1e-9, 1e-9)
                                                             for p in blocks(task).values())]
    assert len(slot) == 1
    filled = {n for n, p in blocks(task).items()
              if any(p.is_close(s, 1e-9, 1e-9) for _, s in task.goal.world_slots())}
    done = task.initial.with_pose(sorted(set(blocks(task)) - filled)[0], slot[0])
    assert_sound(backend, task, done)
    assert on_table(task, done) and goal_satisfied(task, done)[0]


@pytest.mark.parametrize("seed", range(12))
def test_training_goal_marker_sits_at_the_first_slot(seed):
    task = DOMAIN.training_task(np.random.default_rng([0, seed]))
    spec = task.scene.body("goal1")
    assert spec.type == "loc" and isinstance(spec.shape, Marker) and "loc" in task.scene.types
    assert [m.name for m in task.scene.movable if isinstance(m.shape, Marker)] == ["goal1"]
    first = task.goal.world_slots()[0][1]
    assert task.initial.poses["goal1"].is_close(first, 1e-12, 1e-12)
    pre_placed = [n for n, p in blocks(task).items() if p.is_close(first, 1e-9, 1e-9)]
    assert len(pre_placed) == (1 if len(task.goal.slots) > 1 else 0)


def test_training_draws_every_piece():
    kinds = {DOMAIN.training_task(np.random.default_rng([0, i])).description.split(":")[0] for i in range(200)}
    assert kinds == set(PIECES)


def test_training_blocks_lie_all_over_the_supply():
    """Training picks come from every supply cell a test task uses (bar the one beside the
    staging spot): a learner that saw blocks in three fixed spots has no relation for a block
    anywhere else on the table, so no test block could be picked."""
    cells = np.array(TRAIN_SUPPLY)
    used = set()
    for i in range(300):
        task = DOMAIN.training_task(np.random.default_rng([0, i]))
        slots = [s for _, s in task.goal.world_slots()]
        for p in blocks(task).values():
            if any(p.is_close(s, 1e-9, 1e-9) for s in slots):
                continue
            d = np.abs(cells - np.array(p.position[:2]))
            k = int(np.argmin(d.sum(axis=1)))
            assert d[k, 0] <= 0.01 + 1e-12 and d[k, 1] <= 0.002 + 1e-12
            used.add(k)
    assert used == set(range(len(cells)))
    grid = {(x, y) for y in SUPPLY_ROWS for x in SUPPLY_COLUMNS}
    assert set(TRAIN_SUPPLY) <= grid and len(grid - set(TRAIN_SUPPLY)) == 1
    (x, y), = grid - set(TRAIN_SUPPLY)
    assert abs(x - STAGING[0]) < 1e-9 and abs(y - STAGING[1]) < 0.06


def test_parking_is_off_by_a_little_and_never_nearer_the_table():
    rng = np.random.default_rng(0)
    tool = Pose((1.1, -0.2, TABLE_H + 0.1))
    near = np.array([park(tool, 0.7, 1, rng) for _ in range(200)])
    far = np.array([park(tool, 0.7, -1, rng) for _ in range(200)])
    assert (near[:, 0] <= PARK_X_MAX + 1e-12).all() and (far[:, 0] >= FAR_PARK_X_MIN - 1e-12).all()
    assert np.abs(near[:, 1] + 0.2).max() <= PARK_NOISE[1] and np.abs(near[:, 2]).max() <= PARK_NOISE[2]
    assert (far[:, 2] <= np.pi).all() and (far[:, 2] >= np.pi - PARK_NOISE[2]).all()  # inside the yaw joint's limits
    assert near[:, 2].std() > PARK_NOISE[2] / 4  # a heading spread for the learner to see
    assert np.allclose(park(tool, 0.7, 1), [1.1 - 0.7, -0.2, 0.0]) and park(tool, 0.5, 1)[0] == PARK_X_MAX


def test_test_tasks(backend, tmp_path):
    tasks = DOMAIN.test_tasks()
    assert len(tasks) >= 12
    sizes = {name: len(physical_objects(build().scene)) for name, build in tasks.items()}
    assert max(sizes.values()) == 24 and min(sizes.values()) == 3
    assert {"jenga_tower_24", "stonehenge_18", "arch_3", "wall_6"} <= set(tasks)
    for name, build in tasks.items():
        task = build()
        assert task.name == name and task.scene.robot.model == "tiago" and task.domain == "jenga"
        assert_sound(backend, task, task.initial)
        assert_sound(backend, task, goal_state(task))
        assert on_table(task, task.initial) and on_table(task, goal_state(task))
        assert goal_satisfied(task, goal_state(task))[0] and not goal_satisfied(task, task.initial)[0]
        # Tiago starts at the origin, away from the table: it has to drive to reach anything
        base = np.array(task.initial.joints[:2])
        assert min(np.linalg.norm(np.array(p.position[:2]) - base) for p in blocks(task).values()) > 0.8
        assert task.initial.poses["goal1"].is_close(task.goal.world_slots()[0][1], 1e-12, 1e-12)
        assert Task.load(task.save(tmp_path / f"{name}.yaml")) == task


def test_tiago_can_reach_a_block(backend):
    """A palm-down hold 1 cm over a block's top face, base parked beside the table: the hand's
    geometry stays clear of the block (Tiago's URDF safety box around the hand would not)."""
    task = DOMAIN.training_task(np.random.default_rng([0, 0]))
    backend.load(task.scene)
    name, block = next((n, p) for n, p in sorted(blocks(task).items()) if p.position[1] < 0)
    tool = block @ palm_grasp(0.0, -np.arctan2(block.rotation()[1, 0], block.rotation()[0, 0]), 0.01)
    q = np.array(task.initial.joints)
    q[:3] = park(tool, REACH["down"], 1)
    backend.set_state(task.initial.with_joints(q))
    backend.inverse_kinematics("gripper", tool, q_seed=q, config=IKConfig(active_joints=tuple(backend.arm_joints)))


def _generate(root, n):
    t0 = time.perf_counter()
    summary = generate_dataset(DemoConfig("jenga", n, seed=0), root, quiet=True)
    seconds = time.perf_counter() - t0
    print(f"\njenga: {summary['demos']} demos in {seconds:.1f} s = {60 * summary['demos'] / seconds:.0f} demos/min "
          f"(1 job), {summary['successful']} successful")
    return summary


def test_demos_pass_the_validator(tmp_path):
    _generate(tmp_path / "ds", 6)
    ds = Dataset.open(tmp_path / "ds")
    backend = create_backend("pinocchio")
    outcomes = []
    for i, traj in ds:
        task = Task.load(ds.task_path(i))
        backend.load(task.scene)
        result = validate_trajectory(backend, traj, task=task if traj.success else None)
        assert result.valid, f"demo {i} ({task.description}): {result}"
        outcomes.append(traj.success)
        k = traj.bodies.index("goal1")  # the marker is recorded, never held, never moved
        assert np.all(traj.held != k) and np.all(traj.poses[:, k] == traj.poses[0, k])
    assert any(outcomes)


@pytest.mark.slow
def test_throughput_of_20_demos(tmp_path):
    summary = _generate(tmp_path / "ds", 20)
    assert summary["demos"] == 20
