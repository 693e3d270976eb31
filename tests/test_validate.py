"""The validator accepts a real planned demo and catches teleports, collisions, floating
releases, sliding and moving objects (real backend, real OMPL paths)."""
import numpy as np
import pytest

from lamp_pddl import Box, Cylinder, FixedObject, ObjectSpec, Pose, RobotSpec, Scene
from lamp_pddl.backend import IKConfig, MotionConfig
from lamp_pddl.dataset import Trajectory
from lamp_pddl.recorder import Recorder
from lamp_pddl.registry import create_backend
from lamp_pddl.validate import ValidationConfig, validate_trajectory

SIDE = (0.0, 0.7071067811865476, 0.0, 0.7071067811865476)


@pytest.fixture(scope="module")
def demo():
    table = FixedObject(ObjectSpec("table", "table", Box((0.6, 1.0, 0.05))), Pose((0.5, 0.0, -0.025)))
    block = FixedObject(ObjectSpec("block", "obstacle", Box((0.1, 0.1, 0.3))), Pose((0.4, 0.0, 0.15)))
    cans = (ObjectSpec("can1", "can", Cylinder(0.0325, 0.15), "z"), ObjectSpec("can2", "can", Cylinder(0.0325, 0.15), "z"))
    scene = Scene("v", ("table", "obstacle", "can"), (table, block), cans, RobotSpec("free_gripper"))
    b = create_backend("pinocchio")
    b.load(scene)
    b.set_state(b.get_state().with_pose("can1", Pose((0.4, 0.25, 0.075))).with_pose("can2", Pose((0.6, -0.3, 0.075)))
                .with_joints(b.inverse_kinematics("gripper", Pose((0.25, 0.25, 0.3), SIDE))))
    rec = Recorder(b)
    rec.snapshot()
    for target in (Pose((0.3, 0.25, 0.075), SIDE), Pose((0.4, 0.25, 0.075), SIDE)):
        rec.follow(b.plan_motion(b.inverse_kinematics("gripper", target), config=MotionConfig(seed=1)))
    b.grasp("gripper", "can1")
    rec.snapshot()
    goal = b.inverse_kinematics("gripper", Pose((0.4, -0.25, 0.0752), SIDE), config=IKConfig(seed=3))
    rec.follow(b.plan_motion(goal, config=MotionConfig(seed=2)))
    b.release("gripper")
    rec.snapshot()
    rec.follow(b.plan_motion(b.inverse_kinematics("gripper", Pose((0.25, -0.25, 0.2), SIDE)),
                             config=MotionConfig(seed=4)))
    return b, rec.trajectory(True)


def _with(tr, **arrays):
    fields = dict(bodies=tr.bodies, links=tr.links, grippers=tr.grippers, poses=tr.poses, link_poses=tr.link_poses,
                  joints=tr.joints, held=tr.held, success=tr.success)
    fields.update(arrays)
    return Trajectory(**fields)


def test_planned_demo_is_valid(demo):
    b, tr = demo
    result = validate_trajectory(b, tr)
    assert result.valid, str(result)
    assert result.stats["grasps"] == 1 and result.stats["releases"] == 1


def test_teleport_is_caught(demo):
    b, tr = demo
    keep = np.r_[0:10, 20:tr.n_steps]  # drop ten steps of the approach
    bad = _with(tr, poses=tr.poses[keep], link_poses=tr.link_poses[keep], joints=tr.joints[keep], held=tr.held[keep])
    result = validate_trajectory(b, bad)
    assert not result.valid and result.check == "teleport" and result.step == 10


def test_collision_is_caught(demo):
    b, tr = demo
    t = 3
    inside = b.inverse_kinematics("gripper", Pose((0.4, 0.0, 0.15), SIDE), config=IKConfig(collision_free=False))
    joints = tr.joints.copy()
    joints[t:] = inside  # one jump into the block ...
    lp = np.array([[b.forward_kinematics(q)["gripper"].to_array()] for q in joints])
    bad = _with(tr, joints=joints, link_poses=lp)
    result = validate_trajectory(b, bad, ValidationConfig(max_joint_step=10, max_linear_step=10, max_gripper_step=10))
    assert not result.valid and result.check == "collision" and "block" in result.bodies and result.step == t


def test_floating_release_is_caught(demo):
    b, tr = demo
    held_steps = np.flatnonzero(tr.held[:, 0] >= 0)
    mid = int(held_steps[len(held_steps) // 2])  # the can is high above the table here
    held = tr.held.copy()
    held[mid:] = -1
    bad = _with(tr, held=held)
    result = validate_trajectory(b, bad)
    assert not result.valid and result.check == "floating_release" and result.bodies == ("can1",)
    assert "fall" in result.reason and result.step == mid


def test_moving_unheld_object_and_sliding_grasp_are_caught(demo):
    b, tr = demo
    poses = tr.poses.copy()
    poses[5:, 1, 0] += 0.05  # can2 shifts by itself
    result = validate_trajectory(b, _with(tr, poses=poses))
    assert not result.valid and result.check == "unheld_moved" and result.bodies == ("can2",) and result.step == 5
    held_steps = np.flatnonzero(tr.held[:, 0] >= 0)
    poses = tr.poses.copy()
    poses[held_steps[5]:, 0, 2] += 0.003  # can1 slides in the hand
    result = validate_trajectory(b, _with(tr, poses=poses))
    assert not result.valid and result.check == "held_not_rigid" and result.step == held_steps[5]


def test_recorded_frames_must_match_kinematics(demo):
    b, tr = demo
    lp = tr.link_poses.copy()
    lp[7, 0, 0] += 0.01
    result = validate_trajectory(b, _with(tr, link_poses=lp))
    assert not result.valid and result.check == "kinematics" and result.step == 7
