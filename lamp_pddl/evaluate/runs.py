"""``lamp-pddl evaluate``: learn from demo samples of a pool, solve every test task, validate, record.

One results directory per domain::

    config.json            what was evaluated; a resume with a different pool, timeout or planner is refused
    pool/                  the demo pool (unless ``pool`` names another dataset directory)
    models/n40_s0/         the model learned from 40 demos drawn with seed 0 (domain.pddl, model.json, ...)
    models/n40_s0.json     which demos those were, how many succeeded, learning time (or the learning error)
    solves/learned/n40_s0/<task>/, solves/expert/s0/<task>/   each solve's problem.pddl, plan.txt, result.json,
                           trajectory.npz
    runs.jsonl             one line per solve (lamp_pddl.evaluate.records), appended as solves finish
    summary.md, *.png, *.svg   made from runs.jsonl (lamp_pddl.evaluate.summary, .figures)

The demos of (count n, seed s) are the first n of the pool's demo numbers shuffled with seed s,
so one seed's samples are nested (its 40 demos are among its 80) and a curve over demo counts
changes one thing at a time. Every solved trajectory is validated again from the written
``trajectory.npz`` with a fresh backend, as ``lamp-pddl validate`` would: a row's ``success``
is "solved and valid". The hand-written expert model (the baseline rows) does not depend on
demos and is solved once per seed.

Resumable: a rerun skips every solve already in runs.jsonl and every model already written,
so an interrupted evaluation, or one given more demo counts, seeds or tasks, does only what is
missing. Parallel: learning and solving go through joblib (``jobs`` processes); inside
``joblib.parallel_config(backend=...)`` they run on Dask or Ray instead (docs/evaluate.md).
"""
from __future__ import annotations

import json
import os
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from lamp_pddl.errors import InputError, LampError
from lamp_pddl.evaluate.records import SCHEMA, append, model_label, repair, run_key
from lamp_pddl.files import read_mapping, write_atomic

CONFIG_SCHEMA = "lamp_pddl.eval_config/1"
MODEL_SCHEMA = "lamp_pddl.eval_model/1"
FIXED = ("domain", "pool", "pool_size", "pool_seed", "timeout", "k", "topk", "engine", "backend", "reach_first")
"""Config fields that change results: a resume must keep them (demos, seeds, tasks may grow)."""
FIXED_DEFAULTS = {"reach_first": 0.0}
"""What a ``config.json`` written before a field existed meant by it."""


def count_objects(task) -> int:
    """The objects a task is about: its movable bodies except goal markers (as the solver counts)."""
    from lamp_pddl.task import physical_objects

    return len(physical_objects(task.scene))


