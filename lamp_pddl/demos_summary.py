"""Dataset statistics (``lamp-pddl inspect``): counts, lengths and what was recorded."""
from __future__ import annotations

from typing import Any

import numpy as np

from lamp_pddl.dataset import Dataset


def summarize(ds: Dataset) -> dict[str, Any]:
    m = ds.manifest
    ids = ds.demo_ids()
    steps, success, held_steps = [], [], []
    for i in ids:
        tr = ds.read_demo(i)
        steps.append(tr.n_steps)
        success.append(tr.success)
        held_steps.append(int(np.sum(tr.held >= 0)))
    steps_arr = np.array(steps or [0])
    return {
        "domain": m.domain, "robot": m.robot, "backend": m.backend, "seed": m.seed, "generator": m.generator,
        "demos": len(ids), "successful": int(sum(success)), "steps": int(steps_arr.sum()),
        "steps_min": int(steps_arr.min()), "steps_median": float(np.median(steps_arr)),
        "steps_max": int(steps_arr.max()), "steps_holding": int(sum(held_steps)),
        "movable_objects": len(m.scene.movable), "fixed_objects": len(m.scene.fixed),
        "types": list(m.scene.types), "link_frames": list(m.link_frames), "joints": len(m.joint_names),
    }


def format_summary(s: dict[str, Any]) -> str:
    lines = [f"dataset   {s['domain']} (robot {s['robot']}, backend {s['backend']}, seed {s['seed']})",
             f"demos     {s['demos']} ({s['successful']} successful, {s['demos'] - s['successful']} unsuccessful)",
             f"steps     {s['steps']} total; per demo min {s['steps_min']}, median {s['steps_median']:g}, "
             f"max {s['steps_max']}; {s['steps_holding']} while holding",
             f"objects   {s['movable_objects']} movable, {s['fixed_objects']} fixed; types {', '.join(s['types'])}",
             f"recorded  {s['joints']} joints, link frames {', '.join(s['link_frames'])}"]
    for key in ("generated", "kept", "errors", "seconds"):
        if key in s:
            lines.append(f"{key:<9} {s[key]}")
    return "\n".join(lines)
