"""Collision semantics: obstacles, resting contacts, held objects, and the GJK cache regression."""
import numpy as np
import pytest

from lamp_pddl.backend import IKConfig
from lamp_pddl.geometry import Pose
from lamp_pddl.registry import create_backend
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene
from lamp_pddl.selfcheck import TOP_DOWN
from lamp_pddl.shapes import Box, Cylinder

SIDE = (0.0, 0.7071067811865476, 0.0, 0.7071067811865476)  # tool z along world +x


@pytest.mark.parametrize("robot", ["panda", "tiago", "free_gripper"])
def test_gripper_inside_box_collides_and_clear_pose_does_not(make_backend, robot):
    b = make_backend(robot)
    block = b.scene.fixed_pose("block")
    inside = b.inverse_kinematics("gripper", Pose(block.position, TOP_DOWN), config=IKConfig(collision_free=False))
    assert b.config_collides(inside)
    assert any("block" in pair for pair in b.colliding_pairs(b.get_state().with_joints(inside)))
    table = b.scene.fixed_pose("table")
    clear = b.inverse_kinematics("gripper", Pose((table.position[0] - 0.1, 0.3, table.position[2] + 0.3), TOP_DOWN))
    assert not b.config_collides(clear)
    assert not b.in_collision(b.get_state().with_joints(clear))


def test_alternating_clear_and_colliding_queries_stay_correct(make_backend):
    """coal's cached GJK guess once made a colliding pose read clear after a clear one."""
    b = make_backend("free_gripper")
    block = b.scene.fixed_pose("block")
    hit = b.inverse_kinematics("gripper", Pose(block.position, TOP_DOWN), config=IKConfig(collision_free=False))
    free = b.inverse_kinematics("gripper", Pose((0.4, 0.3, 0.25), TOP_DOWN))
    assert [b.config_collides(q) for q in (hit, free, hit, free, hit)] == [True, False, True, False, True]


def _stack_scene():
    table = FixedObject(ObjectSpec("table", "table", Box((0.6, 1.0, 0.05))), Pose((0.5, 0.0, -0.025)))
    cans = tuple(ObjectSpec(f"can{i}", "can", Cylinder(0.0325, 0.15)) for i in range(3))
    return Scene("stack", ("table", "can"), (table,), cans, RobotSpec("free_gripper"))


def test_resting_contact_is_not_a_collision_but_interpenetration_is():
    b = create_backend("pinocchio")
    b.load(_stack_scene())
    st = b.get_state().with_joints(b.home())
    st = st.with_pose("can0", Pose((0.4, 0.0, 0.075)))  # on the table
    st = st.with_pose("can1", Pose((0.4, 0.065, 0.075)))  # touching can0's side
    st = st.with_pose("can2", Pose((0.4, 0.0, 0.225)))  # stacked on can0
    assert not b.in_collision(st), b.colliding_pairs(st)
    sunk = st.with_pose("can2", Pose((0.4, 0.0, 0.215)))  # 1 cm into can0
    assert b.colliding_pairs(sunk) == [("can0", "can2")]


