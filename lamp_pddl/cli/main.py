"""The ``lamp-pddl`` command line. It only parses arguments and builds stage configs."""
from __future__ import annotations

import argparse
import json
import sys
from typing import Sequence

import lamp_pddl
from lamp_pddl.errors import InputError, LampError, UnknownBackendError
from lamp_pddl.registry import BACKENDS


def _cmd_backends(args: argparse.Namespace) -> int:
    rows = []
    for name in BACKENDS.names():
        try:
            robots = ", ".join(BACKENDS.get(name).robot_names())
        except Exception as exc:  # a broken third-party backend must not hide the others
            robots = f"unavailable ({type(exc).__name__}: {exc})"
        rows.append((name, robots))
    if args.json:
        print(json.dumps([{"backend": n, "robots": r} for n, r in rows], indent=2))
        return 0
    width = max(len("backend"), *(len(n) for n, _ in rows))
    print(f"{'backend':<{width}}  robots")
    for n, r in rows:
        print(f"{n:<{width}}  {r}")
    return 0


def _cmd_check_backend(args: argparse.Namespace) -> int:
    from lamp_pddl.selfcheck import run_checks

    cls = BACKENDS.get(args.backend)
    robots = [args.robot] if args.robot else list(cls.robot_names())
    unknown = [r for r in robots if r not in cls.robot_names()]
    if unknown:
        raise UnknownBackendError(f"backend {args.backend!r} has no robot {unknown[0]!r}; robots: "
                                  f"{', '.join(cls.robot_names())}")
    results = []
    for robot in robots:
        results += run_checks(cls, robot, seed=args.seed)
    failed = [r for r in results if not r.passed]
    if args.json:
        print(json.dumps([r.__dict__ for r in results], indent=2))
    else:
        print(f"{'robot':<13} {'check':<14} {'result':<6} {'time':>7}  detail")
        for r in results:
            print(f"{r.robot:<13} {r.check:<14} {'PASS' if r.passed else 'FAIL':<6} {r.seconds:6.2f}s  {r.detail}")
        print(f"{len(results) - len(failed)} passed, {len(failed)} failed")
    return 1 if failed else 0


def _cmd_validate(args: argparse.Namespace) -> int:
    from lamp_pddl.dataset import Trajectory
    from lamp_pddl.task import Task
    from lamp_pddl.validate import ValidationConfig, validate_trajectory

    if args.dataset:
        return _validate_dataset(args)
    if not args.task or not args.trajectory:
        raise InputError("TASK TRAJECTORY", "missing", "give a task and a trajectory, or --dataset DIR")
    task = Task.load(args.task)
    traj = Trajectory.load(args.trajectory)
    backend = BACKENDS.get(args.backend)()
    backend.load(task.scene)
    result = validate_trajectory(backend, traj, ValidationConfig(), task=task)
    if args.json:
        print(json.dumps(result.to_dict(), indent=2))
    else:
        print(result)
    return 0 if result.valid else 1


def _cmd_demos(args: argparse.Namespace) -> int:
    from lamp_pddl.demos import DemoConfig, generate_dataset
    from lamp_pddl.demos_summary import format_summary

    if args.n < 1 or args.jobs < 1:
        raise InputError("-n/--jobs", "must be at least 1", "give positive counts")
    cfg = DemoConfig(args.domain, args.n, args.seed, args.jobs)
    summary = generate_dataset(cfg, args.output, quiet=args.quiet)
    print(json.dumps(summary, indent=2) if args.json else format_summary(summary))
    return 0


def _cmd_inspect(args: argparse.Namespace) -> int:
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.demos_summary import format_summary, summarize

    summary = summarize(Dataset.open(args.dataset))
    print(json.dumps(summary, indent=2) if args.json else format_summary(summary))
    return 0


def _cmd_problem(args: argparse.Namespace) -> int:
    from pathlib import Path

    from lamp_pddl.domains import get_domain

    domain = get_domain(args.domain)
    builders = domain.test_tasks()
    if args.list:
        for name, build in builders.items():
            task = build()
            print(f"{name:<28} {len(task.scene.movable):>3} objects  {task.goal.kind if task.goal else '-':<9} "
                  f"{task.description}")
        return 0
    if args.name is None:
        raise InputError("NAME", "missing",
                         f"give a task name or 'all' (the names: `lamp-pddl problem {args.domain} --list`)")
    names = sorted(builders) if args.name == "all" else [args.name]
    unknown = [n for n in names if n not in builders]
    if unknown:
        raise InputError("NAME", f"domain {args.domain} has no test task {unknown[0]!r}",
                         f"see `lamp-pddl problem {args.domain} --list`")
    if not args.output:
        raise InputError("-o", "missing", "give an output file (or a directory with NAME=all)")
    for name in names:
        out = Path(args.output) / f"{name}.yaml" if args.name == "all" else Path(args.output)
        builders[name]().save(out)
        if not args.quiet:
            print(out)
    return 0


