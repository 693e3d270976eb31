"""Generate a demonstration dataset for a domain (``lamp-pddl demos``), and summarise one.

Demo ``i`` of a dataset with seed ``S`` depends on ``(S, i)`` only: its task, its failure plan
and every IK and motion-planning seed are drawn from ``numpy.random.default_rng([S, i])``. So
the files are the same whatever the number of parallel jobs, and an interrupted run resumes
by generating only the demos whose ``.npz`` is missing (files are written atomically; a demo
is complete when its ``.npz`` exists, and its task file is written first).
"""
from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import lamp_pddl
from lamp_pddl.dataset import Dataset, Manifest
from lamp_pddl.demos_summary import summarize
from lamp_pddl.registry import BACKENDS

GENERATOR = f"lamp_pddl {lamp_pddl.__version__} scripted-demonstrator/1"


@dataclass(frozen=True)
class DemoConfig:
    domain: str
    n: int
    seed: int = 0
    jobs: int = 1
    failure_rate: float = 0.5
    """Fraction of demos made unsuccessful (truncated or aborted), as in the paper."""
    backend: str = "pinocchio"


def _manifest(cfg: DemoConfig) -> Manifest:
    from lamp_pddl.backend import MotionConfig
    from lamp_pddl.domains import get_domain

    domain = get_domain(cfg.domain)
    scene = domain.training_scene()
    backend = BACKENDS.get(cfg.backend)()
    backend.load(scene)
    m = MotionConfig()
    return Manifest(cfg.domain, scene.robot.model, cfg.backend, scene, tuple(backend.joint_names),
                    tuple(backend.joint_kinds), tuple(backend.link_frames), tuple(backend.grippers),
                    {"max_joint_step": m.max_joint_step, "max_linear_step": m.max_linear_step,
                     "max_gripper_step": m.max_gripper_step}, cfg.seed, GENERATOR)


def generate_one(cfg: DemoConfig, root: str, index: int) -> dict[str, Any]:
    """Make, record and write demo ``index``; returns its summary row."""
    from lamp_pddl.domains import get_domain
    from lamp_pddl.domains.base import FailurePlan, ScriptedDemo, run_script

    t0 = time.perf_counter()
    ds = Dataset.open(root)
    domain = get_domain(cfg.domain)
    rng = np.random.default_rng([cfg.seed, index])
    task = domain.training_task(rng)
    backend = BACKENDS.get(cfg.backend)()
    backend.load(task.scene)
    backend.set_state(task.initial)
    demo = ScriptedDemo(backend, rng)
    segments = domain.demonstrate(demo, task)
    failure = FailurePlan.draw(rng, len(segments), cfg.failure_rate)
    outcome = run_script(demo, segments, failure)
    traj = demo.recorder.trajectory(outcome.success)
    task.save(ds.task_path(index))
    ds.write_demo(index, traj)
    return {"index": index, "success": outcome.success, "steps": traj.n_steps,
            "failure": failure.mode or ("error" if outcome.error else None), "error": outcome.error,
            "seconds": time.perf_counter() - t0}


def generate_dataset(cfg: DemoConfig, root: str | Path, quiet: bool = False) -> dict[str, Any]:
    """Create or resume the dataset at ``root``; returns the closing summary."""
    from joblib import Parallel, delayed
    from tqdm import tqdm

    t0 = time.perf_counter()
    ds = Dataset.create(root, _manifest(cfg))
    present = set(ds.demo_ids())
    todo = [i for i in range(cfg.n) if i not in present]
    show = not quiet and sys.stderr.isatty()
    rows = []
    if todo:
        jobs = max(1, min(cfg.jobs, len(todo), os.cpu_count() or 1))
        runner = Parallel(n_jobs=jobs, return_as="generator_unordered")
        results = runner(delayed(generate_one)(cfg, str(root), i) for i in todo)
        for row in tqdm(results, total=len(todo), desc=f"demos {cfg.domain}", unit="demo", disable=not show):
            rows.append(row)
    summary = summarize(ds)
    summary.update(generated=len(rows), kept=len(present & set(range(cfg.n))),
                   errors=sum(1 for r in rows if r["error"]), seconds=round(time.perf_counter() - t0, 2))
    return summary
