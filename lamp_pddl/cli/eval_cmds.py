"""``lamp-pddl evaluate`` and ``lamp-pddl eval-report``: argument parsing; the work is in lamp_pddl.evaluate."""
from __future__ import annotations

import argparse
import json

from lamp_pddl.errors import InputError


def _counts(text: str, flag: str) -> tuple[int, ...]:
    try:
        values = tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise InputError(flag, f"{text!r} is not a comma-separated list of integers", "e.g. --demos 40,80,120") from None
    if not values:
        raise InputError(flag, "is empty", "e.g. --demos 40,80,120")
    return values


def _cmd_evaluate(args: argparse.Namespace) -> int:
    from lamp_pddl.evaluate.runs import EvalConfig, evaluate
    from lamp_pddl.evaluate.summary import success_rates

    tasks = None if args.tasks == "all" else tuple(t for t in args.tasks.split(",") if t)
    cfg = EvalConfig(args.domain, demos=_counts(args.demos, "--demos"), seeds=args.seeds, tasks=tasks,
                     pool=args.pool, pool_size=args.pool_size, pool_seed=args.pool_seed, timeout=args.timeout,
                     k=args.k, topk=args.topk, engine=args.planner, backend=args.backend, reach_first=args.reach_first,
                     expert=not args.no_expert, learned=not args.no_learned, jobs=args.jobs)
    rows = evaluate(cfg, args.output, quiet=args.quiet)
    rates = success_rates(rows)
    if args.json:
        print(json.dumps({"results": args.output, "solves": len(rows), "success": rates}, indent=2))
    elif not args.quiet:
        for s in rates:
            who = f"learned, {s['demos']} demos" if s["model"] == "learned" else "expert"
            print(f"{who:<22} success {s['mean'] * 100:5.1f}% +- {s['std'] * 100:4.1f}% over {s['seeds']} seeds, "
                  f"{s['tasks']} tasks")
        print(f"written     {args.output}/runs.jsonl ({len(rows)} solves), summary.md, figures/")
    return 0


def _cmd_eval_report(args: argparse.Namespace) -> int:
    from lamp_pddl.evaluate.report import write_report

    paths = write_report(args.results, args.output, args.readme)
    if not args.quiet:
        print("\n".join(map(str, paths)))
    return 0


def add_commands(sub) -> None:
    from lamp_pddl.domains import domain_names

    p = sub.add_parser("evaluate", help="the paper's evaluation: learn from demo samples, solve every test task, "
                                        "validate; resumable, parallel")
    p.add_argument("domain", choices=domain_names())
    p.add_argument("-o", "--output", required=True, help="results directory (resumed if it exists)")
    p.add_argument("--demos", default="40,80,120,160,200", help="demo counts to learn from (default 40,80,120,160,200)")
    p.add_argument("--seeds", type=int, default=3, help="seeds per demo count (default 3; the paper uses 10)")
    p.add_argument("--tasks", default="all", help="test task names, comma-separated (default all)")
    p.add_argument("--jobs", type=int, default=1, help="parallel processes (-1: all cores)")
    p.add_argument("--pool", help="existing dataset to draw demos from (default: generate RESULTS_DIR/pool)")
    p.add_argument("--pool-size", type=int, help="demos in a generated pool (default twice the largest count)")
    p.add_argument("--pool-seed", type=int, default=0)
    p.add_argument("--timeout", type=float, default=120.0, help="seconds per solve (default 120)")
    p.add_argument("--k", type=int, default=20, help="plans to try per solve")
    p.add_argument("--reach-first", type=float, default=None, metavar="SHARE",
                   help="as `lamp-pddl solve --reach-first` (default 1 for the learned models, 0 for the expert "
                        "model; a results directory evaluated before this default: pass --reach-first 0 to resume)")
    p.add_argument("--topk", default="oneshot")
    p.add_argument("--planner", default="fast-downward")
    p.add_argument("--backend", default="pinocchio")
    p.add_argument("--no-expert", action="store_true", help="skip the hand-written expert baseline rows")
    p.add_argument("--no-learned", action="store_true",
                   help="only the expert baseline rows (no demos read, no models learned)")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_evaluate)

    p = sub.add_parser("eval-report", help="tables and figures of several domains' evaluations; update the README")
    p.add_argument("results", nargs="+", help="results directories of `lamp-pddl evaluate` (one per domain)")
    p.add_argument("-o", "--output", required=True, help="directory for results.md and the figures")
    p.add_argument("--readme", help="README whose <!-- evaluation:begin/end --> section to replace")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_cmd_eval_report)
