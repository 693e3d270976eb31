"""Dataset format: round trip, schema checks, and clear errors for broken files."""
import json

import numpy as np
import pytest

from lamp_pddl import Box, Cylinder, FixedObject, ObjectSpec, Pose, RobotSpec, Scene, WorldState
from lamp_pddl.dataset import DATASET_SCHEMA, Dataset, Manifest, Trajectory
from lamp_pddl.errors import InputError


def _scene():
    table = FixedObject(ObjectSpec("table", "table", Box((0.9, 0.9, 0.05))), Pose((0.5, 0, -0.025)))
    cans = tuple(ObjectSpec(f"can{i}", "can", Cylinder(0.0325, 0.15), "z") for i in (1, 2))
    return Scene("s", ("table", "can"), (table,), cans, RobotSpec("free_gripper"))


def _manifest():
    return Manifest("packing", "free_gripper", "pinocchio", _scene(), ("x", "y", "z", "yaw", "pitch", "roll"),
                    ("linear",) * 3 + ("revolute",) * 3, ("gripper",), ("gripper",),
                    {"max_joint_step": 0.02, "max_linear_step": 0.01, "max_gripper_step": 0.01}, 0, "test")


def _traj(n=5, success=True):
    states, links = [], []
    for t in range(n):
        poses = {"can1": Pose((0.4, 0.0, 0.075)), "can2": Pose((0.5, 0.1 + 0.001 * t, 0.075))}
        held = {"gripper": "can2" if t >= 2 else None}
        states.append(WorldState(poses, (0.1 * t, 0, 0.5, 0, 0, 3.14), held))
        links.append({"gripper": Pose((0.1 * t, 0, 0.5))})
    return Trajectory.from_states(states, links, success, {"note": "synthetic"})


def test_round_trip(tmp_path):
    ds = Dataset.create(tmp_path / "d", _manifest())
    tr = _traj()
    ds.write_demo(3, tr)
    again = Dataset.open(tmp_path / "d")
    assert again.manifest == _manifest()
    assert again.demo_ids() == [3]
    assert again.read_demo(3) == tr
    assert tr.state(4).held == {"gripper": "can2"} and tr.state(0).held == {"gripper": None}


def test_files_have_no_pickles_and_name_no_actions(tmp_path):
    ds = Dataset.create(tmp_path / "d", _manifest())
    ds.write_demo(0, _traj())
    with np.load(ds.demo_path(0), allow_pickle=False) as z:
        assert set(z.files) == {"schema", "bodies", "links", "grippers", "poses", "link_poses", "joints", "held",
                                "success", "meta"}
        assert all(z[k].dtype != object for k in z.files)


def test_create_refuses_a_different_existing_dataset(tmp_path):
    Dataset.create(tmp_path / "d", _manifest())
    Dataset.create(tmp_path / "d", _manifest())  # identical: re-open for resuming
    other = Manifest(**{**_manifest().__dict__, "seed": 1})
    with pytest.raises(InputError, match="different dataset"):
        Dataset.create(tmp_path / "d", other)


def test_truncated_npz_is_a_clear_error(tmp_path):
    ds = Dataset.create(tmp_path / "d", _manifest())
    path = ds.write_demo(0, _traj())
    path.write_bytes(path.read_bytes()[:100])
    with pytest.raises(InputError, match="truncated or corrupt") as info:
        ds.read_demo(0)
    assert str(path) in str(info.value)


def test_nan_pose_and_bad_quaternion_name_the_step(tmp_path):
    tr = _traj()
    poses = tr.poses.copy()
    poses[2, 0, 1] = np.nan
    with pytest.raises(InputError) as info:
        Trajectory(tr.bodies, tr.links, tr.grippers, poses, tr.link_poses, tr.joints, tr.held, True)
    assert info.value.field == "poses[2]"
    poses = tr.poses.copy()
    poses[1, 1, 6] = 0.5
    with pytest.raises(InputError, match="quaternion norm") as info:
        Trajectory(tr.bodies, tr.links, tr.grippers, poses, tr.link_poses, tr.joints, tr.held, True)
    assert info.value.field == "poses[1]"


def test_unknown_body_and_wrong_schema(tmp_path):
    ds = Dataset.create(tmp_path / "d", _manifest())
    tr = _traj()
    alien = Trajectory(("can1", "ufo"), tr.links, tr.grippers, tr.poses, tr.link_poses, tr.joints, tr.held, True)
    with pytest.raises(InputError, match="bodies"):
        ds.write_demo(0, alien)
    ds.demo_path(1).write_bytes(alien.to_npz_bytes())
    with pytest.raises(InputError, match="unknown or missing bodies"):
        ds.read_demo(1)
    manifest = json.loads((tmp_path / "d" / "manifest.json").read_text())
    manifest["schema"] = "lamp_pddl.dataset/0"
    (tmp_path / "d" / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(InputError, match="unsupported dataset schema"):
        Dataset.open(tmp_path / "d")
    assert DATASET_SCHEMA.endswith("/1")


def test_held_index_out_of_range():
    tr = _traj()
    held = tr.held.copy()
    held[0, 0] = 7
    with pytest.raises(InputError, match="out of range") as info:
        Trajectory(tr.bodies, tr.links, tr.grippers, tr.poses, tr.link_poses, tr.joints, held, True)
    assert info.value.field == "held[0]"


def test_states_are_state_of_every_step_and_a_bad_pose_is_still_named():
    traj = _traj(6)
    traj.poses[:, 1, 3:] = [0.0, 0.0, 0.6, -0.8]  # w < 0 and a norm of 1: flipped to w >= 0
    traj.poses[:, 0, 3:] *= 2.0  # not unit: normalised
    assert list(traj.states()) == [traj.state(t) for t in range(traj.n_steps)]
    assert all(type(x) is float for s in traj.states() for p in s.poses.values() for x in p.quaternion)
    traj.poses[3, 0, 0] = np.nan
    states = traj.states()
    with pytest.raises(InputError, match="position"):
        list(states)
