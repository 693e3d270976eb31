"""Unit tests of lamp_pddl.scene: Scene / ObjectSpec / WorldState construction and validation."""
from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest

from lamp_pddl.errors import (DuplicateNameError, InputError, NonFiniteError, PddlNameError, QuaternionError,
                              UnknownTypeError)
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import (SCENE_SCHEMA, FixedObject, ObjectSpec, RobotSpec, Scene, WorldState,
                             check_pddl_name)
from lamp_pddl.shapes import Box, Cylinder, Mesh


def scene_dict() -> dict:
    """A valid scene in file form, exercising every section."""
    return {
        "schema": SCENE_SCHEMA,
        "name": "kitchen",
        "types": ["can", "plank", "table"],
        "robot": {"model": "panda", "base_pose": {"position": [-0.5, 0.0, 0.0], "quaternion": [0, 0, 0, 1]}},
        "fixed": [
            {"name": "table", "type": "table", "shape": {"kind": "box", "size": [1.0, 0.8, 0.05]},
             "pose": {"position": [0.0, 0.0, -0.025], "quaternion": [0, 0, 0, 1]}},
            {"name": "counter", "type": "table",
             "shape": {"kind": "mesh", "path": "meshes/counter.stl", "extents": [0.5, 0.5, 0.9]},
             "pose": [1.0, 0.0, 0.45, 0, 0, math.sin(0.25), math.cos(0.25)]},
        ],
        "movable": [
            {"name": "can-1", "type": "can", "shape": {"kind": "cylinder", "radius": 0.0325, "height": 0.15},
             "symmetry_axis": "z", "symmetry_order": 0},
            {"name": "plank_2", "type": "plank", "shape": {"kind": "box", "size": [0.117, 0.023, 0.0078]},
             "symmetry_axis": "x", "symmetry_order": 2},
        ],
        "frames": [{"name": "goal1", "pose": {"position": [0.3, 0.2, 0.0]}}],
    }


def expect(exc_type, data, field, source=None):
    with pytest.raises(exc_type) as info:
        Scene.from_dict(data, source=source)
    err = info.value
    assert isinstance(err, InputError)
    assert err.field == field, str(err)
    return err


# ----------------------------------------------------------------------------- construction
def test_scene_from_dict_builds_everything():
    s = Scene.from_dict(scene_dict())
    assert s.name == "kitchen"
    assert s.types == ("can", "plank", "table")
    assert s.body_names() == ["table", "counter", "can-1", "plank_2"]
    assert s.movable_names() == ["can-1", "plank_2"]
    assert s.body("can-1").shape == Cylinder(0.0325, 0.15)
    assert s.body("table").shape == Box((1.0, 0.8, 0.05))
    assert isinstance(s.body("counter").shape, Mesh)
    assert s.body("plank_2").symmetry_axis == "x" and s.body("plank_2").symmetry_order == 2
    assert s.fixed_pose("table") == Pose((0, 0, -0.025))
    assert s.fixed_pose("counter").is_close(Pose.from_xyz_rpy(1.0, 0.0, 0.45, yaw=0.5), 1e-12, 1e-9)
    assert s.frame("goal1") == Pose((0.3, 0.2, 0.0))
    assert s.robot == RobotSpec("panda", Pose((-0.5, 0, 0)))
    for getter, name in ((s.body, "nope"), (s.fixed_pose, "can-1"), (s.frame, "table")):
        with pytest.raises(InputError):
            getter(name)


def test_scene_round_trip():
    s = Scene.from_dict(scene_dict())
    d = s.to_dict()
    assert d["schema"] == SCENE_SCHEMA
    s2 = Scene.from_dict(d)
    assert s2 == s
    assert s2.to_dict() == d
    # and through JSON text (what a file holds)
    assert Scene.from_dict(json.loads(json.dumps(d))) == s


def test_scene_round_trip_of_constructed_scene():
    table = ObjectSpec("table", "table", Box((1, 1, 0.05)))
    s = Scene("demo", ("table", "block"), (FixedObject(table, Pose((0, 0, -0.025))),),
              (ObjectSpec("b1", "block", Box((0.05, 0.05, 0.05))),
               ObjectSpec("b2", "block", Box((0.05, 0.05, 0.05)), None, 4)),
              RobotSpec("panda"), (("home", Pose.from_xyz_rpy(0.1, 0, 0, yaw=1.0)),))
    back = Scene.from_dict(s.to_dict())
    assert back == s
    assert back.movable[1].symmetry_order == 4  # kept even without an axis


