"""Demonstration throughput per domain: demos per minute, single process and with --jobs.

Generates ``--n`` demos of each domain into a temporary directory with the same code path as
``lamp-pddl demos`` (planning, recording, atomic writes; no validation), and prints demos/min,
the success fraction and the mean number of recorded steps. Targets (issue 3): >= 100
demos/min for packing and keva, >= 30 for the Tiago domains (cafe, dinner, jenga).

Run: ``python benchmarks/bench_demos.py [--domains packing,keva] [--n 30] [--jobs 1]``
"""
import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import platform  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

from lamp_pddl.demos import DemoConfig, generate_dataset  # noqa: E402
from lamp_pddl.domains import domain_names  # noqa: E402

TARGETS = {"packing": 100, "keva": 100, "cafe": 30, "dinner": 30, "jenga": 30}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", default=",".join(domain_names()))
    ap.add_argument("--n", type=int, default=30, help="demos per domain")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    print(f"python {platform.python_version()}  cpu_count {os.cpu_count()}  jobs {args.jobs}  demos/domain {args.n}")
    print(f"{'domain':<9} {'demos/min':>10} {'target':>7} {'':4} {'success':>8} {'steps/demo':>11} {'seconds':>8}")
    for name in [d.strip() for d in args.domains.split(",") if d.strip()]:
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            try:
                s = generate_dataset(DemoConfig(name, args.n, args.seed, args.jobs), tmp, quiet=True)
            except ModuleNotFoundError as exc:
                print(f"{name:<9} not available ({exc})")
                continue
            dt = time.perf_counter() - t0
        rate = 60.0 * s["demos"] / dt
        target = TARGETS.get(name, 0)
        print(f"{name:<9} {rate:>10.1f} {'>= ' + str(target):>7} {'ok' if rate >= target else 'MISS':<4} "
              f"{s['successful']:>3}/{s['demos']:<4} {s['steps'] / max(s['demos'], 1):>11.0f} {dt:>8.1f}")


if __name__ == "__main__":
    main()
