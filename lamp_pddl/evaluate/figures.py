"""The evaluation's figures from runs.jsonl rows of one or more domains (PNG and SVG each).

- ``generalization``: the factor per domain at its largest demo count (mean over seeds, std as
  error bar), the paper's value beside it, and the 1x line of plain imitation (the paper's Fig. 4a);
- ``success_vs_demos``: success rate against demo count with a +-1 std band over seeds, the
  expert model as a flat band (Fig. 4b), one panel per domain;
- ``time_vs_objects``: median solve time of successful solves against objects, per domain and model.

matplotlib runs headless (Agg). SVGs carry no date and a fixed id salt, PNGs no software tag, so
the same rows give the same files.
"""
from __future__ import annotations

from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np

from lamp_pddl.evaluate.summary import PAPER_FACTOR, generalization, success_rates, times_by_objects
from lamp_pddl.files import write_atomic

NAMES = ("generalization", "success_vs_demos", "time_vs_objects")


def _by_domain(rows) -> dict[str, list[dict[str, Any]]]:
    out: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in rows:
        out[r["domain"]].append(r)
    return dict(sorted(out.items()))


def _save(fig, out: Path, name: str) -> list[Path]:
    import io

    paths = []
    for ext, meta in (("png", {"Software": None}), ("svg", {"Date": None, "Creator": None})):
        buf = io.BytesIO()
        fig.savefig(buf, format=ext, dpi=120, bbox_inches="tight", metadata=meta)
        paths.append(write_atomic(out / f"{name}.{ext}", buf.getvalue()))
    return paths


def write_figures(rows: list[dict[str, Any]], out: str | Path) -> list[Path]:
    """Draw the three figures of ``rows`` into ``out``; returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    domains = _by_domain(rows)
    paths: list[Path] = []
    with matplotlib.rc_context({"svg.hashsalt": "lamp_pddl", "font.size": 9}):
        paths += _save(_fig_generalization(plt, domains), out, "generalization")
        paths += _save(_fig_success(plt, domains), out, "success_vs_demos")
        paths += _save(_fig_times(plt, domains), out, "time_vs_objects")
    plt.close("all")
    return paths


def _fig_generalization(plt, domains):
    fig, ax = plt.subplots(figsize=(1.2 + 1.1 * max(1, len(domains)), 3.2), layout="constrained")
    x = np.arange(len(domains))
    means, stds = [], []
    for rows in domains.values():
        gen = generalization(rows)
        last = gen[-1] if gen else {"mean": 0.0, "std": 0.0}
        means.append(last["mean"])
        stds.append(last["std"])
    paper = [PAPER_FACTOR.get(d, np.nan) for d in domains]
    ours = ax.bar(x - 0.18, means, 0.36, yerr=stds, capsize=3, label="lamp_pddl (largest demo count)",
                  color="tab:blue")
    ax.bar_label(ours, fmt="%.1fx", fontsize=7, padding=2)
    ax.bar(x + 0.18, paper, 0.36, label="paper (LAMP)", color="tab:gray", alpha=0.6)
    ax.axhline(1.0, color="black", linestyle="--", linewidth=1, label="1x: imitation")
    top = max([1.0, *(m + s for m, s in zip(means, stds)), *(p for p in paper if p == p)])
    ax.set_ylim(0, top * 1.45)  # room for the legend above the bars
    ax.set_xticks(x, list(domains))
    ax.set_ylabel("generalization factor\n(objects solved / objects in a demo)")
    ax.legend(loc="upper left", fontsize=7)
    return fig


def _fig_success(plt, domains):
    n = max(1, len(domains))
    fig, axes = plt.subplots(1, n, figsize=(3.0 * n, 2.8), squeeze=False, sharey=True, layout="constrained")
    for ax, (name, rows) in zip(axes[0], domains.items()):
        rates = success_rates(rows)
        learned = [s for s in rates if s["model"] == "learned"]
        expert = [s for s in rates if s["model"] == "expert"]
        if learned:
            d = np.array([s["demos"] for s in learned], dtype=float)
            m = np.array([s["mean"] for s in learned])
            sd = np.array([s["std"] for s in learned])
            ax.plot(d, m, marker="o", color="tab:blue", label="learned")
            ax.fill_between(d, np.clip(m - sd, 0, 1), np.clip(m + sd, 0, 1), color="tab:blue", alpha=0.2)
            span = (d.min(), d.max()) if d.min() < d.max() else (d.min() - 10, d.max() + 10)
        else:
            span = (0.0, 1.0)
        for s in expert:
            ax.hlines(s["mean"], *span, color="tab:orange", label="expert")
            ax.fill_between(span, max(0, s["mean"] - s["std"]), min(1, s["mean"] + s["std"]),
                            color="tab:orange", alpha=0.15)
        ax.set_title(name)
        ax.set_xlabel("demonstrations")
        ax.set_ylim(-0.02, 1.02)
        ax.legend(loc="lower right", fontsize=7)
    axes[0][0].set_ylabel("success rate (solved and valid)")
    return fig


def _fig_times(plt, domains):
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    n = max(1, len(domains))
    fig, axes = plt.subplots(1, n, figsize=(3.0 * n, 2.8), squeeze=False, layout="constrained")
    for ax, (name, rows) in zip(axes[0], domains.items()):
        cells = times_by_objects(rows)
        for model, color in (("learned", "tab:blue"), ("expert", "tab:orange")):
            pts = [(c["n_objects"], c["median"]) for c in cells if c["model"] == model]
            if pts:
                ax.plot(*zip(*pts), marker="o", color=color, label=model)
        ax.set_title(name)
        ax.set_xlabel("objects")
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(ScalarFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
        if cells:
            ax.legend(loc="upper left", fontsize=7)
        else:
            ax.text(0.5, 0.5, "nothing solved", transform=ax.transAxes, ha="center", va="center")
    axes[0][0].set_ylabel("median solve time (s)")
    return fig