@dataclass(frozen=True)
class EvalConfig:
    domain: str
    demos: tuple[int, ...] = (40, 80, 120, 160, 200)
    seeds: int = 3
    tasks: tuple[str, ...] | None = None
    """Test task names; None: all of the domain's."""
    pool: str | None = None
    """An existing dataset directory to draw demos from; None: ``<results>/pool``, generated."""
    pool_size: int | None = None
    """Demos in a generated pool; None: twice the largest demo count, so samples differ by seed."""
    pool_seed: int = 0
    timeout: float = 120.0
    k: int = 20
    topk: str = "oneshot"
    engine: str = "fast-downward"
    backend: str = "pinocchio"
    reach_first: float | None = None
    """Share of each solve's time for a first try without the robot's placement relations
    (:mod:`lamp_pddl.solve.reachfirst`); 0: off; None: each model's default (0.5 learned, 0
    expert: :func:`~lamp_pddl.solve.reachfirst.default_share`)."""
    expert: bool = True
    learned: bool = True
    """False: only the expert baseline rows (a changed hand-written model is measured without
    learning and solving every learned model again)."""
    jobs: int = 1

    def check(self) -> None:
        from lamp_pddl.domains import domain_names, get_domain

        if self.domain not in domain_names():
            raise InputError("DOMAIN", f"unknown domain {self.domain!r}", f"use one of {', '.join(domain_names())}")
        if not self.demos or min(self.demos) < 1:
            raise InputError("--demos", f"{list(self.demos)} is not a list of positive counts", "e.g. --demos 40,80")
        if self.seeds < 1:
            raise InputError("--seeds", f"must be at least 1, got {self.seeds}", "e.g. --seeds 3")
        if self.pool_size is not None and self.pool_size < max(self.demos):
            raise InputError("--pool-size", f"{self.pool_size} is below the largest demo count {max(self.demos)}",
                             "give a pool at least as large as --demos asks for")
        if not self.learned and not (self.expert and has_expert(self.domain)):
            why, fix = (f"domain {self.domain} has no expert model", "drop --no-learned") if self.expert \
                else ("--no-expert skips the expert rows too", "drop --no-learned or --no-expert")
            raise InputError("--no-learned", f"leaves nothing to evaluate: {why}", fix)
        if self.jobs == 0 or self.jobs < -1:
            raise InputError("--jobs", f"must be a positive count or -1 (all cores), got {self.jobs}", "e.g. --jobs 2")
        if self.timeout <= 0:
            raise InputError("--timeout", f"must be positive, got {self.timeout}", "e.g. --timeout 120")
        if self.reach_first is not None and not 0.0 <= self.reach_first <= 1.0:
            raise InputError("--reach-first", f"must be a share of the timeout in [0, 1], got {self.reach_first}",
                             "e.g. --reach-first 1 (0: off)")
        known = get_domain(self.domain).test_tasks()
        unknown = [t for t in self.tasks or () if t not in known]
        if unknown:
            raise InputError("--tasks", f"domain {self.domain} has no test task {unknown[0]!r}",
                             f"see `lamp-pddl problem {self.domain} --list`")

    def task_names(self) -> list[str]:
        """The tasks, smallest first (ties by name), so early results cover every size class."""
        from lamp_pddl.domains import get_domain

        builders = get_domain(self.domain).test_tasks()
        names = list(self.tasks) if self.tasks else list(builders)
        sizes = {n: count_objects(builders[n]()) for n in names}
        return sorted(dict.fromkeys(names), key=lambda n: (sizes[n], n))

    def fixed(self) -> dict[str, Any]:
        d = asdict(self)
        d["pool"] = str(Path(self.pool).resolve()) if self.pool else None
        d["pool_size"] = None if self.pool else self.pool_size or 2 * max(self.demos)
        return {k: d[k] for k in FIXED}


def _check_config(cfg: EvalConfig, out: Path) -> None:
    path = out / "config.json"
    fixed = cfg.fixed()
    if path.is_file():
        old = read_mapping(path)
        if old.get("schema") != CONFIG_SCHEMA:
            raise InputError("schema", f"is {old.get('schema')!r}, expected {CONFIG_SCHEMA!r}",
                             "evaluate into a new results directory", str(path))
        changed = [k for k in FIXED if old.get(k, FIXED_DEFAULTS.get(k)) != fixed[k]]
        if changed:
            k = changed[0]
            was = old.get(k, FIXED_DEFAULTS.get(k))
            raise InputError(k, f"this directory was evaluated with {k} {was!r}, not {fixed[k]!r}",
                             f"use the same setting to resume (--{k.replace('_', '-')} {was}), or a new "
                             "results directory", str(path))
    else:
        write_atomic(path, json.dumps({"schema": CONFIG_SCHEMA, **fixed}, indent=2, sort_keys=True) + "\n")


def pool_dir(cfg: EvalConfig, out: Path, quiet: bool = True) -> Path:
    """The demo pool, generated (or completed) under ``out/pool`` unless ``cfg.pool`` names one."""
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.demos import DemoConfig, generate_dataset

    if cfg.pool:
        root = Path(cfg.pool)
        ds = Dataset.open(root)
        if ds.manifest.domain != cfg.domain:
            raise InputError("--pool", f"is a {ds.manifest.domain} dataset, not {cfg.domain}",
                             f"give a {cfg.domain} dataset (lamp-pddl demos {cfg.domain} ...)", str(root))
        if len(ds.demo_ids()) < max(cfg.demos):
            raise InputError("--pool", f"has {len(ds.demo_ids())} demos, fewer than --demos {max(cfg.demos)}",
                             "generate more demos into it or ask for fewer", str(root))
        return root
    root = out / "pool"
    jobs = (os.cpu_count() or 1) if cfg.jobs == -1 else cfg.jobs
    generate_dataset(DemoConfig(cfg.domain, cfg.pool_size or 2 * max(cfg.demos), seed=cfg.pool_seed, jobs=jobs),
                     root, quiet=quiet)
    return root


