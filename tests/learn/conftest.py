"""Packing demos and the model learned from them, made once for every learner test that needs
real labels (generating 40 demos with motion planning takes a while)."""
import pytest

from lamp_pddl.cli.main import main


@pytest.fixture(scope="session")
def packing(tmp_path_factory):
    from lamp_pddl.demos import DemoConfig, generate_dataset

    root = tmp_path_factory.mktemp("packing") / "ds"
    generate_dataset(DemoConfig("packing", 40, seed=3, jobs=2), root, quiet=True)
    return root


@pytest.fixture(scope="session")
def packing_model(packing, tmp_path_factory):
    out = tmp_path_factory.mktemp("model") / "m"
    assert main(["learn", str(packing), "-o", str(out), "--quiet"]) == 0
    return out
