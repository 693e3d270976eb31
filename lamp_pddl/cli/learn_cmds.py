"""``lamp-pddl learn`` and ``lamp-pddl plot-regions``: argument parsing only; the work is in lamp_pddl.learn."""
from __future__ import annotations

import argparse
import json


def _cmd_learn(args: argparse.Namespace) -> int:
    from lamp_pddl.errors import InputError
    from lamp_pddl.learn.actions import ActionConfig
    from lamp_pddl.learn.pipeline import LearnConfig, learn, write_model
    from lamp_pddl.learn.report import render_report

    if args.max_demos is not None and args.max_demos < 1:
        raise InputError("--max-demos", f"must be >= 1, got {args.max_demos}", "pass a positive number of demos")
    if not 0.5 < args.precondition_fraction <= 1.0:
        raise InputError("--precondition-fraction", f"{args.precondition_fraction} is outside (0.5, 1]",
                         "give a fraction above 0.5 (1.0 = the paper's intersection)")
    cfg = LearnConfig(seed=args.seed, max_demos=args.max_demos,
                      actions=ActionConfig(precondition_fraction=args.precondition_fraction,
                                           exclusions=not args.strips),
                      holding_relations=not args.no_holding, empty_relations=not args.no_holding)
    model, stats = learn(args.demos, cfg, quiet=args.quiet)
    out = write_model(model, args.output, render_report(model, stats))
    summary = {"model": str(out), "demos": stats["demos"], "successful": stats["successful"],
               "relations": sum(len(r) + 1 for r in model.regions.values()),
               "free_relations": sum(len(model.regions[t]) for t in model.free_pairs),
               "holding_relations": len(model.holding_pairs),
               "actions": len(model.actions), "seconds": round(sum(stats["times"].values()), 2)}
    if args.json:
        print(json.dumps(summary, indent=2))
    elif not args.quiet:
        print(f"model      {summary['model']} (domain.pddl, model.json, regions.npz, report.md)")
        print(f"demos      {summary['demos']} ({summary['successful']} successful, learned from)")
        print(f"relations  {summary['relations']} pair relations, {summary['free_relations']} free-volume, "
              f"{summary['holding_relations']} holding")
        print(f"actions    {summary['actions']}")
        print(f"seconds    {summary['seconds']}")
    return 0


def _cmd_plot_regions(args: argparse.Namespace) -> int:
    from lamp_pddl.learn.model import load_model
    from lamp_pddl.learn.plots import plot_regions

    paths = plot_regions(load_model(args.model), args.output, n=args.samples, seed=args.seed)
    if not args.quiet:
        print(f"{len(paths)} plots written to {args.output}")
    return 0


def add_commands(sub) -> None:
    p = sub.add_parser("learn", help="invent relations and actions from a demo dataset; write a model directory")
    p.add_argument("demos", help="dataset directory (made by `lamp-pddl demos` or the dataset API)")
    p.add_argument("-o", "--output", required=True, help="model directory (replaced atomically)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-demos", type=int, help="use only the first N demos")
    p.add_argument("--precondition-fraction", type=float, default=0.8,
                   help="an atom is a precondition if it holds before this fraction of an action's "
                        "demonstrated transitions (default 0.8; 1.0: the paper's intersection)")
    p.add_argument("--no-holding", action="store_true",
                   help="invent no holding_<gripper>_<type> or empty_<gripper> relations from the recorded grasp "
                        "(the paper's vocabulary)")
    p.add_argument("--strips", action="store_true",
                   help="a plain STRIPS domain.pddl: leave out the conditional effects that take a body off every "
                        "other table (or marker) when an action puts it on one (for planners without "
                        ":conditional-effects)")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    p.add_argument("--json", action="store_true", help="machine-readable summary")
    p.set_defaults(func=_cmd_learn)

    p = sub.add_parser("plot-regions", help="draw every learned region (sampled poses in the primary's frame)")
    p.add_argument("model", help="model directory")
    p.add_argument("-o", "--output", required=True, help="directory for the PNG files")
    p.add_argument("--samples", type=int, default=300, help="poses drawn per region")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_cmd_plot_regions)
