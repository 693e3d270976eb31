"""Grasp and release semantics, state handling and input errors of PinocchioBackend."""
import numpy as np
import pytest

from lamp_pddl.backend import Backend, IKConfig
from lamp_pddl.errors import BackendError, GraspError, InputError, ReleaseError
from lamp_pddl.geometry import Pose
from lamp_pddl.registry import create_backend
from lamp_pddl.scene import RobotSpec, Scene

SIDE = (0.0, 0.7071067811865476, 0.0, 0.7071067811865476)


def test_implements_the_protocol(make_backend):
    assert isinstance(make_backend("panda"), Backend)
    with pytest.raises(BackendError, match="load"):
        create_backend("pinocchio").home()


def _at_can(b):
    can = b.get_state().poses["can1"]
    q = b.inverse_kinematics("gripper", Pose(can.position, SIDE), config=IKConfig(collision_free=False))
    b.move_to(q)
    return can, q


@pytest.mark.parametrize("robot", ["panda", "free_gripper", "tiago"])
def test_release_in_mid_air_fails_and_keeps_holding(make_backend, robot):
    b = make_backend(robot)
    can, q = _at_can(b)
    b.grasp("gripper", "can1")
    up = b.inverse_kinematics("gripper", Pose((can.position[0], can.position[1], can.position[2] + 0.1), SIDE),
                              q_seed=q, config=IKConfig(collision_free=False))
    b.move_to(up)
    with pytest.raises(ReleaseError) as info:
        b.release("gripper")
    assert "fall" in info.value.reason
    assert b.get_state().held == {"gripper": "can1"}


def test_release_on_the_table_succeeds_and_the_can_stays(make_backend):
    b = make_backend("free_gripper")
    can, q = _at_can(b)
    b.grasp("gripper", "can1")
    target = Pose((can.position[0], can.position[1] + 0.2, can.position[2]), SIDE)
    q2 = b.inverse_kinematics("gripper", target, q_seed=q)
    b.move_to(b.plan_motion(q2)[-1])
    result = b.release("gripper")
    assert result.obj == "can1" and result.supporters == ("table",)
    placed = b.get_state().poses["can1"]
    b.move_to(b.home())
    assert b.get_state().poses["can1"] == placed and b.get_state().held == {"gripper": None}


def test_grasp_errors(make_backend):
    b = make_backend("free_gripper")
    with pytest.raises(GraspError, match="out of reach"):
        b.grasp("gripper", "can1")  # the gripper is at home, far from the can
    with pytest.raises(GraspError, match="not a movable"):
        b.grasp("gripper", "table")
    _at_can(b)
    b.grasp("gripper", "can1")
    with pytest.raises(GraspError, match="already holds"):
        b.grasp("gripper", "can1")
    with pytest.raises(ReleaseError):
        make_backend("free_gripper").release("gripper")


def test_bad_inputs_name_the_field(make_backend):
    b = make_backend("panda")
    with pytest.raises(InputError, match="joints"):
        b.set_state(b.get_state().with_joints(np.zeros(3)))
    with pytest.raises(InputError, match="no pose"):
        from lamp_pddl.scene import WorldState

        b.set_state(WorldState({}, tuple(b.home())))
    with pytest.raises(InputError, match="robot.model"):
        create_backend("pinocchio").load(Scene("s", ("x",), (), (), RobotSpec("no_such_robot")))
    with pytest.raises(InputError, match="frames"):
        b.forward_kinematics(b.home(), ["elbow"])
    with pytest.raises(InputError, match="active_joints"):
        b.inverse_kinematics("gripper", Pose((0.4, 0, 0.3)), config=IKConfig(active_joints=("nope",)))
