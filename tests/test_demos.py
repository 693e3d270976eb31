"""`lamp-pddl demos` / `inspect`: determinism across job counts, resumability, validity."""
import json

import pytest

from lamp_pddl.cli.main import main
from lamp_pddl.dataset import Dataset
from lamp_pddl.registry import create_backend
from lamp_pddl.task import Task
from lamp_pddl.validate import validate_trajectory


def _files(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def datasets(tmp_path_factory):
    a, b = tmp_path_factory.mktemp("a") / "ds", tmp_path_factory.mktemp("b") / "ds"
    assert main(["demos", "packing", "-n", "8", "--seed", "3", "--jobs", "1", "-o", str(a), "--quiet"]) == 0
    assert main(["demos", "packing", "-n", "8", "--seed", "3", "--jobs", "2", "-o", str(b), "--quiet"]) == 0
    return a, b


def test_same_files_whatever_the_job_count(datasets):
    a, b = datasets
    fa, fb = _files(a), _files(b)
    assert fa == fb and len([k for k in fa if k.endswith(".npz")]) == 8


def test_resume_keeps_complete_demos_and_makes_missing_ones(datasets, tmp_path, capsys):
    a, _ = datasets
    import shutil

    c = tmp_path / "ds"
    shutil.copytree(a, c)
    (c / "demos" / "00002.npz").unlink()
    kept = (c / "demos" / "00005.npz").stat().st_mtime_ns
    assert main(["demos", "packing", "-n", "8", "--seed", "3", "-o", str(c), "--json", "--quiet"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["generated"] == 1 and summary["kept"] == 7 and summary["demos"] == 8
    assert (c / "demos" / "00005.npz").stat().st_mtime_ns == kept
    assert _files(c) == _files(a)


def test_another_seed_into_the_same_directory_is_refused(datasets, capsys):
    a, _ = datasets
    assert main(["demos", "packing", "-n", "8", "--seed", "4", "-o", str(a), "--quiet"]) == 2
    assert "different dataset" in capsys.readouterr().err


def test_every_demo_passes_the_validator(datasets):
    a, _ = datasets
    ds = Dataset.open(a)
    backend = create_backend("pinocchio")
    outcomes = []
    for i, traj in ds:
        task = Task.load(ds.task_path(i))
        backend.load(task.scene)
        result = validate_trajectory(backend, traj, task=task if traj.success else None)
        assert result.valid, f"demo {i}: {result}"
        outcomes.append(traj.success)
    assert 0 < sum(outcomes) < len(outcomes)  # some succeed, some are truncated/aborted


def test_inspect(datasets, capsys):
    a, _ = datasets
    assert main(["inspect", str(a), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["domain"] == "packing" and s["demos"] == 8 and s["robot"] == "free_gripper"
    assert main(["inspect", str(a)]) == 0
    assert "8 (" in capsys.readouterr().out


def test_validate_dataset_cli(datasets, capsys):
    a, _ = datasets
    assert main(["validate", "--dataset", str(a), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["demos"] == 8 and report["invalid"] == 0
    assert main(["validate"]) == 2