def test_scene_is_not_equal_after_a_change():
    d = scene_dict()
    d2 = copy.deepcopy(d)
    d2["movable"][1]["shape"]["size"][0] = 0.118
    assert Scene.from_dict(d) != Scene.from_dict(d2)


def test_minimal_scene():
    s = Scene.from_dict({"schema": SCENE_SCHEMA, "name": "empty", "types": [], "robot": {"model": "panda"}})
    assert s.fixed == () and s.movable == () and s.frames == ()
    assert s.robot.base_pose == Pose.identity()


# ----------------------------------------------------------------------------- errors
def test_nan_position_in_fixed_pose():
    d = scene_dict()
    d["fixed"][0]["pose"]["position"][1] = float("nan")
    err = expect(NonFiniteError, d, "fixed[0].pose.position")
    assert "NaN" in err.fix


def test_nan_in_seven_vector_pose():
    d = scene_dict()
    d["fixed"][1]["pose"][0] = float("inf")
    expect(NonFiniteError, d, "fixed[1].pose.position")


def test_nan_in_robot_base_and_frame():
    d = scene_dict()
    d["robot"]["base_pose"]["quaternion"] = [0, 0, float("nan"), 1]
    expect(NonFiniteError, d, "robot.base_pose.quaternion")
    d = scene_dict()
    d["frames"][0]["pose"]["position"] = [0, float("-inf"), 0]
    expect(NonFiniteError, d, "frames[0].pose.position")


def test_nan_in_shape_size():
    d = scene_dict()
    d["movable"][1]["shape"]["size"][2] = float("nan")
    expect(NonFiniteError, d, "movable[1].shape.size")


def test_non_unit_quaternion():
    d = scene_dict()
    d["fixed"][0]["pose"]["quaternion"] = [0, 0, 0.5, 1]
    err = expect(QuaternionError, d, "fixed[0].pose.quaternion")
    assert "norm" in err.problem


def test_unknown_type():
    d = scene_dict()
    d["movable"][1]["type"] = "block"
    err = expect(UnknownTypeError, d, "movable[1].type")
    assert "'block'" in err.problem
    d = scene_dict()
    d["fixed"][1]["type"] = "counter"
    expect(UnknownTypeError, d, "fixed[1].type")


def test_duplicate_body_names():
    d = scene_dict()
    d["movable"][1]["name"] = "can-1"
    err = expect(DuplicateNameError, d, "movable[1].name")
    assert "movable[0]" in err.problem
    d = scene_dict()
    d["movable"][0]["name"] = "table"  # a movable may not share a fixed body's name
    expect(DuplicateNameError, d, "movable[0].name")
    d = scene_dict()
    d["frames"][0]["name"] = "plank_2"  # nor may a frame
    expect(DuplicateNameError, d, "frames[0].name")


def test_duplicate_type():
    d = scene_dict()
    d["types"] = ["can", "plank", "can", "table"]
    err = expect(DuplicateNameError, d, "types[2]")
    assert "'can'" in err.problem


@pytest.mark.parametrize("bad", ["Can 1", "1can", "and", "Can", "can 1", "", "can.1", "object", "-can"])
def test_pddl_names_rejected_for_bodies(bad):
    d = scene_dict()
    d["movable"][0]["name"] = bad
    err = expect(PddlNameError, d, "movable[0].name")
    assert repr(bad) in err.problem


@pytest.mark.parametrize("bad", ["Can 1", "1can", "and"])
def test_pddl_names_rejected_elsewhere(bad):
    d = scene_dict()
    d["name"] = bad
    expect(PddlNameError, d, "name")
    d = scene_dict()
    d["types"][1] = bad
    expect(PddlNameError, d, "types[1]")
    d = scene_dict()
    d["movable"][1]["type"] = bad
    expect(PddlNameError, d, "movable[1].type")
    d = scene_dict()
    d["frames"][0]["name"] = bad
    expect(PddlNameError, d, "frames[0].name")


