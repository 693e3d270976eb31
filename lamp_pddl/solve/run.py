"""Solve a task with a model directory and write the solve outputs (used by the CLI and quickstart).

Output directory::

    problem.pddl     the task as a PDDL problem of the model's domain (not when the model cannot
                     express the goal: then ``status`` is ``unsolvable`` and ``detail`` says why)
    plan.txt         the refined plan, one ground action per line
    trajectory.npz   the robot trajectory in the dataset format (only when solved)
    result.json      status, sizes, plans tried, samples, times, validation, and the digest of
                     the code that solved it (``code``, :func:`lamp_pddl.provenance.code_digest`)
"""
from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

from lamp_pddl.files import write_atomic
from lamp_pddl.provenance import code_digest
from lamp_pddl.solve.planners import PLANNERS
from lamp_pddl.solve.progress import SolveProgress
from lamp_pddl.solve.solver import SolveConfig, SolveResult, Solver


def make_planner(topk: str = "oneshot", engine: str = "fast-downward", fd_search: str = "lama-first-typed"):
    """The plan generator ``topk``; a class with ``runs_an_engine`` true (``oneshot``, and
    ``agenda`` through it) is given ``engine`` and ``fd_search`` (used when the engine is Fast
    Downward, :data:`~lamp_pddl.solve.planners.FAST_DOWNWARD_SEARCHES`); the others run their own
    planner."""
    cls = PLANNERS.get(topk)
    return cls(engine, search=fd_search) if getattr(cls, "runs_an_engine", False) else cls()


def solve_task(model, task, out: str | Path, topk: str = "oneshot", engine: str = "fast-downward", k: int = 20,
               timeout: float = 120.0, seed: int = 0, backend: str = "pinocchio",
               progress: SolveProgress | None = None, fd_search: str = "lama-first-typed",
               reach_first: float | None = None) -> SolveResult:
    """Solve ``task`` and write the outputs; ``reach_first`` > 0: first try, for that share of
    ``timeout``, with the robot's placement relations left to refinement
    (:mod:`lamp_pddl.solve.reachfirst`); None: the model's default
    (:func:`~lamp_pddl.solve.reachfirst.default_share`)."""
    from lamp_pddl.pddl.up_bridge import write_problem_pddl
    from lamp_pddl.solve.reachfirst import default_share, solve_reach_first

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)

    def solve(m, limit: float, **overrides) -> SolveResult:
        config = replace(SolveConfig(k=k, timeout=limit, seed=seed), **overrides)
        return Solver(m, make_planner(topk, engine, fd_search), backend, config, progress).solve(task)

    if reach_first is None:
        reach_first = default_share(model)
    if reach_first > 0:
        from lamp_pddl.registry import BACKENDS

        probe = BACKENDS.get(backend)()
        probe.load(task.scene)
        result = solve_reach_first(solve, model, task, set(probe.grippers), timeout, reach_first)
    else:
        result = solve(model, timeout)
    if result.problem is not None:  # None: the goal could not be said in the model's relations
        write_problem_pddl(result.domain, result.problem, out / "problem.pddl")
    write_atomic(out / "plan.txt", "".join(op.pddl() + "\n" for op in result.plan))
    if result.trajectory is not None and result.status == "solved":
        write_atomic(out / "trajectory.npz", result.trajectory.to_npz_bytes())
    planner = {"topk": topk, "engine": engine, "k": k}
    if topk in ("oneshot", "agenda") and engine == "fast-downward":
        planner["fd_search"] = fd_search
    data = dict(result.to_json(), task=task.name, planner=planner, seed=seed, reach_first=reach_first,
                code=code_digest())
    write_atomic(out / "result.json", json.dumps(data, indent=2, sort_keys=True) + "\n")
    return result