def sample_demos(ids: list[int], n: int, seed: int) -> list[int]:
    """The first ``n`` of ``ids`` shuffled with ``seed``, in number order (nested over ``n``)."""
    order = np.random.default_rng(seed).permutation(np.array(sorted(ids), dtype=np.int64))
    return sorted(int(i) for i in order[:n])


def learn_one(pool: str, models: str, n: int, seed: int) -> dict[str, Any]:
    """Learn the model of (n, seed) into ``models/n{n}_s{seed}``; returns (and writes) its record."""
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.learn.pipeline import LearnConfig, learn, write_model
    from lamp_pddl.learn.report import render_report
    from lamp_pddl.provenance import code_digest
    from lamp_pddl.task import Task

    ds = Dataset.open(pool)
    ids = sample_demos(ds.demo_ids(), n, seed)
    objects = max(count_objects(Task.load(ds.task_path(i))) for i in ids)
    rec: dict[str, Any] = {"schema": MODEL_SCHEMA, "demos": n, "seed": seed, "demo_ids": ids,
                           "train_objects": objects, "code": code_digest()}
    t0 = time.perf_counter()
    try:
        model, stats = learn(pool, LearnConfig(seed=seed, demo_ids=tuple(ids)))
        write_model(model, Path(models) / f"n{n}_s{seed}", render_report(model, stats))
        rec.update(successful=stats["successful"], actions=len(model.actions), error=None)
    except LampError as exc:  # e.g. a sample without one successful demo: every solve of it fails
        rec.update(successful=None, actions=0, error=str(exc))
    rec["learn_seconds"] = round(time.perf_counter() - t0, 3)
    write_atomic(Path(models) / f"n{n}_s{seed}.json", json.dumps(rec, indent=1, sort_keys=True) + "\n")
    return rec


def _model_record(models: Path, n: int, seed: int) -> dict[str, Any] | None:
    path = models / f"n{n}_s{seed}.json"
    if not path.is_file():
        return None
    rec = read_mapping(path)
    if rec.get("schema") != MODEL_SCHEMA:
        raise InputError("schema", f"is {rec.get('schema')!r}, expected {MODEL_SCHEMA!r}",
                         "delete the file; the model is learned again", str(path))
    from lamp_pddl.learn.model import MODEL_SCHEMA as LEARNED_SCHEMA

    model = models / f"n{n}_s{seed}" / "model.json"
    if rec.get("error") is None and not model.is_file():
        return None
    if rec.get("error") is None and _learned_schema(model) != LEARNED_SCHEMA:
        return None  # learned by a lamp_pddl whose models this one refuses: learned again
    return rec


def _learned_schema(path: Path) -> Any:
    try:
        return json.loads(path.read_text()).get("schema")
    except (OSError, ValueError, AttributeError):
        return None


def solve_one(cfg: EvalConfig, out: str, model: str, n: int | None, seed: int, task_name: str,
              learned: dict[str, Any] | None) -> dict[str, Any]:
    """Solve one task with one model, validate the written trajectory; returns the runs.jsonl row."""
    from lamp_pddl.dataset import Trajectory
    from lamp_pddl.domains import get_domain
    from lamp_pddl.expert import expert_dir, load_expert
    from lamp_pddl.learn.model import load_model
    from lamp_pddl.provenance import code_digest
    from lamp_pddl.registry import BACKENDS
    from lamp_pddl.solve.reachfirst import default_share
    from lamp_pddl.solve.run import solve_task
    from lamp_pddl.validate import ValidationConfig, validate_trajectory

    task = get_domain(cfg.domain).test_tasks()[task_name]()
    row: dict[str, Any] = {"domain": cfg.domain, "model": model, "demos": n, "seed": seed, "task": task_name,
                           "code": code_digest(),
                           "n_objects": count_objects(task), "train_objects": None, "successful_demos": None,
                           "valid": None, "success": False, "plan_length": 0, "plans_tried": 0, "samples": 0,
                           "times": {}, "validate_seconds": 0.0, "detail": ""}
    if learned is not None:
        row.update(train_objects=learned["train_objects"], successful_demos=learned["successful"],
                   learned_with=learned.get("code"))
        if learned["error"]:
            row.update(status="learn_failed", detail=learned["error"])
            return row
    where = Path(out) / "solves" / model_label(model, n, seed) / task_name
    m = load_expert(expert_dir(cfg.domain)) if model == "expert" else load_model(Path(out) / "models" / f"n{n}_s{seed}")
    share = default_share(m) if cfg.reach_first is None else cfg.reach_first
    r = solve_task(m, task, where, topk=cfg.topk, engine=cfg.engine, k=cfg.k, timeout=cfg.timeout, seed=seed,
                   backend=cfg.backend, reach_first=share)  # a goal the model cannot say: "unsolvable"
    row.update(status=r.status, plan_length=len(r.plan), plans_tried=r.plans_tried, samples=r.samples,
               reach_first=share,
               times={k: round(v, 3) for k, v in r.times.items()}, detail=r.detail)
    if r.status == "solved":
        t0 = time.perf_counter()
        backend = BACKENDS.get(cfg.backend)()
        backend.load(task.scene)
        v = validate_trajectory(backend, Trajectory.load(where / "trajectory.npz"), ValidationConfig(), task=task)
        row.update(valid=v.valid, success=v.valid, validate_seconds=round(time.perf_counter() - t0, 3))
        if not v.valid:
            row["detail"] = f"validation: {v}"
    return row