@pytest.mark.parametrize("good", ["can", "can-1", "can_1", "c", "a1-b_2", "andy", "or-table"])
def test_pddl_names_accepted(good):
    assert check_pddl_name(good, "x") == good


def test_non_string_name_rejected():
    with pytest.raises(PddlNameError):
        check_pddl_name(3, "name")


@pytest.mark.parametrize("schema", [None, "lamp_pddl.scene/2", "scene/1"])
def test_wrong_schema(schema):
    d = scene_dict()
    if schema is None:
        del d["schema"]
    else:
        d["schema"] = schema
    err = expect(InputError, d, "schema")
    assert SCENE_SCHEMA in err.fix


@pytest.mark.parametrize("key,field", [("name", "name"), ("types", "types"), ("robot", "robot")])
def test_missing_top_level_keys(key, field):
    d = scene_dict()
    del d[key]
    expect(InputError, d, field)


def test_structural_errors():
    expect(InputError, [1, 2], "")
    d = scene_dict(); d["types"] = "can"
    expect(InputError, d, "types")
    d = scene_dict(); d["robot"] = {}
    expect(InputError, d, "robot.model")
    d = scene_dict(); del d["fixed"][0]["pose"]
    expect(InputError, d, "fixed[0].pose")
    d = scene_dict(); del d["movable"][1]["shape"]
    expect(InputError, d, "movable[1].shape")
    d = scene_dict(); d["movable"][1]["shape"] = {"kind": "box"}
    expect(InputError, d, "movable[1].shape.size")
    d = scene_dict(); d["movable"][0] = "can-1"
    expect(InputError, d, "movable[0]")
    d = scene_dict(); d["frames"][0] = {"name": "goal"}
    expect(InputError, d, "frames[0]")
    d = scene_dict(); d["fixed"][0]["pose"] = [0, 0, 0]
    expect(InputError, d, "fixed[0].pose")
    d = scene_dict(); d["fixed"][0]["pose"] = {"position": 3}
    expect(InputError, d, "fixed[0].pose")


@pytest.mark.parametrize("axis,order,field", [("w", 0, "movable[1].symmetry_axis"),
                                              ("x", 1, "movable[1].symmetry_order"),
                                              ("x", -2, "movable[1].symmetry_order"),
                                              ("x", 2.5, "movable[1].symmetry_order"),
                                              ("x", "two", "movable[1].symmetry_order")])
def test_bad_symmetry(axis, order, field):
    d = scene_dict()
    d["movable"][1]["symmetry_axis"] = axis
    d["movable"][1]["symmetry_order"] = order
    expect(InputError, d, field)


def test_source_appears_in_message():
    d = scene_dict()
    d["movable"][1]["type"] = "block"
    err = expect(UnknownTypeError, d, "movable[1].type", source="x.yaml")
    assert err.source == "x.yaml"
    assert str(err).startswith("x.yaml: movable[1].type: ")
    # without a source the message starts with the field
    err = expect(UnknownTypeError, d, "movable[1].type")
    assert err.source is None
    assert str(err).startswith("movable[1].type: ")


def test_source_on_nested_and_schema_errors():
    d = scene_dict()
    d["fixed"][0]["pose"]["position"][0] = float("nan")
    err = expect(NonFiniteError, d, "fixed[0].pose.position", source="scenes/kitchen.yaml")
    assert "scenes/kitchen.yaml" in str(err)
    d = scene_dict()
    d["schema"] = "old"
    assert "x.yaml" in str(expect(InputError, d, "schema", source="x.yaml"))


def test_direct_construction_errors():
    box = Box((0.1, 0.1, 0.1))
    with pytest.raises(UnknownTypeError) as info:
        Scene("s", ("block",), (), (ObjectSpec("a", "block", box), ObjectSpec("b", "can", box)), RobotSpec("panda"))
    assert info.value.field == "movable[1].type"
    with pytest.raises(DuplicateNameError) as info:
        Scene("s", ("block",), (), (ObjectSpec("a", "block", box), ObjectSpec("a", "block", box)),
              RobotSpec("panda"))
    assert info.value.field == "movable[1].name"
    with pytest.raises(DuplicateNameError) as info:
        Scene("s", ("block", "block"), (), (), RobotSpec("panda"))
    assert info.value.field == "types[1]"
    with pytest.raises(PddlNameError) as info:
        ObjectSpec("Can 1", "block", box)
    assert info.value.field == "name"


