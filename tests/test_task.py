"""Task files and geometric goal checks for the three goal forms."""
import numpy as np
import pytest

from lamp_pddl import Box, Cylinder, FixedObject, ObjectSpec, Pose, RobotSpec, Scene, WorldState
from lamp_pddl.errors import InputError
from lamp_pddl.shapes import Marker
from lamp_pddl.task import (GoalGap, GoalTolerance, PoseGoal, RegionGoal, StructureGoal, Task, goal_gaps, goal_satisfied,
                            physical_objects, pose_error)

PLANK = Box((0.117, 0.023, 0.0078))


def _scene():
    table = FixedObject(ObjectSpec("table", "table", Box((0.9, 0.9, 0.05))), Pose((0.5, 0, -0.025)))
    planks = tuple(ObjectSpec(f"plank{i}", "plank", PLANK) for i in range(3))
    can = ObjectSpec("can1", "can", Cylinder(0.0325, 0.15), "z")
    return Scene("t", ("table", "plank", "can"), (table,), planks + (can,), RobotSpec("panda"))


def _state(**poses):
    base = {f"plank{i}": Pose((0.3 + 0.15 * i, -0.3, 0.0039)) for i in range(3)}
    base["can1"] = Pose((0.5, 0.3, 0.075))
    base.update(poses)
    return WorldState(base, (0.0,) * 7, {"gripper": None})


def test_round_trip(tmp_path):
    goals = [StructureGoal(Pose((0.5, 0, 0)), (("plank", Pose((0, 0, 0.0039))),), GoalTolerance(0.005, 0.05)),
             RegionGoal(on=(("can1", "table"),), inside=(("plank0", Pose((0.5, 0.0, 0.05)), (0.2, 0.2, 0.1)),)),
             PoseGoal((("can1", Pose((0.4, 0.0, 0.075))),)), None]
    for i, goal in enumerate(goals):
        task = Task(f"t{i}", "test", _scene(), _state(), goal, "a test")
        path = task.save(tmp_path / f"t{i}.yaml")
        assert Task.load(path) == task


def test_structure_goal_accepts_any_assignment_and_symmetric_turns():
    slots = (("plank", Pose((0.0, 0.0, 0.0039))), ("plank", Pose((0.0, 0.1, 0.0039))))
    goal = StructureGoal(Pose((0.5, 0.0, 0.0)), slots)
    task = Task("s", "keva", _scene(), _state(), goal)
    assert not goal_satisfied(task, _state())[0]
    flipped = Pose((0.5, 0.1, 0.0039), (0.0, 0.0, 1.0, 0.0))  # 180 deg about z: the same plank
    state = _state(plank2=Pose((0.5, 0.0, 0.0039)), plank0=flipped)
    assert goal_satisfied(task, state) == (True, [])
    turned = Pose.from_xyz_rpy(0.5, 0.1, 0.0039, yaw=np.pi / 2)
    ok, why = goal_satisfied(task, _state(plank2=Pose((0.5, 0.0, 0.0039)), plank0=turned))
    assert not ok and "1 of 2" in why[0]


def test_goal_gaps_name_the_bodies_in_no_slot_and_how_many_slots_stay_empty():
    # a pi built mirrored: the second leg beside the first on the other side, the cross over
    # both; the legs' "10 cm apart" holds, but two slots are empty and two planks fill none
    on_end = (0.0, -np.sqrt(0.5), 0.0, np.sqrt(0.5))
    slots = (("plank", Pose((0.0, 0.0, 0.0585), on_end)), ("plank", Pose((0.0, 0.1, 0.0585), on_end)),
             ("plank", Pose((0.0, 0.05, 0.121))))
    task = Task("pi", "keva", _scene(), _state(), StructureGoal(Pose((0.5, 0.0, 0.0)), slots))
    mirrored = _state(plank0=Pose((0.5, 0.0, 0.0585), on_end), plank1=Pose((0.5, -0.1, 0.0585), on_end),
                      plank2=Pose((0.5, -0.05, 0.121)))
    assert goal_gaps(task, mirrored) == [GoalGap("structure: only 1 of 3 plank slots can be filled",
                                                 ("plank1", "plank2"), 2)]
    built = _state(plank0=Pose((0.5, 0.0, 0.0585), on_end), plank1=Pose((0.5, 0.1, 0.0585), on_end),
                   plank2=Pose((0.5, 0.05, 0.121)))
    assert goal_gaps(task, built) == [] and goal_satisfied(task, built) == (True, [])
    # a pose goal: one gap per object away from its pose
    poses = Task("p", "dinner", _scene(), _state(), PoseGoal((("can1", Pose((0.5, 0.3, 0.075))),
                                                              ("plank0", Pose((0.3, -0.3, 0.0039))))))
    assert goal_gaps(poses, _state()) == []
    far = goal_gaps(poses, _state(can1=Pose((0.6, 0.3, 0.075)), plank0=Pose((0.3, 0.3, 0.0039))))
    assert [(g.bodies, g.needed) for g in far] == [(("can1",), 1), (("plank0",), 1)]


