"""The refiner's cheap checks before IK and motion: what they cost and what they save (Cafe, Tiago).

1. ``check_support`` (:mod:`lamp_pddl.support`): ms per call for a can resting on the counter
   and for one hanging 3 cm over it. The refiner calls it on every placement candidate before
   a release (``_predicted_grades``), hundreds per step.
2. ``arm_reach`` (:mod:`lamp_pddl.solve.armreach`): the seconds to build the reach table, then
   arm-only targets around the base (gripper level, 0.3-1.8 m away, every heading, 0.4-1.4 m
   high): how many it refuses, what an IK search costs on them, and how many of the refused
   ones IK reaches after all (must be 0: a refusal is meant to be sure).

Threads are pinned to one (numbers are per core).
Run: ``python benchmarks/bench_refine_checks.py [--targets N] [--calls N]``.
"""
import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from lamp_pddl.backend import IKConfig  # noqa: E402
from lamp_pddl.domains import get_domain  # noqa: E402
from lamp_pddl.errors import BackendError  # noqa: E402
from lamp_pddl.geometry import Pose  # noqa: E402
from lamp_pddl.registry import create_backend  # noqa: E402
from lamp_pddl.solve.armreach import arm_reach  # noqa: E402
from lamp_pddl.support import check_support  # noqa: E402


def bench_support(task, calls: int) -> list[tuple[str, float, bool]]:
    scene = task.scene
    can = scene.movable[0].name
    counter = next(f for f in scene.fixed if f.spec.name == "counter")
    top = counter.pose.position[2] + counter.spec.shape.half_extents[2]
    half = scene.body(can).shape.half_extents[2]
    others = [(f.spec, f.pose) for f in scene.fixed]
    others += [(scene.body(n), p) for n, p in task.initial.poses.items() if n != can]
    out = []
    for label, dz in (("can on the counter", 0.0), ("can 3 cm above it", 0.03)):
        pose = Pose((counter.pose.position[0], counter.pose.position[1], top + half + dz))
        check_support(scene.body(can), pose, others)  # first call: surface points, imports
        t = time.perf_counter()
        for _ in range(calls):
            ok = check_support(scene.body(can), pose, others).supported
        out.append((label, 1000 * (time.perf_counter() - t) / calls, ok))
    return out


def bench_reach(task, n: int, seed: int = 0) -> dict:
    b = create_backend()
    b.load(task.scene)
    b.set_state(task.initial)
    t = time.perf_counter()
    reach = arm_reach(b, "gripper", "base")
    built = time.perf_counter() - t
    q0 = np.array(task.initial.joints, dtype=float)
    base = b.forward_kinematics(q0, ["base"])["base"]
    grip = b.forward_kinematics(q0, ["gripper"])["gripper"]
    rng = np.random.default_rng(seed)
    refused, ik_time, reached_refused, reached_kept, kept = 0, 0.0, 0, 0, 0
    for _ in range(n):
        r, a, z = rng.uniform(0.3, 1.8), rng.uniform(-np.pi, np.pi), rng.uniform(0.4, 1.4)
        rel = np.array([r * np.cos(a), r * np.sin(a), z])
        target = Pose(tuple((base @ Pose(tuple(rel))).position), grip.quaternion)
        ok = reach.reaches(rel)
        t = time.perf_counter()
        try:
            b.inverse_kinematics("gripper", target, q_seed=q0,
                                 config=IKConfig(seed=seed, restarts=10, active_joints=tuple(b.arm_joints)))
            hit = True
        except BackendError:
            hit = False
        dt = time.perf_counter() - t
        if ok:
            kept += 1
            reached_kept += hit
        else:
            refused += 1
            ik_time += dt
            reached_refused += hit
    return dict(built=built, n=n, refused=refused, ik_ms=1000 * ik_time / max(1, refused),
                reached_refused=reached_refused, kept=kept, reached_kept=reached_kept)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=200, help="arm-only targets around the base")
    ap.add_argument("--calls", type=int, default=200, help="check_support calls per case")
    args = ap.parse_args()
    task = get_domain("cafe").test_task(2, 2, 0)
    print("check_support (Cafe can, per call)")
    for label, ms, ok in bench_support(task, args.calls):
        print(f"  {label:22s} {ms:6.2f} ms  supported={ok}")
    r = bench_reach(task, args.targets)
    print(f"arm_reach (Tiago): table built in {r['built']:.2f} s")
    print(f"  {r['n']} targets: {r['refused']} refused, an IK search on them {r['ik_ms']:.1f} ms each, "
          f"reached by IK anyway {r['reached_refused']} (must be 0)")
    print(f"  {r['kept']} kept: IK reached {r['reached_kept']} of them")


if __name__ == "__main__":
    main()
