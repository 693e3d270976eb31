"""Solve times per domain and task size: abstraction / task planning / refinement, and the top-k table.

For each domain it learns a model from ``DATA/<domain><n>`` (generated first if missing, like
bench_learn), solves the domain's test tasks (``--tasks`` names, default all) with the chosen plan
generators, and prints one row per (task, generator): status, objects, plan length, plans tried,
samples, and seconds split into abstraction, task planning, refinement and total. Every solved
trajectory has passed the validator (the solver validates before it reports ``solved``).
Targets (issue 5): Keva 30 planks and Cafe 20 cans each <= 120 s end to end.

Run: ``python benchmarks/bench_solve.py [--domains packing] [--tasks pack2_layout0,pack4_layout0]
[--topk oneshot,kstar] [--timeout 300]``
"""
import argparse
import subprocess
import sys
import tempfile
from pathlib import Path


def main() -> None:
    from lamp_pddl.domains import get_domain
    from lamp_pddl.learn.pipeline import learn
    from lamp_pddl.solve.run import solve_task

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", default="packing")
    ap.add_argument("--tasks", default="all")
    ap.add_argument("--topk", default="oneshot")
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--data", default=str(Path(tempfile.gettempdir()) / "lamp_bench"))
    args = ap.parse_args()
    print(f"{'domain':<8} {'task':<22} {'topk':<8} {'status':<18} {'objs':>4} {'plan':>4} {'plans':>5} "
          f"{'samples':>7} {'abstr':>6} {'plan s':>7} {'refine':>7} {'total':>7}")
    for name in [d for d in args.domains.split(",") if d]:
        root = Path(args.data) / f"{name}{args.n}"
        if not (root / "manifest.json").is_file():
            subprocess.run([sys.executable, "-m", "lamp_pddl", "demos", name, "-n", str(args.n), "--seed", "0",
                            "--jobs", "2", "-o", str(root), "--quiet"], check=True, stdout=subprocess.DEVNULL)
        model, _ = learn(root)
        domain = get_domain(name)
        tasks = domain.test_tasks()
        names = list(tasks) if args.tasks == "all" else args.tasks.split(",")
        for tname in names:
            task = tasks[tname]()
            for topk in args.topk.split(","):
                with tempfile.TemporaryDirectory() as out:
                    r = solve_task(model, task, out, topk=topk, timeout=args.timeout)
                t = r.times
                print(f"{name:<8} {tname:<22} {topk:<8} {r.status:<18} {r.n_objects:>4} {len(r.plan):>4} "
                      f"{r.plans_tried:>5} {r.samples:>7} {t['abstraction']:>6.2f} {t['task_planning']:>7.2f} "
                      f"{t['refinement']:>7.2f} {t['total']:>7.2f}", flush=True)


if __name__ == "__main__":
    main()
