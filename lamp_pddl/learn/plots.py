"""Region plots: sampled poses of the secondary body in the primary's frame (the paper's Fig. 3).

One PNG per relation: a top view (x-y) and a side view (x-z) of poses drawn from the region's
mixture, the primary's frame origin marked. matplotlib runs headless (Agg backend).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from lamp_pddl.learn.model import LearnedModel
from lamp_pddl.learn.relations import relation_name
from lamp_pddl.learn.report import describe_region


def plot_regions(model: LearnedModel, out: str | Path, n: int = 300, seed: int = 0) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    rng = np.random.default_rng(seed)
    for types in sorted(model.regions):
        for k, region in enumerate(model.regions[types], start=1):
            pts = region.sample(n, rng)[:, :3]
            name = relation_name(types, k)
            fig, axes = plt.subplots(1, 2, figsize=(9, 4.2))
            for ax, (i, j, label) in zip(axes, ((0, 1, "top view (x, y)"), (0, 2, "side view (x, z)"))):
                ax.scatter(pts[:, i], pts[:, j], s=4, c="tab:red", alpha=0.5, label=f"{types[1]} poses")
                ax.scatter(region.samples[:, i], region.samples[:, j], s=8, c="k", marker="x",
                           label="demonstrated")
                ax.plot([0], [0], marker="+", ms=14, c="tab:blue", label=f"{types[0]} frame")
                ax.set_title(label)
                ax.set_xlabel("xyz"[i] + " (m)")
                ax.set_ylabel("xyz"[j] + " (m)")
                ax.set_aspect("equal", adjustable="datalim")
                ax.grid(alpha=0.3)
            axes[0].legend(fontsize=7, loc="best")
            fig.suptitle(f"{name}: {describe_region(types, region)}\nsupport {region.support:.2f}", fontsize=8)
            fig.tight_layout()
            path = out / f"{name}.png"
            fig.savefig(path, dpi=90)
            plt.close(fig)
            paths.append(path)
    return paths
