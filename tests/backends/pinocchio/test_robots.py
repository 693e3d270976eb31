"""FK of the backend agrees with Pinocchio's own frame placements on the raw URDF models."""
import numpy as np
import pinocchio as pin
import pytest

from lamp_pddl.backends.pinocchio.robots import TIAGO_ARM, robot_data_dir
from lamp_pddl.geometry import Pose


def _urdf_model(path, **kw):
    return pin.buildModelFromUrdf(str(path), **kw)


def test_panda_fk_matches_pinocchio_frames(make_backend):
    b = make_backend("panda")
    raw = _urdf_model(robot_data_dir() / "panda_description" / "urdf" / "panda_collision.urdf")
    data = raw.createData()
    rng = np.random.default_rng(3)
    lo, hi = b.joint_limits
    for _ in range(20):
        q = rng.uniform(lo, hi)
        qraw = np.concatenate([q, [0.04, 0.04]])
        pin.framesForwardKinematics(raw, data, qraw)
        want = data.oMf[raw.getFrameId("panda_hand_tcp")]
        got = b.forward_kinematics(q)["gripper"]
        np.testing.assert_allclose(got.matrix(), want.homogeneous, atol=1e-9)


def test_tiago_fk_matches_pinocchio_frames(make_backend):
    b = make_backend("tiago")
    raw = _urdf_model(robot_data_dir() / "tiago_description" / "robots" / "tiago.urdf",
                      root_joint=pin.JointModelPlanar())
    data = raw.createData()
    rng = np.random.default_rng(4)
    lo, hi = b.joint_limits
    grasp = raw.getFrameId("hand_grasping_frame")
    to_tcp = pin.SE3(pin.utils.rotate("y", np.pi / 2), np.zeros(3))
    for _ in range(20):
        q = rng.uniform(lo, hi)
        qraw = pin.neutral(raw)
        qraw[:4] = [q[0], q[1], np.cos(q[2]), np.sin(q[2])]
        qraw[raw.idx_qs[raw.getJointId("torso_lift_joint")]] = q[3]
        for name, v in zip(TIAGO_ARM, q[4:]):
            qraw[raw.idx_qs[raw.getJointId(name)]] = v
        pin.framesForwardKinematics(raw, data, qraw)
        want_tcp = data.oMf[grasp] * to_tcp
        want_base = data.oMf[raw.getFrameId("base_footprint")]
        got = b.forward_kinematics(q)
        np.testing.assert_allclose(got["gripper"].matrix(), want_tcp.homogeneous, atol=1e-9)
        np.testing.assert_allclose(got["base"].matrix(), want_base.homogeneous, atol=1e-9)


def test_free_gripper_configuration_is_position_and_rpy(make_backend):
    b = make_backend("free_gripper")
    q = np.array([0.3, -0.2, 0.5, 0.4, -0.3, 1.1])
    got = b.forward_kinematics(q)["gripper"]
    want = Pose.from_xyz_rpy(0.3, -0.2, 0.5, roll=1.1, pitch=-0.3, yaw=0.4)
    assert got.is_close(want, 1e-9, 1e-9)


@pytest.mark.parametrize("robot", ["panda", "tiago", "free_gripper"])
def test_home_is_collision_free_and_within_limits(make_backend, robot):
    b = make_backend(robot)
    lo, hi = b.joint_limits
    assert np.all(b.home() >= lo) and np.all(b.home() <= hi)
    assert not b.in_collision(), b.colliding_pairs()


def test_robot_base_pose_moves_the_whole_robot():
    from lamp_pddl.registry import create_backend
    from lamp_pddl.scene import RobotSpec, Scene

    base = Pose.from_xyz_rpy(1.0, 2.0, 0.5, yaw=0.7)
    b0, b1 = create_backend("pinocchio"), create_backend("pinocchio")
    b0.load(Scene("a", ("x",), (), (), RobotSpec("panda")))
    b1.load(Scene("b", ("x",), (), (), RobotSpec("panda", base)))
    q = b0.home()
    assert (base @ b0.forward_kinematics(q)["gripper"]).is_close(b1.forward_kinematics(q)["gripper"], 1e-9, 1e-9)
