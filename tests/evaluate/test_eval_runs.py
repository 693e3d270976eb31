"""A tiny real evaluation (packing, one seed, two tasks): learn, solve with FD and OMPL, validate, resume."""
import json
import shutil
import signal
import subprocess
import sys
import time

import pytest

from lamp_pddl.cli.main import main
from lamp_pddl.dataset import Dataset
from lamp_pddl.errors import InputError
from lamp_pddl.evaluate.records import read_runs
from lamp_pddl.evaluate.runs import EvalConfig, _model_record, learn_one, sample_demos, solve_one
from lamp_pddl.provenance import code_digest

from eval_rows import row

TASKS = "pack1_layout0,pack2_layout0"


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    out = tmp_path_factory.mktemp("eval") / "packing"
    args = ["evaluate", "packing", "-o", str(out), "--demos", "20", "--seeds", "1", "--tasks", TASKS,
            "--pool-size", "24", "--timeout", "60", "--jobs", "2", "--quiet"]
    assert main(args) == 0
    return out, args


def test_every_solve_is_recorded_validated_and_summarised(results):
    out, _ = results
    rows = sorted(read_runs(out / "runs.jsonl"), key=lambda r: (r["model"], r["task"]))
    assert [(r["model"], r["demos"], r["task"]) for r in rows] == [
        ("expert", None, "pack1_layout0"), ("expert", None, "pack2_layout0"),
        ("learned", 20, "pack1_layout0"), ("learned", 20, "pack2_layout0")]
    for r in rows:
        assert r["status"] == "solved" and r["valid"] is True and r["success"] is True, r
        where = out / "solves" / ("expert/s0" if r["model"] == "expert" else "learned/n20_s0") / r["task"]
        assert (where / "trajectory.npz").is_file() and (where / "plan.txt").read_text().strip()
    learned = [r for r in rows if r["model"] == "learned"]
    assert all(r["train_objects"] == 1 and 0 < r["successful_demos"] <= 20 for r in learned)
    record = json.loads((out / "models" / "n20_s0.json").read_text())
    assert record["demo_ids"] == sample_demos(list(range(24)), 20, 0) and record["error"] is None
    # every row names the code that solved it (and a learned row the code that learned its model)
    assert {r["code"] for r in rows} == {code_digest()} == {record["code"]}
    assert {r["learned_with"] for r in learned} == {code_digest()}
    # the share each solve gave reach-first (the default: 1 learned, 0 for the hand-written model)
    assert [r["reach_first"] for r in rows] == [0.0, 0.0, 1.0, 1.0]
    assert (out / "models" / "n20_s0" / "domain.pddl").is_file()
    summary = (out / "summary.md").read_text()
    assert "| learned | 20 (" in summary and "| pack2_layout0 | 2 | 1/1 | 1/1 |" in summary
    assert "| 20 | 1 | 2 | 2.0x ± 0.0 | 2.0x |" in summary  # generalization: 2 cans solved, 1 per demo
    assert f"| learned | 20 | {code_digest()} | {code_digest()} | 2 |" in summary
    assert f"| expert | - | {code_digest()} | - | 2 |" in summary
    assert sorted(p.name for p in (out / "figures").iterdir()) == sorted(
        f"{n}.{e}" for n in ("generalization", "success_vs_demos", "time_vs_objects") for e in ("png", "svg"))


def test_a_rerun_resumes_and_only_adds_what_is_missing(results):
    out, args = results
    before = (out / "runs.jsonl").read_bytes()
    assert main(args) == 0
    assert (out / "runs.jsonl").read_bytes() == before
    more = list(args)
    more[more.index("--tasks") + 1] = TASKS + ",pack1_layout1"
    assert main(more) == 0
    added = read_runs(out / "runs.jsonl")[4:]
    assert sorted((r["model"], r["task"]) for r in added) == [("expert", "pack1_layout1"), ("learned", "pack1_layout1")]
    assert (out / "runs.jsonl").read_bytes().startswith(before)


def test_a_model_learned_under_an_older_model_schema_is_learned_again(results, tmp_path):
    out, _ = results
    models = tmp_path / "models"
    shutil.copytree(out / "models", models)
    assert _model_record(models, 20, 0)["error"] is None
    path = models / "n20_s0" / "model.json"
    model = json.loads(path.read_text())
    path.write_text(json.dumps({**model, "schema": "lamp_pddl.model/1"}))  # regions folded another way
    assert _model_record(models, 20, 0) is None


def test_a_resume_with_another_timeout_is_refused(results, capsys):
    out, args = results
    other = list(args)
    other[other.index("--timeout") + 1] = "30"
    assert main(other) == 2
    err = capsys.readouterr().err
    assert "config.json" in err and "timeout" in err and "new results directory" in err


def test_a_config_written_before_reach_first_resumes_only_with_it_off(results, tmp_path, capsys):
    out, args = results
    copy = tmp_path / "old"
    shutil.copytree(out, copy)
    config = json.loads((copy / "config.json").read_text())
    assert config.pop("reach_first") is None  # the default: each model's own (1 learned, 0 expert)
    (copy / "config.json").write_text(json.dumps(config))
    again = list(args)
    again[again.index("-o") + 1] = str(copy)
    assert main(again) == 2  # such a directory was evaluated with it off: the default now differs
    err = capsys.readouterr().err
    assert "evaluated with reach_first 0.0, not None" in err and "--reach-first 0.0" in err
    assert main(again + ["--reach-first", "0"]) == 0  # nothing missing, nothing solved


