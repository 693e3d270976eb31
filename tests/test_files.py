"""Scene files: YAML/JSON round trip, clear errors, atomic writes that never lose old data."""
import os

import pytest

from lamp_pddl import Box, Cylinder, FixedObject, ObjectSpec, Pose, RobotSpec, Scene
from lamp_pddl.errors import InputError, NonFiniteError
from lamp_pddl.files import load_scene, read_mapping, save_scene, write_atomic


def _scene():
    table = FixedObject(ObjectSpec("table", "table", Box((0.9, 0.9, 0.05))), Pose((0.5, 0, -0.025)))
    can = ObjectSpec("can1", "can", Cylinder(0.0325, 0.15), symmetry_axis="z")
    return Scene("s", ("table", "can"), (table,), (can,), RobotSpec("panda"), (("goal1", Pose((0.4, 0.2, 0.0))),))


@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_round_trip(tmp_path, suffix):
    path = save_scene(_scene(), tmp_path / f"scene{suffix}")
    assert load_scene(path) == _scene()


def test_bad_values_name_file_and_field(tmp_path):
    path = save_scene(_scene(), tmp_path / "scene.yaml")
    path.write_text(path.read_text().replace("- 0.9\n", "- .nan\n", 1))
    with pytest.raises(NonFiniteError) as info:
        load_scene(path)
    assert str(path) in str(info.value) and info.value.field == "fixed[0].shape.size"


def test_syntax_error_and_missing_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(InputError, match="not valid YAML"):
        read_mapping(bad)
    with pytest.raises(InputError, match="file not found"):
        read_mapping(tmp_path / "missing.yaml")
    bad.write_text("- a list\n")
    with pytest.raises(InputError, match="mapping"):
        read_mapping(bad)
    binary = tmp_path / "trajectory.yaml"  # e.g. the arguments of `validate` swapped
    binary.write_bytes(b"PK\x03\x04\xa9\xff binary")
    with pytest.raises(InputError, match="not a text file") as info:
        read_mapping(binary)
    assert str(binary) in str(info.value) and "order of the arguments" in str(info.value)


def test_atomic_write_keeps_old_file_on_failure(tmp_path, monkeypatch):
    target = tmp_path / "out.txt"
    write_atomic(target, "old")

    def boom(*_):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        write_atomic(target, "new")
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.txt"]
