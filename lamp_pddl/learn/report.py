"""``report.md``: what the inventor found, in words a robotics engineer can check.

Each relation gets its type pair, its support (fraction of successful demos visiting it) and a
plain description of where the region lies: the secondary body's offset from the primary
(direction and distance), its tilt, and the grasp channel. Each action gets its parameters,
preconditions and effects as PDDL, and the stage timings close the report.
"""
from __future__ import annotations

import numpy as np

from lamp_pddl.learn.model import LearnedModel
from lamp_pddl.learn.relations import empty_name, free_name, holding_name, relation_name

CHANNELS = {-1: "", 0: "while holding nothing", 1: "while holding it", 2: "while holding another object"}


def describe_region(types: tuple[str, str], region) -> str:
    """E.g. ``can 3 cm above gripper (x +0.00, y +0.00, z +0.03 m), upright``."""
    c = region.centroid
    x, y, z = c[:3]
    dist = float(np.linalg.norm(c[:3]))
    parts = []
    for v, pos, neg in ((z, "above", "below"), (x, "in +x of", "in -x of"), (y, "in +y of", "in -y of")):
        if abs(v) >= 0.01 and abs(v) >= 0.3 * dist:
            parts.append(f"{abs(v) * 100:.0f} cm {pos if v > 0 else neg}")
    where = ", ".join(parts) if parts else "at the centre of"
    if len(c) == 6:  # symmetric secondary: its axis direction
        tilt = float(np.degrees(np.arccos(np.clip(abs(c[5]) / max(np.linalg.norm(c[3:6]), 1e-12), -1, 1))))
        axis = "upright" if tilt < 15 and c[5] > 0 else ("upside down" if tilt < 15 else f"axis tilted {tilt:.0f} deg")
    else:
        col2 = np.cross(c[3:6], c[6:9])
        tilt = float(np.degrees(np.arccos(np.clip(col2[2] / max(np.linalg.norm(col2), 1e-12), -1, 1))))
        axis = "level" if tilt < 15 else f"tilted {tilt:.0f} deg"
    spread = float(np.sqrt(np.max(np.linalg.eigvalsh(np.average(region.covariances[:, :3, :3], axis=0,
                                                                    weights=region.weights)))))
    text = (f"{types[1]} {where} {types[0]} (x {x:+.3f}, y {y:+.3f}, z {z:+.3f} m; spread {spread * 100:.1f} cm), "
            f"{axis}")
    if CHANNELS[region.channel]:
        text += f", {CHANNELS[region.channel]}"
    return text


def render_report(model: LearnedModel, stats: dict) -> str:
    lines = [f"# Learned model: {model.domain_name}", ""]
    cfg = model.config["dataset"]
    lines += [f"Learned from {cfg['successful']} successful of {cfg['demos']} demos "
              f"(dataset seed {cfg['seed']}, robot {cfg['robot']}); learning seed {model.config['seed']}.", ""]
    n_rel = sum(len(r) + 1 for r in model.regions.values())
    n_free = sum(len(model.regions[t]) for t in model.free_pairs)
    lines += [f"{n_rel} pair relations ({sum(len(r) for r in model.regions.values())} regions plus one `_0` "
              f"per type pair), {n_free} free-volume relations, {len(model.holding_pairs)} holding relations, "
              f"{len(model.empty_types)} empty-gripper relations, "
              f"{len(model.actions)} actions.", ""]
    lines += ["## Relations", "", "| relation | types | support | region |", "|---|---|---|---|"]
    for types in sorted(model.regions):
        lines.append(f"| `{relation_name(types, 0)}` | {types[0]}, {types[1]} | | in none of the pair's regions |")
        for k, r in enumerate(model.regions[types], start=1):
            lines.append(f"| `{relation_name(types, k)}` | {types[0]}, {types[1]} | {r.support:.2f} | "
                         f"{describe_region(types, r)} |")
    for types in sorted(model.free_pairs):
        for k in range(1, len(model.regions[types]) + 1):
            lines.append(f"| `{free_name(types, k)}` | {types[0]} | | region {k} of the {types[0]} has room for "
                         f"another {types[1]} |")
    for types in sorted(model.holding_pairs):
        lines.append(f"| `{holding_name(types)}` | {types[0]}, {types[1]} | | the {types[0]} holds the {types[1]} "
                     f"(recorded grasp) |")
    for t in sorted(model.empty_types):
        lines.append(f"| `{empty_name(t)}` | {t} | | the {t} holds nothing (recorded grasp) |")
    lines += ["", "## Actions", ""]
    domain = model.to_domain()
    for a in model.actions:
        lines += [f"### {a.name} ({a.support} demonstrated transitions)", "", "```",
                  domain.operator_named(a.name).pddl(), "```", ""]
    lines += ["## Timings (seconds)", "", "| stage | seconds |", "|---|---|"]
    lines += [f"| {k} | {v:.2f} |" for k, v in stats["times"].items()]
    lines += [f"| total | {sum(stats['times'].values()):.2f} |", ""]
    return "\n".join(lines)
