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


def test_read_npz_says_what_a_foreign_or_empty_file_is(tmp_path):
    import numpy as np

    from lamp_pddl.files import read_npz

    good = tmp_path / "good.npz"
    np.savez(good, a=np.arange(3))
    assert list(read_npz(good, "regenerate it")["a"]) == [0, 1, 2]
    (tmp_path / "text.npz").write_text("garbage\n")
    with pytest.raises(InputError) as info:
        read_npz(tmp_path / "text.npz", "regenerate it")
    # numpy alone would call this "pickled (object) data"
    assert "not an .npz archive" in str(info.value) and "pickle" not in str(info.value)
    assert str(info.value).startswith(f"{tmp_path / 'text.npz'}: not an .npz")
    (tmp_path / "empty.npz").write_bytes(b"")
    with pytest.raises(InputError, match="empty .fix: regenerate it"):
        read_npz(tmp_path / "empty.npz", "regenerate it")
    (tmp_path / "cut.npz").write_bytes(good.read_bytes()[:40])
    with pytest.raises(InputError, match="not a readable .npz"):
        read_npz(tmp_path / "cut.npz", "regenerate it")
    with pytest.raises(InputError, match="file not found"):
        read_npz(tmp_path / "none.npz", "regenerate it")


def test_an_error_without_a_field_names_only_the_file():
    assert str(InputError("", "file not found", "check the path", "a.npz")) == "a.npz: file not found (fix: check the path)"
    assert str(InputError("x.y", "bad", "fix it", "a.yaml")) == "a.yaml: x.y: bad (fix: fix it)"
