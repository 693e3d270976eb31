"""`lamp-pddl problem`: listing, writing, and the checked-in problems/ files are current."""
from pathlib import Path

import pytest

from lamp_pddl.cli.main import main
from lamp_pddl.domains import get_domain
from lamp_pddl.task import Task

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = sorted(p.name for p in (ROOT / "problems").iterdir() if p.is_dir())


def test_list_and_write(tmp_path, capsys):
    assert main(["problem", "packing", "--list"]) == 0
    assert "pack4_layout0" in capsys.readouterr().out
    assert main(["problem", "packing", "pack2_layout1", "-o", str(tmp_path / "t.yaml")]) == 0
    assert Task.load(tmp_path / "t.yaml").name == "pack2_layout1"
    assert main(["problem", "packing", "nope", "-o", str(tmp_path / "x.yaml")]) == 2


def test_missing_name_says_how_to_list(capsys):
    assert main(["problem", "packing"]) == 2
    err = capsys.readouterr().err
    assert "NAME" in err and "lamp-pddl problem packing --list" in err and "None" not in err


@pytest.mark.parametrize("domain", SHIPPED)
def test_shipped_problems_match_their_generators(domain, tmp_path):
    """problems/<domain>/ is regenerated with `lamp-pddl problem DOMAIN all -o problems/DOMAIN`."""
    builders = get_domain(domain).test_tasks()
    shipped = sorted((ROOT / "problems" / domain).glob("*.yaml"))
    assert [p.stem for p in shipped] == sorted(builders)
    for path in shipped:
        fresh = builders[path.stem]().save(tmp_path / path.name)
        assert fresh.read_bytes() == path.read_bytes(), f"{path} is stale: regenerate it"
