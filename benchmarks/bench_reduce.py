"""Plan reduction (greedy action elimination) on real first plans: seconds with and without its shortcuts.

The solver reduces every plan Fast Downward returns, and every replan's, before refining it
(:mod:`lamp_pddl.solve.reduce`); on learned Cafe plans of 300-400 steps a replay of every try
is O(n^2) step applications. For each task it builds the planning problem as the solver does
(:func:`lamp_pddl.solve.solver.task_problem`), takes the first plan of the default generator
(Fast Downward, ``lama-first-typed``), and times ``reduce_plan`` with its shortcuts (a try that
rejoins the plan's own states succeeds at once; one that drops the last adder of a false goal
atom fails at once) and without (every try replayed to the end): the median of ``--reps`` runs,
the plan's length before and after, and whether both give the same plan (they must).

``--model`` is a learned model directory or ``expert:DOMAIN``; without it, a model is learned
from ``DATA/<domain><n>`` (like bench_topk; the dataset must exist).

Run: ``python benchmarks/bench_reduce.py --domain cafe [--model DIR] [--tasks cafe8_s4_l0,cafe16_s6_l0]
[--reps 3] [--timeout 120] [--data DIR] [--n 200]``
"""
import argparse
import statistics
import time

from _models import add_model_args, load_model

DEFAULT_TASKS = {"cafe": "cafe8_s4_l0,cafe16_s6_l0,cafe20_s6_l0", "packing": "pack4_layout0",
                 "dinner": "dinner_b4g4_l0", "keva": "pi_tower_9", "jenga": "jenga_tower_18"}


def main() -> None:
    from lamp_pddl.domains import get_domain
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.planners import PLANNERS, PlannerTimeout
    from lamp_pddl.solve.reduce import reduce_plan
    from lamp_pddl.solve.solver import task_problem

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_model_args(ap, "cafe")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=120.0, help="Fast Downward's limit per first plan")
    args = ap.parse_args()
    model = load_model(args)
    tasks = get_domain(args.domain).test_tasks()
    print(f"{'task':<18} {'steps':>5} {'reduced':>7} {'shortcuts s':>11} {'replay s':>9} {'speed-up':>8} {'same':>5}")
    for name in (args.tasks or DEFAULT_TASKS.get(args.domain, next(iter(tasks)))).split(","):
        task = tasks[name]()
        backend = create_backend()
        backend.load(task.scene)
        _, domain, problem, _ = task_problem(model, task, backend)
        try:
            plan = next(iter(PLANNERS.get("oneshot")().plans(domain, problem, 1, args.timeout)), None)
        except PlannerTimeout:
            plan = None
        if plan is None:
            print(f"{name:<18} no plan within {args.timeout:.0f} s", flush=True)
            continue
        times, outs = {}, {}
        for shortcuts in (True, False):
            secs = []
            for _ in range(args.reps):
                t0 = time.perf_counter()
                outs[shortcuts] = reduce_plan(plan, problem.init, problem.goal, shortcuts=shortcuts)
                secs.append(time.perf_counter() - t0)
            times[shortcuts] = statistics.median(secs)
        print(f"{name:<18} {len(plan):>5} {len(outs[True]):>7} {times[True]:>11.3f} {times[False]:>9.3f} "
              f"{times[False] / max(times[True], 1e-9):>7.1f}x {str(outs[True] == outs[False]):>5}", flush=True)


if __name__ == "__main__":
    main()
