"""Learning time and peak memory per domain for a 200-demo dataset (issue 4 targets: <= 30 s, <= 1.5 GB).

For each domain it uses ``DATA/<domain><n>`` if that dataset exists, else generates it there
first (``lamp-pddl demos <domain> -n <n> --seed 0 --jobs 2``; generation is not timed). Each
learn runs in a fresh Python process that reports its own peak RSS, so domains do not share
memory or warm caches. Prints seconds per stage, total, peak RSS and the model's size.

Run: ``python benchmarks/bench_learn.py [--domains packing,keva] [--n 200] [--data /tmp/lamp_bench]``
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

CHILD = r"""
import json, resource, sys, time
from lamp_pddl.learn.pipeline import learn
t0 = time.perf_counter()
model, stats = learn(sys.argv[1])
total = time.perf_counter() - t0
print(json.dumps({"times": stats["times"], "total": total, "successful": stats["successful"],
                  "steps": stats["steps"], "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "relations": sum(len(r) + 1 for r in model.regions.values()),
                  "free": sum(len(model.regions[t]) for t in model.free_pairs), "actions": len(model.actions)}))
"""


def main() -> None:
    from lamp_pddl.domains import domain_names

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", default=",".join(domain_names()))
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--data", default=str(Path(tempfile.gettempdir()) / "lamp_bench"))
    args = ap.parse_args()
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    print(f"{'domain':<8} {'used':>6} {'steps':>8} {'seconds':>8} {'<=30':>5} {'peak MB':>8} {'<=1536':>6} "
          f"{'relations':>9} {'free':>5} {'actions':>7}  stages (s)")
    for name in [d.strip() for d in args.domains.split(",") if d.strip()]:
        root = Path(args.data) / f"{name}{args.n}"
        if not (root / "manifest.json").is_file() or len(list((root / "demos").glob("*.npz"))) < args.n:
            subprocess.run([sys.executable, "-m", "lamp_pddl", "demos", name, "-n", str(args.n), "--seed", "0",
                            "--jobs", "2", "-o", str(root), "--quiet"], check=True, env=env,
                           stdout=subprocess.DEVNULL)
        out = subprocess.run([sys.executable, "-c", CHILD, str(root)], check=True, env=env, capture_output=True,
                             text=True)
        r = json.loads(out.stdout.strip().splitlines()[-1])
        stages = ", ".join(f"{k} {v:.1f}" for k, v in r["times"].items())
        print(f"{name:<8} {r['successful']:>6} {r['steps']:>8} {r['total']:>8.1f} "
              f"{'ok' if r['total'] <= 30 else 'MISS':>5} {r['rss_mb']:>8.0f} {'ok' if r['rss_mb'] <= 1536 else 'MISS':>6} "
              f"{r['relations']:>9} {r['free']:>5} {r['actions']:>7}  {stages}")


if __name__ == "__main__":
    main()
