"""IK reaches >= 95% of 200 random reachable poses within 1 mm / 0.01 rad (panda, tiago)."""
import numpy as np
import pytest

from lamp_pddl.backend import IKConfig
from lamp_pddl.errors import IKFailure
from lamp_pddl.geometry import Pose
from lamp_pddl.selfcheck import TOP_DOWN


def _reachable_targets(b, n, seed, fix_base):
    rng = np.random.default_rng(seed)
    lo, hi = b.joint_limits
    targets = []
    while len(targets) < n:
        q = rng.uniform(lo, hi)
        if fix_base:
            q[:3] = 0.0
        if not b.config_collides(q):
            targets.append(b.forward_kinematics(q, ["gripper"])["gripper"])
    return targets


@pytest.mark.parametrize("robot", ["panda", "tiago"])
def test_ik_success_rate_on_random_reachable_poses(make_backend, robot):
    b = make_backend(robot, wall=False)
    targets = _reachable_targets(b, 200, seed=11, fix_base=robot == "tiago")
    solved = 0
    for k, target in enumerate(targets):
        try:
            q = b.inverse_kinematics("gripper", target, config=IKConfig(collision_free=False, seed=k))
        except IKFailure:
            continue
        lo, hi = b.joint_limits
        assert np.all(q >= lo - 1e-12) and np.all(q <= hi + 1e-12), "IK left the joint limits"
        dp, da = b.forward_kinematics(q, ["gripper"])["gripper"].distance(target)
        assert dp <= 1e-3 and da <= 1e-2
        solved += 1
    assert solved >= 190, f"{robot}: {solved}/200"


def test_collision_free_ik_avoids_obstacles(make_backend):
    b = make_backend("panda")
    target = Pose((0.5, 0.25, 0.12), TOP_DOWN)
    q = b.inverse_kinematics("gripper", target)
    assert not b.config_collides(q)


def test_ik_unreachable_raises_with_best_effort(make_backend):
    b = make_backend("panda")
    with pytest.raises(IKFailure) as info:
        b.inverse_kinematics("gripper", Pose((3.0, 0.0, 0.5)), config=IKConfig(restarts=2))
    assert info.value.best is not None and info.value.error > 1.0


def test_active_joints_keep_tiago_base_fixed(make_backend):
    b = make_backend("tiago", wall=False)
    seed = b.inverse_kinematics("gripper", Pose((0.75, 0.1, 0.85), TOP_DOWN))
    moved = seed.copy()
    moved[4:] += np.random.default_rng(2).uniform(-0.2, 0.2, 7)  # arm only
    target = b.forward_kinematics(moved, ["gripper"])["gripper"]
    q = b.inverse_kinematics("gripper", target, q_seed=seed, config=IKConfig(active_joints=tuple(b.arm_joints),
                                                                             collision_free=False))
    np.testing.assert_array_equal(q[:3], seed[:3])
    assert b.forward_kinematics(q, ["gripper"])["gripper"].distance(target)[0] < 1e-3


def test_ik_is_reproducible(make_backend):
    b = make_backend("tiago", wall=False)
    target = Pose((0.8, 0.2, 0.8), TOP_DOWN)
    q1 = b.inverse_kinematics("gripper", target, config=IKConfig(seed=5))
    q2 = b.inverse_kinematics("gripper", target, config=IKConfig(seed=5))
    np.testing.assert_array_equal(q1, q2)


def test_tiago_yaw_limits_hold_whether_free_partial_or_frozen(make_backend):
    """The descent clips a planar base's (cos, sin) pair only where the yaw range allows it
    (``_descend``): a partial range still goes through the yaw, a frozen one keeps it exactly."""
    from lamp_pddl.backends.pinocchio.ik import solve_ik

    b = make_backend("tiago", wall=False)
    lo, hi = b.joint_limits
    cfg = IKConfig(collision_free=False, seed=3)
    target = Pose((0.0, 0.9, 0.85), TOP_DOWN)  # to the robot's left: a free base turns towards it
    free = solve_ik(b.robot, "gripper", target, None, cfg, lo, hi)
    assert b.forward_kinematics(free, ["gripper"])["gripper"].distance(target)[0] < 1e-3
    for y_lo, y_hi in ((-0.3, 0.3), (0.2, 0.2)):
        lo2, hi2 = lo.copy(), hi.copy()
        lo2[2], hi2[2] = y_lo, y_hi
        try:
            q = solve_ik(b.robot, "gripper", target, None, cfg, lo2, hi2)
        except IKFailure as exc:
            q = exc.best
        assert y_lo - 1e-12 <= q[2] <= y_hi + 1e-12, (y_lo, y_hi, q[2])
        if y_lo == y_hi:
            assert q[2] == pytest.approx(0.2, abs=1e-15)