def test_region_goal_needs_support_on_the_named_body():
    task = Task("r", "cafe", _scene(), _state(), RegionGoal(on=(("can1", "table"),)))
    assert goal_satisfied(task, _state())[0]
    ok, why = goal_satisfied(task, _state(can1=Pose((0.5, 0.3, 0.2))))
    assert not ok and "can1" in why[0]
    inside = Task("i", "packing", _scene(), _state(), RegionGoal(inside=(("can1", Pose((0.5, 0.3, 0.1)), (0.15, 0.15, 0.2)),)))
    assert goal_satisfied(inside, _state())[0]
    assert not goal_satisfied(inside, _state(can1=Pose((0.3, 0.3, 0.075))))[0]


def test_cylinder_pose_error_ignores_spin_about_its_axis():
    can = _scene().body("can1")
    a = Pose((0, 0, 0))
    assert pose_error(can, Pose.from_xyz_rpy(yaw=1.0), a) == pytest.approx((0.0, 0.0), abs=1e-7)
    assert pose_error(can, Pose.from_xyz_rpy(roll=0.5), a)[1] == pytest.approx(0.5)


def test_bad_task_inputs():
    with pytest.raises(InputError, match="names not in the scene"):
        Task("x", "d", _scene(), _state(), PoseGoal((("ghost", Pose()),)))
    data = Task("x", "d", _scene(), _state(), None).to_dict()
    data["goal"] = {"kind": "teleport"}
    with pytest.raises(InputError, match="unknown goal kind") as info:
        Task.from_dict(data, "x.yaml")
    assert "x.yaml" in str(info.value)
    data["goal"] = None
    data["initial"]["poses"]["can1"] = {"position": [0, 0, float("nan")]}
    with pytest.raises(InputError) as info:
        Task.from_dict(data)
    assert info.value.field == "initial.poses.can1.position"


# ---------------------------------------------------------------------- markers
def _marked_scene():
    s = _scene()
    return Scene("t", s.types + ("loc",), s.fixed, s.movable + (ObjectSpec("goal1", "loc", Marker()),), s.robot)


def _marked_state(**poses):
    base = dict(_state().poses, goal1=Pose((0.5, 0.0, 0.0039)))
    base.update(poses)
    return WorldState(base, (0.0,) * 7, {"gripper": None})


def test_markers_are_not_goal_objects():
    scene = _marked_scene()
    for goal in (PoseGoal((("goal1", Pose()),)), RegionGoal(on=(("goal1", "table"),)),
                 RegionGoal(on=(("can1", "goal1"),)), RegionGoal(inside=(("goal1", Pose(), (1.0, 1.0, 1.0)),))):
        with pytest.raises(InputError, match="markers") as info:
            Task("m", "d", scene, _marked_state(), goal)
        assert info.value.field == "goal"
    with pytest.raises(InputError, match="names not in the scene"):  # slots are filled by physical objects only
        Task("m", "d", scene, _marked_state(), StructureGoal(Pose(), (("loc", Pose()),)))
    with pytest.raises(InputError, match="marker"):
        Task("m", "d", scene, _marked_state().with_held("gripper", "goal1"), None)
    assert [m.name for m in physical_objects(scene)] == ["plank0", "plank1", "plank2", "can1"]


def test_a_marker_on_a_slot_does_not_fill_it(tmp_path):
    slot = Pose((0.0, 0.0, 0.0039))
    goal = StructureGoal(Pose((0.5, 0.0, 0.0)), (("plank", slot),))
    task = Task("s", "keva", _marked_scene(), _marked_state(), goal)
    assert Task.load(task.save(tmp_path / "m.yaml")) == task
    assert not goal_satisfied(task, _marked_state())[0]  # the marker sits on the slot; no plank does
    assert goal_satisfied(task, _marked_state(plank1=Pose((0.5, 0.0, 0.0039)))) == (True, [])
    # a region goal's support check ignores markers: a can over a marker in mid-air is not on the table
    region = Task("r", "cafe", _marked_scene(), _marked_state(), RegionGoal(on=(("can1", "table"),)))
    ok, why = goal_satisfied(region, _marked_state(can1=Pose((0.5, 0.0, 0.2)), goal1=Pose((0.5, 0.0, 0.12))))
    assert not ok and "can1" in why[0]
