"""The arm's reach from a mobile base (real Tiago kinematics): no reachable target is refused."""
import numpy as np
import pytest

from lamp_pddl.geometry import Pose
from lamp_pddl.solve.armreach import arm_reach
from lamp_pddl.solve.refine import Refiner

from hand_models import REACH_EXPERT, cafe_two_cans  # noqa: E402


@pytest.fixture(scope="module")
def tiago(tmp_path_factory):
    return cafe_two_cans(tmp_path_factory.mktemp("armreach"), REACH_EXPERT)


def _gripper_in_base(b, q):
    links = b.forward_kinematics(q, ["base", "gripper"])
    return np.asarray((links["base"].inverse() @ links["gripper"]).position)


def test_every_configuration_the_arm_takes_is_within_its_reach(tiago):
    b = tiago[0]
    reach = arm_reach(b, "gripper", "base")
    assert arm_reach(b, "gripper", "base") is reach  # computed once per robot
    lo, hi = b.joint_limits
    names = list(b.joint_names)
    arm = [names.index(n) for n in b.arm_joints]
    rng = np.random.default_rng(11)  # not the table's own samples
    q = np.array(b.get_state().joints, dtype=float)
    for _ in range(300):
        q[arm] = rng.uniform(lo[arm], hi[arm])
        assert reach.reaches(_gripper_in_base(b, q))
    assert reach.reaches(_gripper_in_base(b, np.array(b.get_state().joints)))


def test_targets_far_from_the_base_or_above_it_are_beyond_reach(tiago):
    reach = arm_reach(tiago[0], "gripper", "base")
    assert not reach.reaches(np.array([1.6, 0.0, 0.8]))  # across a Cafe table
    assert not reach.reaches(np.array([0.0, -1.4, 0.8]))
    assert not reach.reaches(np.array([0.3, 0.0, 3.0]))  # above every height it reaches
    assert reach.reaches(np.array([0.6, 0.0, 0.8]))


def test_an_arm_move_beyond_reach_fails_without_an_ik_search(tiago, monkeypatch):
    b, view, task = tiago[0], tiago[1], tiago[2]
    refiner = Refiner(b, view)
    b.set_state(task.initial)
    base = b.forward_kinematics(np.array(task.initial.joints), ["base"])["base"]
    calls = []
    real_ik = b.inverse_kinematics
    monkeypatch.setattr(b, "inverse_kinematics", lambda *a, **k: calls.append(a) or real_ik(*a, **k))
    far = base @ Pose((1.7, 0.0, 0.8))
    assert refiner._move(far) is None
    assert calls == [] and refiner.stats.failures == {"beyond the arm's reach from the base": 1}
    g = b.forward_kinematics(np.array(task.initial.joints), ["gripper"])["gripper"]
    near = Pose(tuple(np.asarray(g.position) + [0.0, 0.0, 0.05]), g.quaternion)
    refiner._move(near)  # within reach: IK is asked (whatever it answers)
    assert len(calls) == 1
