"""The refiner's cheap checks before IK and motion: what they cost and what they save (Cafe, Tiago).

1. ``check_support`` (:mod:`lamp_pddl.support`): ms per call for a can resting on the counter
   and for one hanging 3 cm over it. The refiner calls it on every placement candidate before
   a release (``_predicted_grades``), hundreds per step.
2. ``arm_reach`` (:mod:`lamp_pddl.solve.armreach`): the seconds to build the reach table, then
   arm-only targets around the base (gripper level, 0.3-1.8 m away, every heading, 0.4-1.4 m
   high): how many it refuses, what an IK search costs on them, and how many of the refused
   ones IK reaches after all (must be 0: a refusal is meant to be sure).
3. ``tool_collides`` (``backends/pinocchio/world.py``, before every collision-free IK): Keva,
   Panda, a plank held in a face grasp 0-4 cm off its centre, stood on end at the test
   structure's first slot in every turn of the plank: how many targets it refuses (the hand or
   the plank in the table), microseconds per check (and the first after a grasp, which builds
   the pairs' geometry data), what the IK search it saves costs, and how
   many of the refused targets IK (without the check) reaches collision-free after all (must be 0).

Threads are pinned to one (numbers are per core).
Run: ``python benchmarks/bench_refine_checks.py [--targets N] [--calls N] [--grasps N]``.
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


def bench_tool(n: int, seed: int = 0) -> dict:
    from lamp_pddl.backends.pinocchio.ik import solve_ik
    from lamp_pddl.domains.keva import face_grasp

    task = get_domain("keva").test_task("single_pi_3")
    b = create_backend()
    b.load(task.scene)
    b.set_state(task.initial)
    robot, world = b._need()
    plank = "plank1"
    slot = task.goal.anchor @ task.goal.slots[0][1]  # a leg on end
    turns = [Pose((0.0, 0.0, 0.0), q) for q in ((0, 0, 0, 1), (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0))]
    rng = np.random.default_rng(seed)
    cfg = IKConfig(seed=seed)
    out = dict(n=0, refused=0, check_us=0.0, ik_ms=0.0, reached_refused=0, kept=0, reached_kept=0, rebuild_ms=0.0)
    for _ in range(n):
        grasp = face_grasp(float(rng.uniform(-0.04, 0.04)), float(rng.uniform(-np.pi, np.pi)), 0.017)
        world.attach(plank, "gripper", grasp.inverse())
        t = time.perf_counter()
        world.tool_collides("gripper", slot @ grasp)  # the first check after a grasp builds its pair data
        out["rebuild_ms"] += 1000 * (time.perf_counter() - t)
        for turn in turns:
            target = slot @ turn @ grasp
            t = time.perf_counter()
            hit = world.tool_collides("gripper", target)
            out["check_us"] += 1e6 * (time.perf_counter() - t)
            t = time.perf_counter()
            try:
                solve_ik(robot, "gripper", target, None, cfg, b._lower, b._upper,
                         lambda qp: world.collides(qp, moving_only=True))
                reached = True
            except BackendError:
                reached = False
            out["n"] += 1
            if hit:
                out["refused"] += 1
                out["ik_ms"] += 1000 * (time.perf_counter() - t)
                out["reached_refused"] += reached
            else:
                out["kept"] += 1
                out["reached_kept"] += reached
        world.detach(plank, task.initial.poses[plank])
    out["check_us"] /= max(1, out["n"])
    out["rebuild_ms"] /= max(1, n)
    out["ik_ms"] /= max(1, out["refused"])
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=200, help="arm-only targets around the base")
    ap.add_argument("--calls", type=int, default=200, help="check_support calls per case")
    ap.add_argument("--grasps", type=int, default=25, help="Keva face grasps (four turns each) for tool_collides")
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
    t = bench_tool(args.grasps)
    print(f"tool_collides (Keva, Panda, a plank stood on end from a face grasp): {t['check_us']:.0f} us per check, "
          f"{t['rebuild_ms']:.1f} ms for the first after each grasp (its pair data)")
    print(f"  {t['n']} targets: {t['refused']} refused, an IK search on them {t['ik_ms']:.1f} ms each, "
          f"reached collision-free by IK anyway {t['reached_refused']} (must be 0)")
    print(f"  {t['kept']} kept: IK reached {t['reached_kept']} of them")


if __name__ == "__main__":
    main()
