"""A reader that stops early (`lamp-pddl problem keva --list | head -1`) is not an error."""
import subprocess
import sys


def test_closed_stdout_gives_no_traceback():
    proc = subprocess.Popen([sys.executable, "-m", "lamp_pddl", "problem", "keva", "--list"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, bufsize=0)
    proc.stdout.close()  # before the child (still importing) writes anything: its writes hit EPIPE
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 0
    assert "Traceback" not in err
