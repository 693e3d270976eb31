"""The solve progress line: what a running solve reports, and the terminal bar that shows it."""
import io
import time
from types import SimpleNamespace

from lamp_pddl.solve.progress import SolveProgress, progress_bar


def test_the_status_names_the_phase_plans_step_and_samples():
    p = SolveProgress()
    assert p.status() == "abstraction"
    p.phase = "refining"
    p.result = SimpleNamespace(plans_tried=2, replans=1)
    p.refiner = SimpleNamespace(at=(11, 148), stats=SimpleNamespace(samples=216))
    assert p.status() == "refining; 2 plans, 1 replans; step 12/148; 216 samples"


def test_the_bar_shows_the_status_while_the_block_runs_and_nothing_when_disabled():
    p = SolveProgress()
    p.phase = "task planning"
    out = io.StringIO()
    with progress_bar(p, 120, True, file=out, interval=0.05):
        time.sleep(0.3)
    assert "solve" in out.getvalue() and "/120 s" in out.getvalue() and "task planning" in out.getvalue()
    quiet = io.StringIO()
    with progress_bar(p, 120, False, file=quiet):
        pass
    assert quiet.getvalue() == ""