def evaluate(cfg: EvalConfig, out: str | Path, quiet: bool = True) -> list[dict[str, Any]]:
    """Run (or resume) the evaluation into ``out``; returns every row of its runs.jsonl."""
    cfg.check()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    _check_config(cfg, out)
    runs = out / "runs.jsonl"
    rows = repair(runs)
    done = {run_key(r) for r in rows}
    tasks = cfg.task_names()
    units = [("learned", n, s) for n in sorted(set(cfg.demos)) for s in range(cfg.seeds)] if cfg.learned else []
    if cfg.expert and has_expert(cfg.domain):  # the summary says when a domain has none
        units += [("expert", None, s) for s in range(cfg.seeds)]
    pending = [(u, t) for u in units for t in tasks if (u[0], u[1], u[2], t) not in done]
    show = not quiet and sys.stderr.isatty()
    if pending:
        _run(cfg, out, pending, rows, show, quiet)
    write_summary(out, rows)
    return rows


def has_expert(domain: str) -> bool:
    """Does the built-in domain ship a hand-written expert model (``domains/<name>/expert``)?"""
    from lamp_pddl.expert import expert_dir

    try:
        expert_dir(domain)
    except InputError:
        return False
    return True


def write_summary(out: Path, rows: list[dict[str, Any]]) -> list[Path]:
    """``summary.md`` and the figures (``figures/``) of a results directory's rows."""
    from lamp_pddl.evaluate.figures import write_figures
    from lamp_pddl.evaluate.summary import render_summary

    config = read_mapping(out / "config.json")
    return [write_atomic(out / "summary.md", render_summary(rows, config)), *write_figures(rows, out / "figures")]


def _run(cfg: EvalConfig, out: Path, pending, rows: list[dict[str, Any]], show: bool, quiet: bool) -> None:
    from joblib import Parallel, delayed
    from tqdm import tqdm

    runs = out / "runs.jsonl"
    models = out / "models"
    need = sorted({(n, s) for (kind, n, s), _ in pending if kind == "learned"})
    records = {(n, s): _model_record(models, n, s) for n, s in need}
    to_learn = [key for key, rec in records.items() if rec is None]
    if to_learn:
        pool = str(pool_dir(cfg, out, quiet=quiet))
        runner = Parallel(n_jobs=cfg.jobs, return_as="generator_unordered")
        for rec in tqdm(runner(delayed(learn_one)(pool, str(models), n, s) for n, s in to_learn),
                        total=len(to_learn), desc=f"learn {cfg.domain}", unit="model", disable=not show):
            records[(rec["demos"], rec["seed"])] = rec
    runner = Parallel(n_jobs=cfg.jobs, return_as="generator_unordered")
    jobs = (delayed(solve_one)(cfg, str(out), kind, n, s, t, records.get((n, s)) if kind == "learned" else None)
            for (kind, n, s), t in pending)
    for row in tqdm(runner(jobs), total=len(pending), desc=f"solve {cfg.domain}", unit="solve", disable=not show):
        row = dict(row, schema=SCHEMA)
        append(runs, [row])
        rows.append(row)