def _validate_dataset(args: argparse.Namespace) -> int:
    """Every demo passes the motion checks; successful ones also reach their task's goal."""
    from lamp_pddl.validate import validate_dataset

    rows = validate_dataset(args.dataset, args.backend)
    bad = [r for r in rows if not r["valid"]]
    if args.json:
        print(json.dumps({"demos": len(rows), "invalid": len(bad), "results": rows}, indent=2))
    else:
        for r in bad:
            print(f"demo {r['demo']:05d}: invalid at step {r['step']} [{r['check']}] {r['reason']}")
        print(f"{len(rows) - len(bad)} valid, {len(bad)} invalid of {len(rows)} demos "
              f"({sum(r['success'] for r in rows)} successful, checked against their goals)")
    return 1 if bad else 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="lamp-pddl", description=lamp_pddl.__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"lamp-pddl {lamp_pddl.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("backends", help="list registered backends and their robots")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=_cmd_backends)

    p = sub.add_parser("check-backend", help="run FK/IK/collision/motion self-checks of a backend")
    p.add_argument("--backend", default="pinocchio", help="registered backend name (default: pinocchio)")
    p.add_argument("--robot", help="check only this robot (default: all of the backend's robots)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=_cmd_check_backend)

    p = sub.add_parser("validate", help="check a trajectory against a task: no teleports, no collisions, "
                                        "rigid carrying, supported releases, goal met")
    p.add_argument("task", nargs="?", help="task YAML (lamp_pddl.task/1)")
    p.add_argument("trajectory", nargs="?", help="trajectory .npz (lamp_pddl.demo/1)")
    p.add_argument("--dataset", help="validate every demo of this dataset directory instead")
    p.add_argument("--backend", default="pinocchio")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=_cmd_validate)

    from lamp_pddl.domains import domain_names

    p = sub.add_parser("demos", help="generate scripted demonstrations of a domain's training tasks")
    p.add_argument("domain", choices=domain_names())
    p.add_argument("-n", type=int, required=True, help="number of demos")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--jobs", type=int, default=1, help="parallel processes (results do not depend on it)")
    p.add_argument("-o", "--output", required=True, help="dataset directory (resumed if it exists)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="machine-readable summary")
    p.set_defaults(func=_cmd_demos)

    p = sub.add_parser("problem", help="list or write a domain's test tasks (YAML)")
    p.add_argument("domain", choices=domain_names())
    p.add_argument("name", nargs="?", help="task name, or 'all' to write every task into the -o directory")
    p.add_argument("--list", action="store_true", help="list the domain's test tasks")
    p.add_argument("-o", "--output", help="output file (or directory for 'all')")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_cmd_problem)

    p = sub.add_parser("inspect", help="print statistics of a dataset")
    p.add_argument("dataset")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_inspect)

    from lamp_pddl.cli import eval_cmds, learn_cmds, solve_cmds

    learn_cmds.add_commands(sub)
    solve_cmds.add_commands(sub)
    eval_cmds.add_commands(sub)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised in the main thread like Ctrl-C's KeyboardInterrupt.

    Python's default for SIGTERM is to die on the spot, which orphans an evaluation's worker
    processes and their planners (they ran on for minutes, writing into the results directory).
    As an exception it unwinds instead: joblib kills its workers' process trees, the planner
    wrappers kill the process groups they started, and files are only ever replaced whole.
    """

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _raise_terminated(signum, _frame):
    raise Terminated(signum)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    import signal
    import threading

    in_main = threading.current_thread() is threading.main_thread()  # signal.signal works there only
    previous = signal.signal(signal.SIGTERM, _raise_terminated) if in_main else None
    try:
        return args.func(args)
    except KeyboardInterrupt as exc:
        signum = getattr(exc, "signum", signal.SIGINT)
        print(f"lamp-pddl: interrupted by {signal.Signals(signum).name}; the files written so far are complete "
              "(`evaluate` and `demos` go on from them when run again)", file=sys.stderr)
        return 128 + signum
    except BrokenPipeError:  # e.g. `lamp-pddl problem keva --list | head`: the reader left, not an error
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except LampError as exc:
        print(f"lamp-pddl: error: {exc}", file=sys.stderr)
        return 2
    finally:
        if in_main:
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
