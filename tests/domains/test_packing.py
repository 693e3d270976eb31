"""Packing domain: scenes, training tasks and test tasks are sound."""
import numpy as np
import pytest

from lamp_pddl.domains import get_domain
from lamp_pddl.errors import InputError
from lamp_pddl.registry import create_backend
from lamp_pddl.support import check_support
from lamp_pddl.task import Task, goal_satisfied

DOMAIN = get_domain("packing")


def _supported_and_free(task):
    b = create_backend("pinocchio")
    b.load(task.scene)
    b.set_state(task.initial)
    assert not b.in_collision(), b.colliding_pairs()
    others = [(f.spec, f.pose) for f in task.scene.fixed]
    for name, pose in task.initial.poses.items():
        rest = others + [(task.scene.body(n), p) for n, p in task.initial.poses.items() if n != name]
        assert check_support(task.scene.body(name), pose, rest).supported, name


def test_unknown_domain():
    with pytest.raises(InputError, match="unknown domain"):
        get_domain("kitchen")


@pytest.mark.parametrize("seed", range(5))
def test_training_tasks_are_collision_free_supported_and_not_yet_solved(seed):
    task = DOMAIN.training_task(np.random.default_rng(seed))
    _supported_and_free(task)
    assert not goal_satisfied(task, task.initial)[0]


def test_test_tasks_1_to_4_cans(tmp_path):
    tasks = DOMAIN.test_tasks()
    assert len(tasks) >= 13
    counts = sorted({len(build().scene.movable) for build in tasks.values()})
    assert counts == [1, 2, 3, 4]
    for name, build in tasks.items():
        task = build()
        assert task.scene.robot.model == "panda"
        _supported_and_free(task)
        assert Task.load(task.save(tmp_path / f"{name}.yaml")) == task


def test_every_goal_is_feasible():
    from lamp_pddl.domains.packing import goal_configuration

    b = create_backend("pinocchio")
    for build in DOMAIN.test_tasks().values():
        task = build()
        goal = goal_configuration(task)
        assert goal_satisfied(task, goal) == (True, [])
        b.load(task.scene)
        b.set_state(goal)
        assert not b.in_collision(), b.colliding_pairs()


def test_the_panda_can_reach_every_can_from_above():
    from lamp_pddl.backend import IKConfig
    from lamp_pddl.domains.base import top_down
    from lamp_pddl.geometry import Pose

    b = create_backend("pinocchio")
    for build in DOMAIN.test_tasks().values():
        task = build()
        b.load(task.scene)
        b.set_state(task.initial)
        for name, pose in task.initial.poses.items():
            above = Pose((pose.position[0], pose.position[1], pose.position[2] + 0.125), top_down(0.0))
            b.inverse_kinematics("gripper", above, config=IKConfig(collision_free=False))  # raises if not
