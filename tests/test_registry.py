"""Unit tests of lamp_pddl.registry and of the package's import hygiene."""
from __future__ import annotations

import collections
import json
import os.path
import subprocess
import sys

import pytest

from lamp_pddl.errors import LampError, UnknownBackendError
from lamp_pddl.registry import BACKENDS, Registry

GROUP = "lamp_pddl.tests.no_such_group"  # no entry points: the registry holds only what we give it


def make_registry(builtin=None) -> Registry:
    return Registry(GROUP, dict(builtin or {}), "widget")


def test_register_and_get_a_callable():
    reg = make_registry()

    def factory(**kw):
        return ("made", kw)

    reg.register("thing", factory)
    assert reg.get("thing") is factory
    assert reg.get("thing")(a=1) == ("made", {"a": 1})
    assert reg.names() == ["thing"]


def test_register_and_get_a_module_attr_string():
    reg = make_registry()
    reg.register("odict", "collections:OrderedDict")
    assert reg.get("odict") is collections.OrderedDict
    assert reg.get("odict") is collections.OrderedDict  # cached after the first import
    reg.register("join", "os.path:join")
    assert reg.get("join") is os.path.join


def test_dotted_attribute_path():
    reg = make_registry({"dumps": "json:JSONEncoder.encode"})
    assert reg.get("dumps") is json.JSONEncoder.encode


def test_builtin_entries_are_lazy():
    # a builtin naming a module that does not exist is fine until it is asked for
    reg = make_registry({"ghost": "lamp_pddl_no_such_module:Thing"})
    assert reg.names() == ["ghost"]
    with pytest.raises(ModuleNotFoundError):
        reg.get("ghost")


def test_unknown_name_lists_registered_ones():
    reg = make_registry({"beta": "collections:deque"})
    reg.register("alpha", dict)
    with pytest.raises(UnknownBackendError) as info:
        reg.get("gamma")
    msg = str(info.value)
    assert "'gamma'" in msg
    assert "alpha, beta" in msg
    assert GROUP in msg
    assert "widget" in msg
    # it is a KeyError and a LampError; str() is not re-quoted by KeyError
    assert isinstance(info.value, KeyError) and isinstance(info.value, LampError)
    assert not msg.startswith('"')


def test_unknown_name_in_empty_registry():
    with pytest.raises(UnknownBackendError) as info:
        make_registry().get("x")
    assert "none" in str(info.value)


def test_duplicate_register_without_replace():
    reg = make_registry()
    reg.register("a", dict)
    with pytest.raises(ValueError) as info:
        reg.register("a", list)
    assert "replace=True" in str(info.value)
    assert reg.get("a") is dict  # unchanged
    reg.register("a", list, replace=True)
    assert reg.get("a") is list


def test_duplicate_of_builtin_without_replace():
    reg = make_registry({"b": "collections:deque"})
    with pytest.raises(ValueError):
        reg.register("b", dict)


def test_backends_names_contain_pinocchio():
    names = BACKENDS.names()
    assert "pinocchio" in names
    assert names == sorted(names)
    assert BACKENDS.group == "lamp_pddl.backends"


HEAVY = ("pinocchio", "coal", "ompl", "hppfcl")


def heavy_modules_after(imports: str) -> list[str]:
    """Simulator modules in sys.modules of a fresh interpreter after running ``imports``."""
    code = (
        "import sys, json\n"
        f"{imports}\n"
        f"print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in {HEAVY!r})))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_import_does_not_load_simulators():
    assert heavy_modules_after("import lamp_pddl") == []
    # nor do the pure-Python modules, nor listing the registered backends
    assert heavy_modules_after(
        "import lamp_pddl.registry, lamp_pddl.support, lamp_pddl.geometry, lamp_pddl.scene\n"
        "lamp_pddl.registry.BACKENDS.names()") == []


def test_the_import_probe_detects_a_simulator():
    # the same probe sees pinocchio when it is imported, so the test above can fail
    assert "pinocchio" in heavy_modules_after("import lamp_pddl, pinocchio")
