"""``lamp-pddl solve`` and ``lamp-pddl quickstart``: argument parsing; the work is in lamp_pddl.solve."""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path


def _cmd_solve(args: argparse.Namespace) -> int:
    from lamp_pddl.expert import load_any_model
    from lamp_pddl.solve.progress import SolveProgress, progress_bar
    from lamp_pddl.solve.run import solve_task
    from lamp_pddl.task import Task

    if args.reach_first is not None and not 0.0 <= args.reach_first <= 1.0:
        from lamp_pddl.errors import InputError

        raise InputError("--reach-first", f"must be a share of the timeout in [0, 1], got {args.reach_first}",
                         "e.g. --reach-first 1 (0: off)")
    model = load_any_model(args.model)
    task = Task.load(args.task)
    progress = SolveProgress()
    with progress_bar(progress, args.timeout, not args.quiet and sys.stderr.isatty()):
        r = solve_task(model, task, args.output, args.topk, args.planner, args.k, args.timeout, args.seed,
                       args.backend, progress, fd_search=args.fd_search, reach_first=args.reach_first)
    data = r.to_json()
    if args.json:
        print(json.dumps(data, indent=2))
    elif not args.quiet:
        print(f"status      {data['status']}{' (' + data['detail'] + ')' if data['detail'] else ''}")
        print(f"objects     {data['n_objects']}; plan {data['plan_length']} actions, {data['primitive_steps']} steps; "
              f"{data['plans_tried']} plans tried, {data['samples']} samples")
        print("times (s)   " + ", ".join(f"{k} {v:.2f}" for k, v in data["times"].items()))
        print(f"written     {args.output}/problem.pddl, plan.txt, result.json"
              + (", trajectory.npz" if data["status"] == "solved" else ""))
    return 0 if data["status"] == "solved" else 1


def _cmd_quickstart(args: argparse.Namespace) -> int:
    """Demos of one can -> model -> a three-can task solved, validated; the generalization factor."""
    from lamp_pddl.demos import DemoConfig, generate_dataset
    from lamp_pddl.domains import get_domain
    from lamp_pddl.learn.pipeline import LearnConfig, learn, write_model
    from lamp_pddl.learn.report import render_report
    from lamp_pddl.solve.run import solve_task

    out = Path(args.output)
    t0 = time.perf_counter()
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    domain = get_domain("packing")
    say(f"1/3 demonstrations: {args.demos} scripted packing demos (one can each, about half unsuccessful)")
    summary = generate_dataset(DemoConfig("packing", args.demos, seed=args.seed, jobs=args.jobs), out / "demos",
                               quiet=args.quiet or not sys.stderr.isatty())
    say(f"    {summary['demos']} demos, {summary['successful']} successful -> {out / 'demos'}")
    say("2/3 learning relations and actions")
    model, stats = learn(out / "demos", LearnConfig(seed=args.seed), quiet=args.quiet)
    write_model(model, out / "model", render_report(model, stats))
    say(f"    {sum(len(r) + 1 for r in model.regions.values())} relations, {len(model.actions)} actions "
        f"-> {out / 'model' / 'domain.pddl'}")
    task = domain.test_tasks()[args.task]()
    say(f"3/3 solving {args.task} ({task.description}) with the Panda arm (trained with a free gripper)")
    r = solve_task(model, task, out / "solve", timeout=args.timeout, seed=args.seed)
    ok = r.status == "solved"
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.shapes import is_marker

    trained = sum(1 for m in Dataset.open(out / "demos").manifest.scene.movable if not is_marker(m.shape))
    factor = r.n_objects / trained
    say(f"    status {r.status}; plan {len(r.plan)} actions, {r.trajectory.n_steps if r.trajectory else 0} "
        f"validated steps -> {out / 'solve'}")
    if ok:
        say(f"generalization factor {factor:.0f}x (demos had {trained} object; solved {r.n_objects}); "
            f"total {time.perf_counter() - t0:.1f} s")
    else:
        say(f"not solved: {r.detail}")
    return 0 if ok else 1


def add_commands(sub) -> None:
    from lamp_pddl.solve.planners import FAST_DOWNWARD_SEARCHES

    p = sub.add_parser("solve", help="solve a task with a learned (or hand-written) model; write plan and trajectory")
    p.add_argument("model", help="model directory (from `lamp-pddl learn`), a hand-written expert model directory "
                                  "(domain.pddl + expert.yaml), or expert:DOMAIN for a built-in one")
    p.add_argument("task", help="task YAML (lamp_pddl.task/1), e.g. problems/packing/pack2_layout0.yaml")
    p.add_argument("-o", "--output", required=True, help="output directory")
    p.add_argument("--planner", default="fast-downward", help="unified-planning oneshot engine (default fast-downward)")
    p.add_argument("--topk", default="oneshot", help="plan generator: oneshot (forbid-iterative), agenda (a first plan a few goal objects at a time, then oneshot), kstar or symk (or a registered one)")
    p.add_argument("--fd-search", default="lama-first-typed", choices=sorted(FAST_DOWNWARD_SEARCHES),
                   help="Fast Downward's search for --topk oneshot (default lama-first-typed: LAMA's first "
                        "iteration with type-based exploration)")
    p.add_argument("--k", type=int, default=20, help="plans to try")
    p.add_argument("--reach-first", type=float, default=None, metavar="SHARE",
                   help="first try for this share of the timeout without the robot's placement relations (where the "
                        "base and hand stand), which refinement's whole-body reach finds, its top-k plans; then the "
                        "whole model for the time left (default 1, all of it, for a learned model, 0 (off) for a "
                        "hand-written expert model; see lamp_pddl/solve/reachfirst.py)")
    p.add_argument("--timeout", type=float, default=120.0, help="seconds for the whole solve")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--backend", default="pinocchio")
    p.add_argument("--json", action="store_true")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary (the exit status and the "
                                                        "written files tell the outcome)")
    p.set_defaults(func=_cmd_solve)

    p = sub.add_parser("quickstart", help="end to end on a built-in default: demos, learn, solve 3 cans, validate")
    p.add_argument("-o", "--output", default="quickstart", help="output directory (default ./quickstart)")
    p.add_argument("--demos", type=int, default=40)
    p.add_argument("--task", default="pack3_layout0")
    p.add_argument("--timeout", type=float, default=300.0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_cmd_quickstart)
