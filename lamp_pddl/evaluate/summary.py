"""From runs.jsonl rows to the evaluation's numbers and its ``summary.md``.

Success is per run: a (model, demo count, seed) solves some of the tasks; its success rate is
the fraction of its tasks whose trajectory was solved *and* validated. Means and standard
deviations are over seeds (population std, 0 for one seed). The generalization factor of a run
is the most objects in a test task it solved over the most objects in one of its training demos
(0 if it solved none), the paper's measure; the expert model has no demos, so it has none.
Everything is sorted before it is printed, so the same rows give the same bytes.
"""
from __future__ import annotations

from collections import defaultdict
from typing import Any, Iterable

import numpy as np

PAPER_FACTOR = {"cafe": 18, "keva": 10, "jenga": 6, "packing": 4}
"""The generalization factors the paper reports (Fig. 4a); Dinner Table has none there."""


def _runs(rows: Iterable[dict[str, Any]]) -> dict[tuple, list[dict[str, Any]]]:
    """(model, demos, seed) -> that run's rows (one per task)."""
    runs: dict[tuple, list[dict[str, Any]]] = defaultdict(list)
    for r in rows:
        runs[(r["model"], r["demos"], r["seed"])].append(r)
    return runs


def _settings(runs) -> list[tuple[str, int | None]]:
    """(model, demos) settings, learned by demo count first, then the expert."""
    return sorted({(m, n) for m, n, _ in runs}, key=lambda x: (x[0] == "expert", x[1] or 0))


def _mean_std(values: list[float]) -> tuple[float, float]:
    a = np.asarray(values, dtype=float)
    return (float(a.mean()), float(a.std())) if a.size else (float("nan"), float("nan"))


def success_rates(rows) -> list[dict[str, Any]]:
    """Per (model, demos): success rate mean and std over seeds, seeds, tasks, solved runs' times."""
    runs = _runs(rows)
    out = []
    for model, n in _settings(runs):
        seeds = sorted(s for m, d, s in runs if (m, d) == (model, n))
        rates = [sum(r["success"] for r in runs[(model, n, s)]) / len(runs[(model, n, s)]) for s in seeds]
        solved = [r for s in seeds for r in runs[(model, n, s)] if r["success"]]
        mean, std = _mean_std(rates)
        succ = [r["successful_demos"] for s in seeds for r in runs[(model, n, s)][:1]
                if r["successful_demos"] is not None]
        out.append({"model": model, "demos": n, "seeds": len(seeds), "tasks": len(runs[(model, n, seeds[0])]),
                    "mean": mean, "std": std,
                    "successful_demos": float(np.mean(succ)) if succ else None,
                    "median_seconds": float(np.median([r["times"]["total"] for r in solved])) if solved else None,
                    "mean_plans": float(np.mean([r["plans_tried"] for r in solved])) if solved else None})
    return out


def generalization(rows) -> list[dict[str, Any]]:
    """Per demo count of the learned model: the factor's mean, std and max over seeds."""
    runs = _runs(rows)
    out = []
    for model, n in _settings(runs):
        if model != "learned":
            continue
        factors, solved_max = [], []
        for m, d, s in sorted(k for k in runs if k[:2] == (model, n)):
            rs = runs[(m, d, s)]
            best = max((r["n_objects"] for r in rs if r["success"]), default=0)
            train = max(r["train_objects"] or 0 for r in rs)
            factors.append(best / train if train else 0.0)
            solved_max.append(best)
        mean, std = _mean_std(factors)
        out.append({"demos": n, "mean": mean, "std": std, "max": max(factors), "most_objects": max(solved_max),
                    "train_objects": max(r["train_objects"] or 0 for k in runs if k[:2] == (model, n)
                                         for r in runs[k])})
    return out


def per_task(rows) -> tuple[list[tuple[str, int | None]], list[dict[str, Any]]]:
    """The settings, and per task (smallest first): objects and successes per setting as (k, seeds)."""
    runs = _runs(rows)
    settings = _settings(runs)
    tasks: dict[str, dict[str, Any]] = {}
    for (m, n, _), rs in sorted(runs.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0, kv[0][2])):
        for r in rs:
            t = tasks.setdefault(r["task"], {"task": r["task"], "n_objects": r["n_objects"], "cells": {}})
            k, total = t["cells"].get((m, n), (0, 0))
            t["cells"][(m, n)] = (k + bool(r["success"]), total + 1)
    return settings, sorted(tasks.values(), key=lambda t: (t["n_objects"], t["task"]))


def times_by_objects(rows) -> list[dict[str, Any]]:
    """Per (model, objects): median and max total seconds of the successful solves (all demo counts)."""
    cells: dict[tuple, list[float]] = defaultdict(list)
    for r in rows:
        if r["success"]:
            cells[(r["model"], r["n_objects"])].append(r["times"]["total"])
    return [{"model": m, "n_objects": k, "solves": len(v), "median": float(np.median(v)), "max": float(max(v))}
            for (m, k), v in sorted(cells.items())]


