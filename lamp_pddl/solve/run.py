"""Solve a task with a model directory and write the solve outputs (used by the CLI and quickstart).

Output directory::

    problem.pddl     the task as a PDDL problem of the model's domain
    plan.txt         the refined plan, one ground action per line
    trajectory.npz   the robot trajectory in the dataset format (only when solved)
    result.json      status, sizes, plans tried, samples, times, validation, and the digest of
                     the code that solved it (``code``, :func:`lamp_pddl.provenance.code_digest`)
"""
from __future__ import annotations

import json
from pathlib import Path

from lamp_pddl.files import write_atomic
from lamp_pddl.provenance import code_digest
from lamp_pddl.solve.planners import PLANNERS
from lamp_pddl.solve.progress import SolveProgress
from lamp_pddl.solve.solver import SolveConfig, SolveResult, Solver


def make_planner(topk: str = "oneshot", engine: str = "fast-downward"):
    cls = PLANNERS.get(topk)
    return cls(engine) if topk == "oneshot" else cls()


def solve_task(model, task, out: str | Path, topk: str = "oneshot", engine: str = "fast-downward", k: int = 20,
               timeout: float = 120.0, seed: int = 0, backend: str = "pinocchio",
               progress: SolveProgress | None = None) -> SolveResult:
    from lamp_pddl.pddl.up_bridge import write_problem_pddl

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    result = Solver(model, make_planner(topk, engine), backend, SolveConfig(k=k, timeout=timeout, seed=seed),
                    progress).solve(task)
    write_problem_pddl(result.domain, result.problem, out / "problem.pddl")
    write_atomic(out / "plan.txt", "".join(op.pddl() + "\n" for op in result.plan))
    if result.trajectory is not None and result.status == "solved":
        write_atomic(out / "trajectory.npz", result.trajectory.to_npz_bytes())
    data = dict(result.to_json(), task=task.name, planner={"topk": topk, "engine": engine, "k": k}, seed=seed,
                code=code_digest())
    write_atomic(out / "result.json", json.dumps(data, indent=2, sort_keys=True) + "\n")
    return result
