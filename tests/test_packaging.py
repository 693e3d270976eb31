"""Packaging: every Python package folder is installed, under the lamp_pddl namespace only."""
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MAPPING = {"lamp_pddl": "lamp_pddl", "backends": "lamp_pddl.backends", "domains": "lamp_pddl.domains"}


def test_every_package_folder_is_listed_and_namespaced():
    tool = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(tool["packages"])
    assert all(p == "lamp_pddl" or p.startswith("lamp_pddl.") for p in listed)
    found = set()
    for top, name in MAPPING.items():
        for init in (ROOT / top).rglob("__init__.py"):
            rel = init.parent.relative_to(ROOT / top).parts
            found.add(".".join((name, *rel)))
    assert found == listed, f"not installed: {sorted(found - listed)}; missing folders: {sorted(listed - found)}"
