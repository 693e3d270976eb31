"""Solve times per domain and task size: abstraction / task planning / refinement, and the top-k table.

For each domain it learns a model from ``DATA/<domain><n>`` (generated first if missing, like
bench_learn), solves the domain's test tasks (``--tasks`` names, default all; one list may name tasks
of several domains, each domain solving the ones it has) with the chosen plan
generators, and prints one row per (task, model, generator): status, objects, plan length, plans tried,
samples, and seconds split into abstraction, task planning, refinement, validation (of a solved
plan) and total. Every solved
trajectory has passed the validator (the solver validates before it reports ``solved``).
``--models learned,expert`` also solves every task with the domain's hand-written expert model
(``domains/<name>/expert``, the STAMP baseline) and prints the learned/expert total-time ratio.
Targets (issue 5): Keva 30 planks and Cafe 20 cans each <= 120 s end to end; learned/expert <= 1.5.

Run: ``python benchmarks/bench_solve.py [--domains packing] [--tasks pack2_layout0,pack4_layout0]
[--topk oneshot,kstar] [--models learned,expert] [--timeout 300]``
"""
import argparse
import subprocess
import sys
import tempfile
from pathlib import Path


def main() -> None:
    from lamp_pddl.domains import get_domain
    from lamp_pddl.expert import expert_dir, load_expert
    from lamp_pddl.learn.pipeline import learn
    from lamp_pddl.solve.run import solve_task

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", default="packing")
    ap.add_argument("--tasks", default="all")
    ap.add_argument("--topk", default="oneshot")
    ap.add_argument("--models", default="learned", help="learned, expert or learned,expert")
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--data", default=str(Path(tempfile.gettempdir()) / "lamp_bench"))
    args = ap.parse_args()
    domains = [d for d in args.domains.split(",") if d]
    wanted = None if args.tasks == "all" else [t for t in args.tasks.split(",") if t]
    if wanted:  # one list for all domains: each domain solves the names it has
        unknown = [t for t in wanted if not any(t in get_domain(d).test_tasks() for d in domains)]
        if unknown:
            ap.error(f"no test task {', '.join(unknown)} in {', '.join(domains)} (lamp-pddl problem DOMAIN --list)")
    print(f"{'domain':<8} {'task':<22} {'model':<7} {'topk':<8} {'status':<18} {'objs':>4} {'plan':>4} {'plans':>5} "
          f"{'samples':>7} {'abstr':>6} {'plan s':>7} {'refine':>7} {'valid':>6} {'total':>7}")
    for name in domains:
        tasks = get_domain(name).test_tasks()
        names = list(tasks) if wanted is None else [t for t in wanted if t in tasks]
        if not names:
            continue
        root = Path(args.data) / f"{name}{args.n}"
        if not (root / "manifest.json").is_file():
            subprocess.run([sys.executable, "-m", "lamp_pddl", "demos", name, "-n", str(args.n), "--seed", "0",
                            "--jobs", "2", "-o", str(root), "--quiet"], check=True, stdout=subprocess.DEVNULL)
        kinds = args.models.split(",")
        models = {}
        if "learned" in kinds:
            models["learned"] = learn(root)[0]
        if "expert" in kinds:
            models["expert"] = load_expert(expert_dir(name))
        for tname in names:
            task = tasks[tname]()
            for topk in args.topk.split(","):
                totals = {}
                for kind, model in models.items():
                    with tempfile.TemporaryDirectory() as out:
                        r = solve_task(model, task, out, topk=topk, timeout=args.timeout)
                    t = r.times
                    totals[kind] = t["total"] if r.status == "solved" else None
                    print(f"{name:<8} {tname:<22} {kind:<7} {topk:<8} {r.status:<18} {r.n_objects:>4} "
                          f"{len(r.plan):>4} {r.plans_tried:>5} {r.samples:>7} {t['abstraction']:>6.2f} "
                          f"{t['task_planning']:>7.2f} {t['refinement']:>7.2f} {t.get('validation', 0.0):>6.2f} "
                          f"{t['total']:>7.2f}", flush=True)
                if totals.get("learned") and totals.get("expert"):
                    print(f"{name:<8} {tname:<22} learned/expert total time {totals['learned'] / totals['expert']:.2f}")


if __name__ == "__main__":
    main()