def test_held_object_moves_rigidly_and_collides_with_scene_not_fingers():
    b = create_backend("pinocchio")
    b.load(_stack_scene())
    st = b.get_state().with_joints(b.home())
    for i, y in enumerate((0.0, 0.3, -0.3)):
        st = st.with_pose(f"can{i}", Pose((0.4, y, 0.075)))
    b.set_state(st)
    q = b.inverse_kinematics("gripper", Pose((0.4, 0.0, 0.075), SIDE), config=IKConfig(collision_free=False))
    b.move_to(q)
    assert not b.in_collision(), b.colliding_pairs()  # fingers around the can: no collision
    b.grasp("gripper", "can0")
    rel0 = b.forward_kinematics(q)["gripper"].relative(b.get_state().poses["can0"])
    lifted = b.inverse_kinematics("gripper", Pose((0.4, 0.0, 0.3), SIDE), q_seed=q)
    path = b.plan_motion(lifted)
    for s in b.path_states(path[:: max(1, len(path) // 10)]):
        rel = b.forward_kinematics(np.array(s.joints))["gripper"].relative(s.poses["can0"])
        assert rel.is_close(rel0, 1e-9, 1e-9)
    b.move_to(path[-1])
    # carrying can0 into can1: the held can (not the gripper) is what collides
    into = b.inverse_kinematics("gripper", Pose((0.4, 0.3, 0.2), SIDE), q_seed=lifted, config=IKConfig(collision_free=False))
    assert b.config_collides(into)
    assert ("can0", "can1") in b.colliding_pairs(b.get_state().with_joints(into).with_pose(
        "can0", b.forward_kinematics(into)["gripper"] @ rel0))


def test_set_state_round_trip_with_held_object():
    b = create_backend("pinocchio")
    b.load(_stack_scene())
    st = b.get_state().with_joints(b.home())
    for i, y in enumerate((0.0, 0.3, -0.3)):
        st = st.with_pose(f"can{i}", Pose((0.4, y, 0.075)))
    q = b.inverse_kinematics("gripper", Pose((0.4, 0.0, 0.075), SIDE), config=IKConfig(collision_free=False))
    held = st.with_joints(q).with_held("gripper", "can0")
    b.set_state(held)
    out = b.get_state()
    assert out.held == {"gripper": "can0"}
    assert out.poses["can0"].is_close(held.poses["can0"], 1e-9, 1e-9)


# ------------------------------------------------------------------ markers
def _marker_scene():
    from lamp_pddl.shapes import Marker

    s = _stack_scene()
    markers = (ObjectSpec("goal1", "loc", Marker()), ObjectSpec("goal2", "loc", Marker()))
    fixed_marker = FixedObject(ObjectSpec("spot", "loc", Marker()), Pose((0.4, 0.0, 0.075)))
    return Scene("marked", s.types + ("loc",), s.fixed + (fixed_marker,), s.movable + markers, s.robot)


def test_markers_have_no_geometry_and_never_collide():
    from lamp_pddl.errors import GraspError, InputError

    plain, marked = create_backend("pinocchio"), create_backend("pinocchio")
    plain.load(_stack_scene())
    marked.load(_marker_scene())
    world = marked.world
    assert len(world.gmodel.geometryObjects) == len(plain.world.gmodel.geometryObjects)
    assert len(world.kind) == len(world.owner) == len(world.gmodel.geometryObjects)
    assert world.markers == {"goal1", "goal2", "spot"} and not world.markers & set(world.index)
    assert not world.markers & set(world.owner)
    # the gripper and a can both sit on goal1 (the can also on the fixed marker): no collision
    q = marked.inverse_kinematics("gripper", Pose((0.4, 0.0, 0.075), SIDE), config=IKConfig(collision_free=False))
    st = marked.get_state().with_joints(q).with_pose("can0", Pose((0.4, 0.0, 0.075)))
    st = st.with_pose("can1", Pose((0.4, 0.3, 0.075))).with_pose("can2", Pose((0.4, -0.3, 0.075)))
    st = st.with_pose("goal1", Pose((0.4, 0.0, 0.075))).with_pose("goal2", Pose((0.4, 0.3, 0.075)))
    marked.set_state(st)
    assert not marked.in_collision(), marked.colliding_pairs()
    assert not marked.config_collides(q)
    assert marked.get_state().poses["goal1"] == Pose((0.4, 0.0, 0.075))  # markers are part of the state
    with pytest.raises(GraspError, match="marker"):
        marked.grasp("gripper", "goal1")
    with pytest.raises(InputError, match="marker") as info:
        marked.set_state(st.with_held("gripper", "goal1"))
    assert info.value.field == "held.gripper"
    # holding a real can works as before, and its release ignores the marker under it
    marked.grasp("gripper", "can0")
    assert marked.get_state().held == {"gripper": "can0"}
    assert marked.release("gripper").supporters == ("table",)
    assert not marked.in_collision(), marked.colliding_pairs()


def test_the_broad_phase_gives_the_answers_of_checking_every_pair():
    """Tiago in the 8-can cafe: random drives and arm poses, empty-handed, holding, after a release."""
    from lamp_pddl.domains import get_domain

    task = get_domain("cafe").test_tasks()["cafe8_s4_l0"]()
    b = create_backend("pinocchio")
    b.load(task.scene)
    b.set_state(task.initial)
    robot, world = b._need()
    rng = np.random.default_rng(0)
    q0 = np.array(task.initial.joints)
    qs = []
    for _ in range(300):
        q = q0.copy()
        q[:3] = rng.uniform([-1.0, -4.0, -np.pi], [7.0, 4.0, np.pi])
        q[3:] += rng.normal(0.0, 0.15, q.size - 3)
        qs.append(np.clip(q, b._lower, b._upper))
    can = sorted(n for n in task.initial.poses if n.startswith("can"))[0]
    answers = []
    for phase in ("empty", "holding", "released"):
        if phase == "holding":
            world.attach(can, "gripper", Pose((0.0, 0.0, 0.1)))
        if phase == "released":
            world.detach(can, task.initial.poses[can])
        for moving in (False, True):
            got = [world.collides(robot.to_pin(q), moving) for q in qs]
            assert got == [world.collides_pairwise(robot.to_pin(q), moving) for q in qs], (phase, moving)
            answers.append(sum(got))
    assert all(0 < n < len(qs) for n in answers)  # both answers occur in every phase


def test_a_placement_becomes_the_pose_normalized_would_give():
    """pose_of skips numpy's checks for speed; its poses must be Pose.normalized's, to the bit."""
    import pinocchio as pin

    from lamp_pddl.backends.pinocchio.world import pose_of

    rng = np.random.default_rng(0)
    for _ in range(500):
        q = rng.normal(size=4)
        m = pin.XYZQUATToSE3(np.concatenate([rng.normal(size=3), q / np.linalg.norm(q)]))
        fast, slow = pose_of(m), Pose.normalized(m.translation, pin.SE3ToXYZQUAT(m)[3:])
        assert fast.position == slow.position and fast.quaternion == slow.quaternion
        assert fast.quaternion[3] >= 0.0


@pytest.mark.parametrize("robot", ["panda", "tiago", "free_gripper"])
def test_the_tool_check_refuses_only_tool_poses_no_configuration_reaches_clear(make_backend, robot):
    """``tool_collides`` is sound for IK: at the tool pose of every collision-free
    configuration it answers False, and where it answers True the configuration collides; both
    answers occur, empty-handed and holding a body."""
    import pinocchio as pin

    from lamp_pddl.errors import IKFailure

    b = make_backend(robot)
    robot_model, world = b._need()
    rng = np.random.default_rng(1)
    home = np.array(b.home())
    qs = [np.clip(home + rng.normal(0.0, 0.6, home.size), b._lower, b._upper) for _ in range(400)]
    if robot == "tiago":  # the base near the table, so the arm meets it
        for q in qs:
            q[:3] = rng.uniform([0.0, -0.6, -0.5], [0.5, 0.6, 0.5])
    counts = []
    for phase in ("empty", "holding"):
        if phase == "holding":
            world.attach("can1", "gripper", Pose((0.0, 0.0, 0.1)))
        refused = 0
        for q in qs:
            qp = robot_model.to_pin(q)
            tool = world.frame_poses(qp, {"tool": robot_model.grippers["gripper"]})["tool"]
            hit = world.tool_collides("gripper", tool)
            gdata = world._tool_data(world.model.frames[
                robot_model.grippers["gripper"]].parentJoint, 0.0005)[0]
            assert hit == bool(pin.computeCollisions(world.gmodel, gdata, True))  # the broad phase, pair by pair
            if not world.collides(qp, moving_only=True):
                assert not hit, (phase, q)
            if hit:
                assert world.collides(qp, moving_only=True), (phase, q)
                refused += 1
        counts.append(refused)
        if phase == "holding":
            world.detach("can1", b.get_state().poses["can1"])
    assert all(0 < n < len(qs) for n in counts), counts
    block = b.scene.fixed_pose("block")
    with pytest.raises(IKFailure, match="before IK"):
        b.inverse_kinematics("gripper", Pose(block.position, TOP_DOWN))
