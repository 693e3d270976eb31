"""Top-k plan generators side by side on learned planning problems: seconds and plans for k = 1, 5, 20.

For each domain it learns a model from ``DATA/<domain><n>`` (like bench_learn/bench_solve; the
dataset must exist), builds the planning problem of each named test task exactly as the solver
does (:func:`lamp_pddl.solve.solver.task_problem`) and times every registered generator
(``oneshot`` = Fast Downward with forbid-iterative, ``kstar``, ``symk``): the median of
``--reps`` runs, the number of plans found and their lengths (first..last). Task planning only;
``bench_solve.py --topk`` gives the end-to-end comparison with refinement. ``--fd-searches``
names the Fast Downward searches the ``oneshot`` rows run (one row each, e.g.
``lama-first,lama-first-typed``; :data:`lamp_pddl.solve.planners.FAST_DOWNWARD_SEARCHES`).

Run: ``python benchmarks/bench_topk.py [--domains packing] [--tasks pack2_layout0,pack4_layout0]
[--planners oneshot,kstar,symk] [--fd-searches lama-first,lama-first-typed] [--ks 1,5,20] [--reps 3]
[--data DIR]``
"""
import argparse
import statistics
import tempfile
import time
from pathlib import Path

DEFAULT_TASKS = {"packing": "pack2_layout0,pack4_layout0", "cafe": "cafe2_s2_l0,cafe8_s4_l0",
                 "dinner": "dinner_b1g1_l0,dinner_b2g2_l0"}


def main() -> None:
    from lamp_pddl.domains import get_domain
    from lamp_pddl.learn.pipeline import learn
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.planners import PLANNERS, PlannerTimeout
    from lamp_pddl.solve.solver import task_problem

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", default="packing")
    ap.add_argument("--tasks", default="", help="comma-separated test task names (default: two per domain)")
    ap.add_argument("--planners", default="oneshot,kstar,symk")
    ap.add_argument("--fd-searches", default="lama-first-typed", help="Fast Downward searches of the oneshot rows")
    ap.add_argument("--ks", default="1,5,20")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--data", default=str(Path(tempfile.gettempdir()) / "lamp_bench"))
    args = ap.parse_args()
    print(f"{'domain':<8} {'task':<18} {'planner':<25} {'k':>3} {'median s':>9} {'min s':>6} {'max s':>6} "
          f"{'plans':>5} {'lengths':>9}")
    for name in [d for d in args.domains.split(",") if d]:
        model, _ = learn(Path(args.data) / f"{name}{args.n}", quiet=True)
        tasks = get_domain(name).test_tasks()
        for tname in (args.tasks or DEFAULT_TASKS.get(name, next(iter(tasks)))).split(","):
            task = tasks[tname]()
            backend = create_backend()
            backend.load(task.scene)
            _, domain, problem, _ = task_problem(model, task, backend)
            generators = [(f"oneshot/{search}", PLANNERS.get(pname)(search=search))
                          for pname in args.planners.split(",") if pname == "oneshot"
                          for search in args.fd_searches.split(",")]
            generators += [(pname, PLANNERS.get(pname)()) for pname in args.planners.split(",") if pname != "oneshot"]
            for pname, planner in generators:
                for k in (int(x) for x in args.ks.split(",")):
                    secs, plans = [], []
                    for _ in range(args.reps):
                        t0 = time.monotonic()
                        try:
                            plans = list(planner.plans(domain, problem, k, args.timeout))
                        except PlannerTimeout:
                            plans = []
                        secs.append(time.monotonic() - t0)
                    lengths = f"{len(plans[0])}..{len(plans[-1])}" if plans else "-"
                    print(f"{name:<8} {tname:<18} {pname:<25} {k:>3} {statistics.median(secs):>9.2f} "
                          f"{min(secs):>6.2f} {max(secs):>6.2f} {len(plans):>5} {lengths:>9}", flush=True)


if __name__ == "__main__":
    main()
