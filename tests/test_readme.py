"""The README's Python examples and the scripts in examples/ run as written."""
import re
import runpy
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def _blocks(lang):
    return re.findall(rf"```{lang}\n(.*?)```", README, flags=re.S)


@pytest.mark.parametrize("code", _blocks("python"))
def test_readme_python_blocks_run(code):
    exec(compile(code, "README.md", "exec"), {"__name__": "__readme__"})


def test_readme_commands_match_ci():
    bash = _blocks("bash")
    setup, tests = bash[0].strip(), bash[1].strip()
    ci = (ROOT / ".ci" / "run").read_text()
    assert setup in ci and tests in ci, "the README's two commands must be what .ci/run runs"


@pytest.mark.parametrize("script", sorted((ROOT / "examples").glob("*.py")), ids=lambda p: p.name)
def test_examples_run(script):
    subprocess.run([sys.executable, str(script)], check=True, timeout=300, cwd=ROOT)


def test_example_result_is_checked():
    result = runpy.run_path(str(ROOT / "examples" / "plan_and_carry.py"))["main"]()
    assert result["supporters"] == ("table",)
    assert abs(result["can"].position[1] + 0.25) < 0.01
