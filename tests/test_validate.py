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


# ---------------------------------------------------------------- with a task (CLI too)
from lamp_pddl.task import PoseGoal, RegionGoal, Task  # noqa: E402


def _task(b, tr, goal):
    return Task("carry", "test", b.scene, tr.state(0).with_held("gripper", None), goal)


def test_goal_met_and_missed(demo, tmp_path):
    b, tr = demo
    placed = tr.state(tr.n_steps - 1).poses["can1"]
    good = _task(b, tr, RegionGoal(on=(("can1", "table"),)))
    assert validate_trajectory(b, tr, task=good).valid
    assert validate_trajectory(b, tr, task=_task(b, tr, PoseGoal((("can1", placed),)))).valid
    wrong = _task(b, tr, PoseGoal((("can1", Pose((0.4, 0.25, 0.075))),)))
    result = validate_trajectory(b, tr, task=wrong)
    assert not result.valid and result.check == "goal_missed" and "can1" in result.reason


def test_initial_state_must_match(demo):
    b, tr = demo
    task = Task("x", "test", b.scene, tr.state(0).with_pose("can2", Pose((0.6, -0.2, 0.075))), None)
    result = validate_trajectory(b, tr, task=task)
    assert not result.valid and result.check == "initial_mismatch" and result.bodies == ("can2",)


def test_cli_validate_exit_codes(demo, tmp_path, capsys):
    import json

    from lamp_pddl.cli.main import main

    b, tr = demo
    _task(b, tr, RegionGoal(on=(("can1", "table"),))).save(tmp_path / "task.yaml")
    (tmp_path / "ok.npz").write_bytes(tr.to_npz_bytes())
    assert main(["validate", str(tmp_path / "task.yaml"), str(tmp_path / "ok.npz"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["valid"] is True
    keep = np.r_[0:10, 20:tr.n_steps]
    bad = _with(tr, poses=tr.poses[keep], link_poses=tr.link_poses[keep], joints=tr.joints[keep], held=tr.held[keep])
    (tmp_path / "bad.npz").write_bytes(bad.to_npz_bytes())
    assert main(["validate", str(tmp_path / "task.yaml"), str(tmp_path / "bad.npz")]) == 1
    assert "invalid at step 10 [teleport]" in capsys.readouterr().out
    (tmp_path / "cut.npz").write_bytes(tr.to_npz_bytes()[:200])
    assert main(["validate", str(tmp_path / "task.yaml"), str(tmp_path / "cut.npz")]) == 2
    assert "truncated or corrupt" in capsys.readouterr().err


# ---------------------------------------------------------------- markers
@pytest.fixture(scope="module")
def marked(demo):
    """The demo with a goal marker where can1 is put down (and where the gripper lets go of it)."""
    from lamp_pddl.shapes import Marker

    b, tr = demo
    s = b.scene
    scene = Scene("vm", s.types + ("loc",), s.fixed, s.movable + (ObjectSpec("goal1", "loc", Marker()),), s.robot)
    mb = create_backend("pinocchio")
    mb.load(scene)
    spot = tr.poses[-1, list(tr.bodies).index("can1")]
    assert tr.bodies == ("can1", "can2")  # goal1 sorts last: held indices stay valid
    poses = np.concatenate([tr.poses, np.repeat(spot[None, None], tr.n_steps, axis=0)], axis=1)
    return mb, _with(tr, bodies=tr.bodies + ("goal1",), poses=poses)


def test_a_marker_never_collides_and_supports_nothing(marked):
    mb, tr = marked
    result = validate_trajectory(mb, tr)
    assert result.valid, str(result)  # can1 comes to rest exactly on the marker
    task = Task("m", "test", mb.scene, tr.state(0).with_held("gripper", None), RegionGoal(on=(("can1", "table"),)))
    assert validate_trajectory(mb, tr, task=task).valid


def test_a_marker_must_not_move_or_be_held(marked):
    mb, tr = marked
    poses = tr.poses.copy()
    poses[6:, 2, 1] += 0.02
    result = validate_trajectory(mb, _with(tr, poses=poses))
    assert not result.valid and result.check == "unheld_moved" and result.bodies == ("goal1",) and result.step == 6
    held = tr.held.copy()
    held[4:8] = 2
    result = validate_trajectory(mb, _with(tr, held=held))
    assert not result.valid and result.check == "marker_held" and result.bodies == ("goal1",) and result.step == 4
    task = Task("m", "test", mb.scene, tr.state(0).with_held("gripper", None).with_pose("goal1", Pose((0.1, 0, 0))),
                None)
    result = validate_trajectory(mb, tr, task=task)
    assert not result.valid and result.check == "initial_mismatch" and result.bodies == ("goal1",)