def _setting_name(model: str, n: int | None) -> str:
    return f"learned, {n} demos" if model == "learned" else "expert (hand-written)"


def _pm(mean: float, std: float, scale: float = 100.0, unit: str = "%") -> str:
    return f"{mean * scale:.0f}{unit} ± {std * scale:.0f}{unit}"


def render_summary(rows: list[dict[str, Any]], config: dict[str, Any] | None = None) -> str:
    """The markdown summary of one domain's rows."""
    domains = sorted({r["domain"] for r in rows})
    title = ", ".join(domains) or "no runs"
    lines = [f"# Evaluation: {title}", ""]
    if config:
        lines += ["Settings: " + ", ".join(f"{k} {config[k]}" for k in sorted(config) if k != "schema") + ".", ""]
    if not rows:
        return "\n".join(lines + ["No solves recorded yet.", ""])
    if not any(r["model"] == "expert" for r in rows):
        lines += ["No expert rows: the domain has no hand-written expert model, or it was skipped (--no-expert).", ""]
    lines += ["## Success rate (solved and validated), over seeds", "",
              "| model | demos (successful) | seeds | tasks | success | median solve s | plans tried |",
              "|---|---|---|---|---|---|---|"]
    for s in success_rates(rows):
        demos = "-" if s["demos"] is None else str(s["demos"])
        if s["successful_demos"] is not None:
            demos += f" ({s['successful_demos']:.0f})"
        med = "-" if s["median_seconds"] is None else f"{s['median_seconds']:.1f}"
        plans = "-" if s["mean_plans"] is None else f"{s['mean_plans']:.1f}"
        lines.append(f"| {s['model']} | {demos} | {s['seeds']} | {s['tasks']} | {_pm(s['mean'], s['std'])} "
                     f"| {med} | {plans} |")
    gen = generalization(rows)
    if gen:
        paper = " / ".join(f"{PAPER_FACTOR[d]}x" for d in domains if d in PAPER_FACTOR) or "none reported"
        lines += ["", f"## Generalization factor (paper: {paper})", "",
                  "| demos | training objects | most objects solved | factor (mean ± std) | best seed |",
                  "|---|---|---|---|---|"]
        for g in gen:
            lines.append(f"| {g['demos']} | {g['train_objects']} | {g['most_objects']} | "
                         f"{g['mean']:.1f}x ± {g['std']:.1f} | {g['max']:.1f}x |")
    settings, tasks = per_task(rows)
    lines += ["", "## Per task (solved and validated / seeds)", "",
              "| task | objects | " + " | ".join(_setting_name(m, n) for m, n in settings) + " |",
              "|---|---|" + "---|" * len(settings)]
    for t in tasks:
        cells = [f"{t['cells'][st][0]}/{t['cells'][st][1]}" if st in t["cells"] else "-" for st in settings]
        lines.append(f"| {t['task']} | {t['n_objects']} | " + " | ".join(cells) + " |")
    lines += ["", "## Solve time of successful solves (s)", "", "| model | objects | solves | median | max |",
              "|---|---|---|---|---|"]
    for t in times_by_objects(rows):
        lines.append(f"| {t['model']} | {t['n_objects']} | {t['solves']} | {t['median']:.1f} | {t['max']:.1f} |")
    failures = defaultdict(int)
    for r in rows:
        if not r["success"]:
            failures[(r["model"], r["status"] if r["valid"] is not False else "invalid trajectory")] += 1
    if failures:
        lines += ["", "## Failures by kind", "", "| model | outcome | solves |", "|---|---|---|"]
        lines += [f"| {m} | {k} | {c} |" for (m, k), c in sorted(failures.items())]
    lines += ["", "## Code (lamp_pddl.provenance digests; - : made before rows recorded it)", "",
              "| model | demos | solved with | learned with | solves |", "|---|---|---|---|---|"]
    for (m, n, code, learned), c in code_versions(rows):
        lines.append(f"| {m} | {'-' if n is None else n} | {code} | {learned} | {c} |")
    return "\n".join(lines) + "\n"


def code_versions(rows) -> list[tuple[tuple[str, int | None, str, str], int]]:
    """((model, demos, solver code, learner code), solves) for every combination the rows hold.

    Rows without a digest (written before lamp_pddl recorded one) count as ``-``; so do expert
    rows' learner code (nothing was learned). A results directory extended over time shows
    here which of its rows share code.
    """
    counts: dict[tuple, int] = defaultdict(int)
    for r in rows:
        learned = "-" if r["model"] == "expert" else (r.get("learned_with") or "-")
        counts[(r["model"], r["demos"], r.get("code") or "-", learned)] += 1
    return sorted(counts.items(), key=lambda kv: (kv[0][0] == "expert", kv[0][1] or 0, kv[0][2], kv[0][3]))