# ----------------------------------------------------------------------------- WorldState
@pytest.fixture
def scene() -> Scene:
    return Scene.from_dict(scene_dict())


def good_state() -> WorldState:
    return WorldState({"plank_2": Pose((0.1, 0, 0.004)), "can-1": Pose((0.3, 0, 0.075))},
                      (0.0, 0.1, -0.2), {"left": None})


def test_world_state_valid(scene):
    s = good_state()
    s.validate_for(scene)
    assert list(s.poses) == ["can-1", "plank_2"]  # sorted
    np.testing.assert_array_equal(s.q, [0.0, 0.1, -0.2])
    assert s.joints == (0.0, 0.1, -0.2)
    assert s == good_state()
    assert s != good_state().with_joints([0, 0, 0])


def test_validate_for_unknown_body(scene):
    s = good_state().with_pose("ghost", Pose())
    with pytest.raises(InputError) as info:
        s.validate_for(scene)
    assert info.value.field == "poses.ghost"
    # a fixed body is not movable either
    with pytest.raises(InputError) as info:
        good_state().with_pose("table", Pose()).validate_for(scene)
    assert info.value.field == "poses.table"


def test_validate_for_missing_pose(scene):
    s = WorldState({"can-1": Pose()}, (0.0,))
    with pytest.raises(InputError) as info:
        s.validate_for(scene)
    assert info.value.field == "poses"
    assert "plank_2" in info.value.problem


def test_validate_for_held_not_movable(scene):
    for obj in ("table", "ghost"):
        with pytest.raises(InputError) as info:
            good_state().with_held("left", obj).validate_for(scene)
        assert info.value.field == "held.left"
    good_state().with_held("left", "can-1").validate_for(scene)


@pytest.mark.parametrize("joints,index", [((0.0, float("nan"), 0.0), 1), ((float("inf"),), 0),
                                          ((0, 0, 0, float("-inf")), 3)])
def test_non_finite_joint(joints, index):
    with pytest.raises(NonFiniteError) as info:
        WorldState({}, joints)
    assert info.value.field == f"joints[{index}]"


def test_non_numeric_joints_are_input_errors():
    with pytest.raises(InputError) as info:
        WorldState({}, ("a", "b"))
    assert info.value.field == "joints"


def test_pose_values_must_be_poses():
    with pytest.raises(InputError) as info:
        WorldState({"can-1": [0, 0, 0, 0, 0, 0, 1]}, ())
    assert info.value.field == "poses.can-1"


def test_with_pose_and_with_held_return_copies():
    s = good_state()
    before_poses, before_held = dict(s.poses), dict(s.held)
    p = Pose((9, 9, 9))
    s2 = s.with_pose("can-1", p)
    assert s2 is not s
    assert s2.poses["can-1"] == p
    assert s.poses == before_poses  # original unchanged
    assert s2.poses["plank_2"] == s.poses["plank_2"]
    s3 = s.with_held("left", "can-1")
    assert s3.held == {"left": "can-1"}
    assert s.held == before_held
    s4 = s3.with_held("right", None)
    assert s4.held == {"left": "can-1", "right": None}
    assert s3.held == {"left": "can-1"}
    s5 = s.with_joints(np.array([1.0, 2.0, 3.0]))
    assert s5.joints == (1.0, 2.0, 3.0) and s.joints == (0.0, 0.1, -0.2)


def test_world_state_copies_its_inputs():
    poses = {"can-1": Pose()}
    held = {"left": None}
    s = WorldState(poses, [0.5], held)
    poses["can-1"] = Pose((1, 1, 1))
    held["left"] = "can-1"
    assert s.poses["can-1"] == Pose()
    assert s.held == {"left": None}


def test_pddl_keywords_are_refused_as_names_because_writers_would_rename_them():
    from lamp_pddl.errors import PddlNameError
    from lamp_pddl.scene import check_pddl_name
    for word in ("goal", "init", "objects", "types", "domain"):
        with pytest.raises(PddlNameError):
            check_pddl_name(word, "type")
    assert check_pddl_name("loc", "type") == "loc"
