"""The lamp-pddl command line: version, backend listing, self-checks, error exit codes."""
import json
import signal
import subprocess
import sys

import lamp_pddl
from lamp_pddl.cli.main import main


def test_version(capsys):
    try:
        main(["--version"])
    except SystemExit as exc:
        assert exc.code == 0
    assert lamp_pddl.__version__ in capsys.readouterr().out


def test_backends_lists_robots(capsys):
    assert main(["backends", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert {"backend": "pinocchio", "robots": "free_gripper, panda, tiago"} in rows


def test_check_backend_passes_for_one_robot(capsys):
    assert main(["check-backend", "--robot", "panda"]) == 0
    out = capsys.readouterr().out
    assert "FAIL" not in out and "6 passed, 0 failed" in out


def test_check_backend_unknown_robot_is_an_error(capsys):
    assert main(["check-backend", "--robot", "r2d2"]) == 2
    assert "no robot 'r2d2'" in capsys.readouterr().err


def test_console_script_runs_as_module():
    out = subprocess.run([sys.executable, "-m", "lamp_pddl", "backends"], capture_output=True, text=True,
                         timeout=120, check=True).stdout
    assert "pinocchio" in out


def test_main_catches_sigterm_only_while_it_runs_and_names_the_signal(capsys, monkeypatch):
    from lamp_pddl.cli import main as cli

    before = signal.getsignal(signal.SIGTERM)

    def interrupted(args):  # as if SIGTERM arrived during a command
        assert signal.getsignal(signal.SIGTERM) is cli._raise_terminated
        signal.raise_signal(signal.SIGTERM)

    monkeypatch.setattr(cli, "_cmd_backends", interrupted)
    assert main(["backends"]) == 128 + signal.SIGTERM
    assert "interrupted by SIGTERM" in capsys.readouterr().err
    assert signal.getsignal(signal.SIGTERM) is before