def test_sigterm_stops_an_evaluation_with_its_workers_and_keeps_its_rows(results, tmp_path, marked_processes):
    # `pkill` on an evaluation used to kill the main process only: its joblib workers and their
    # Fast Downward searches ran on, orphaned, writing into the results directory
    out, args = results
    copy = tmp_path / "packing"
    shutil.copytree(out, copy)
    before = read_runs(copy / "runs.jsonl")
    more = list(args)
    more[more.index("-o") + 1] = str(copy)
    more[more.index("--tasks") + 1] = "pack3_layout0,pack3_layout1,pack3_layout2,pack3_layout3,pack2_layout1"
    proc = subprocess.Popen([sys.executable, "-m", "lamp_pddl", *more], stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60  # the workers start solving at once: the model is learned
        while not any("LokyProcess" in p for p in marked_processes()) and time.monotonic() < deadline:
            time.sleep(0.2)
        time.sleep(3.0)  # into the solves: planning, motion planning
        assert proc.poll() is None, "the evaluation ended before it could be interrupted"
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == 128 + signal.SIGTERM and "interrupted by SIGTERM" in err, err
    assert marked_processes(within=5) == []
    rows = read_runs(copy / "runs.jsonl")
    assert rows[:len(before)] == before
    assert len((copy / "runs.jsonl").read_text().splitlines()) == len(rows)  # no torn line


def test_a_sample_without_a_successful_demo_is_recorded_as_learn_failed(results, tmp_path):
    out, _ = results
    pool = out / "pool"
    ds = Dataset.open(pool)
    failed = {i for i in ds.demo_ids() if not ds.read_demo(i).success}
    seed = next(s for s in range(100) if sample_demos(ds.demo_ids(), 1, s)[0] in failed)
    rec = learn_one(str(pool), str(tmp_path), 1, seed)
    assert rec["error"] and "none of the 1 demos is successful" in rec["error"]
    row = solve_one(EvalConfig("packing"), str(tmp_path), "learned", 1, seed, "pack1_layout0", rec)
    assert row["status"] == "learn_failed" and row["success"] is False and row["train_objects"] == 1


def test_demo_samples_are_nested_over_counts_and_differ_by_seed():
    ids = list(range(100))
    a40, a80 = sample_demos(ids, 40, 0), sample_demos(ids, 80, 0)
    assert set(a40) <= set(a80) and a40 == sorted(a40) and len(set(a80)) == 80
    assert sample_demos(ids, 40, 1) != a40 and sample_demos(ids, 40, 0) == a40


def test_bad_settings_are_named():
    with pytest.raises(InputError, match="no test task 'nosuch'"):
        EvalConfig("packing", tasks=("nosuch",)).check()
    with pytest.raises(InputError, match="--pool-size: 50 is below the largest demo count 200"):
        EvalConfig("packing", pool_size=50).check()
    with pytest.raises(InputError, match="--demos"):
        EvalConfig("packing", demos=(0,)).check()
    with pytest.raises(InputError, match="--jobs"):
        EvalConfig("packing", jobs=0).check()
    with pytest.raises(InputError, match="--no-learned: leaves nothing to evaluate: --no-expert skips"):
        EvalConfig("packing", learned=False, expert=False).check()


def test_no_learned_solves_only_the_expert_rows_and_reads_no_demos(tmp_path):
    out = tmp_path / "expert_only"
    assert main(["evaluate", "packing", "-o", str(out), "--seeds", "1", "--tasks", "pack1_layout0",
                 "--timeout", "60", "--no-learned", "--quiet"]) == 0
    rows = read_runs(out / "runs.jsonl")
    assert [(r["model"], r["task"], r["status"]) for r in rows] == [("expert", "pack1_layout0", "solved")]
    assert not (out / "pool").exists() and not (out / "models").exists()


def test_a_bad_demo_list_on_the_command_line_is_named(tmp_path, capsys):
    assert main(["evaluate", "packing", "-o", str(tmp_path / "r"), "--demos", "40,x"]) == 2
    assert "--demos: '40,x' is not a comma-separated list of integers" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_a_domain_without_an_expert_model_gets_learned_rows_only(monkeypatch, tmp_path):
    from lamp_pddl.evaluate import runs

    assert all(runs.has_expert(d) for d in ("cafe", "dinner", "jenga", "keva", "packing"))
    # a plugin's domain may come without one: jenga, as if its expert directory were missing
    import lamp_pddl.expert as expert
    from lamp_pddl.errors import InputError

    def no_jenga(domain, real=expert.expert_dir):
        if domain == "jenga":
            raise InputError("domain", "no expert", "write one")
        return real(domain)

    monkeypatch.setattr(expert, "expert_dir", no_jenga)
    assert not runs.has_expert("jenga") and runs.has_expert("packing")
    seen = []
    def fake_run(cfg, out, pending, rows, show, quiet):  # what would be solved, without solving it
        seen.extend(pending)
        rows.append(row(domain="jenga", demos=5, task="arch_3"))

    monkeypatch.setattr(runs, "_run", fake_run)
    runs.evaluate(EvalConfig("jenga", demos=(5,), seeds=1, tasks=("arch_3",)), tmp_path / "jenga")
    assert seen == [(("learned", 5, 0), "arch_3")]
    assert "No expert rows" in (tmp_path / "jenga" / "summary.md").read_text()
