"""Single-core throughput benchmark of the Pinocchio backend, per robot.

What it measures, and why:

1. Collision checks/s against a scene of 20 fixed 5 cm cubes and a table, over a fixed set of
   random collision-free configurations (the worst case: no early exit on a first contact).
   ``config_collides(q)`` (moving bodies only) is what OMPL's validity checker and the path
   re-check call thousands of times per plan; ``in_collision()`` is the full state check.
2. IK solves/s and success rate over 200 reachable targets (FK of random collision-free
   configurations; Tiago's base fixed at the origin for sampling, free to move in the IK),
   ``IKConfig(collision_free=False)``. A success also needs FK(result) within 1 mm / 0.01 rad.
3. RRTConnect on a fixed table-top query set: top-down gripper poses on either side of a wall
   on a table, each endpoint an IK solution. Reports the total ``plan_motion`` time, the OMPL
   ``solve`` share from ``last_motion_stats`` and the success count.

These are the inner loops of demonstration generation and refinement, so they bound how fast
everything above the backend can run. Threads are pinned to one (numbers are per core).
Run: ``python benchmarks/bench_backend.py [--robots panda,tiago] [--quick]``.
"""
import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from lamp_pddl.backend import IKConfig, MotionConfig  # noqa: E402
from lamp_pddl.errors import IKFailure, MotionPlanningFailure  # noqa: E402
from lamp_pddl.geometry import Pose  # noqa: E402
from lamp_pddl.registry import create_backend  # noqa: E402
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene  # noqa: E402
from lamp_pddl.shapes import Box  # noqa: E402

ROBOTS = ("panda", "tiago", "free_gripper")
TOP_DOWN = (1.0, 0.0, 0.0, 0.0)  # (x, y, z, w): half turn about x, gripper z pointing down
# Per robot: table centre x, table top height z, table size.  The Panda (and the free gripper,
# which shares its scene) stands on the table at the origin; Tiago's table is in front of its base.
LAYOUT = {
    "panda": dict(table_x=0.35, top=0.0, size=(1.3, 1.4, 0.05), work_x=0.5),
    "free_gripper": dict(table_x=0.35, top=0.0, size=(1.3, 1.4, 0.05), work_x=0.5),
    "tiago": dict(table_x=0.85, top=0.65, size=(0.6, 1.2, 0.05), work_x=0.8),
}
TARGETS = {"collision": 10_000.0, "ik": 200.0, "rrt_ms": 50.0}
IK_POS_TOL, IK_ROT_TOL = 1e-3, 1e-2


def fixed(name: str, size, pos) -> FixedObject:
    return FixedObject(ObjectSpec(name, "box", Box(tuple(size))), Pose(tuple(float(v) for v in pos)))


def make_scene(robot: str, kind: str) -> Scene:
    """``boxes``: table + 20 seeded 5 cm cubes; ``wall``: table + a wall across its middle."""
    lay = LAYOUT[robot]
    top, size = lay["top"], lay["size"]
    bodies = [fixed("table", size, (lay["table_x"], 0.0, top - size[2] / 2))]
    if kind == "boxes":
        rng = np.random.default_rng(1234)
        x0 = 0.3 if robot != "tiago" else 0.4
        for i in range(20):
            p = rng.uniform([x0, -0.4, top + 0.05], [x0 + 0.5, 0.4, top + 0.6])
            bodies.append(fixed(f"cube{i}", (0.05,) * 3, p))
    else:
        bodies.append(fixed("wall", (0.3, 0.02, 0.3), (lay["work_x"], 0.0, top + 0.15)))
    return Scene(f"bench-{kind}", ("box",), tuple(bodies), (), RobotSpec(robot))


def load(robot: str, kind: str):
    b = create_backend("pinocchio")
    b.load(make_scene(robot, kind))
    return b


def free_configs(b, n: int, rng, fix_base: bool = False) -> list[np.ndarray]:
    lo, hi = b.joint_limits
    if fix_base:  # Tiago: base at x = y = yaw = 0
        lo[:3] = hi[:3] = 0.0
    out = []
    while len(out) < n:
        q = rng.uniform(lo, hi)
        if not b.config_collides(q):
            out.append(q)
    return out


def timed(fn, *args) -> float:
    t0 = time.perf_counter()
    fn(*args)
    return time.perf_counter() - t0


def bench_collision(robot: str, n: int, passes: int = 3) -> dict:
    """Checks/s of the best of ``passes`` passes over the same configurations (VM noise)."""
    b = load(robot, "boxes")
    qs = free_configs(b, n, np.random.default_rng(0))
    states = [b.get_state().with_joints(q) for q in qs]

    def full(state) -> float:
        b.set_state(state)  # untimed: only the check itself is measured
        return timed(b.in_collision)

    t_cfg = min(sum(timed(b.config_collides, q) for q in qs) for _ in range(passes))
    t_full = min(sum(full(s) for s in states) for _ in range(passes))
    return {"cfg": n / t_cfg, "full": n / t_full}


def bench_ik(robot: str, n: int) -> dict:
    b = load(robot, "boxes")
    qs = free_configs(b, n, np.random.default_rng(1), fix_base=(robot == "tiago"))
    targets = [b.forward_kinematics(q, ["gripper"])["gripper"] for q in qs]
    cfg = IKConfig(collision_free=False)
    ok, elapsed = 0, 0.0
    for target in targets:
        t0 = time.perf_counter()
        try:
            q = b.inverse_kinematics("gripper", target, config=cfg)
        except IKFailure:
            q = None
        elapsed += time.perf_counter() - t0
        if q is not None:
            dp, da = b.forward_kinematics(q, ["gripper"])["gripper"].distance(target)
            ok += dp <= IK_POS_TOL and da <= IK_ROT_TOL
    out_x = 0.0 if robot == "tiago" else 1.5
    far = [Pose((t.position[0] + out_x, t.position[1], t.position[2] + 1.2), t.quaternion) for t in targets]
    fail, t_far = 0, 0.0
    for target in far:
        t0 = time.perf_counter()
        try:
            b.inverse_kinematics("gripper", target, config=cfg)
        except IKFailure:
            fail += 1
        t_far += time.perf_counter() - t0
    return {"rate": n / elapsed, "ok": ok, "n": n, "far_ms": 1e3 * t_far / n, "far_failed": fail}


def rrt_queries(b, robot: str, n: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """``n`` (start, goal) pairs: collision-free IK solutions of top-down poses either side of the wall."""
    lay = LAYOUT[robot]
    rng = np.random.default_rng(7)
    cfg = IKConfig(collision_free=True)
    # a table-top query of a mobile manipulator is an arm motion with the base parked (driving
    # is planned separately): the goal keeps the start's base, and planning uses arm_joints
    goal_cfg = IKConfig(collision_free=True, active_joints=tuple(b.arm_joints))
    out = []
    for _ in range(50 * n):
        if len(out) == n:
            break
        side = rng.choice([-1.0, 1.0])
        poses = [Pose((lay["work_x"] + rng.uniform(-0.1, 0.1), s * rng.uniform(0.15, 0.3),
                       lay["top"] + rng.uniform(0.08, 0.2)), TOP_DOWN) for s in (side, -side)]
        try:
            qa = b.inverse_kinematics("gripper", poses[0], config=cfg)
            qb = b.inverse_kinematics("gripper", poses[1], q_seed=qa, config=goal_cfg)
        except IKFailure:
            continue
        out.append((qa, qb))
    return out


def bench_rrt(robot: str, n: int, mcfg: MotionConfig) -> dict:
    b = load(robot, "wall")
    queries = rrt_queries(b, robot, n)
    total, solve, simp, dense, ok, straight = [], [], [], [], 0, 0
    for k, (qa, qb) in enumerate(queries):
        cfg = dataclasses.replace(mcfg, seed=k, active_joints=tuple(b.arm_joints))
        t0 = time.perf_counter()
        try:
            b.plan_motion(qb, q_start=qa, config=cfg)
            ok += 1
        except MotionPlanningFailure:
            pass
        total.append(time.perf_counter() - t0)
        st = b.last_motion_stats
        solve.append(st.get("solve", np.nan))
        simp.append(st.get("simplify", np.nan))
        dense.append(st.get("densify_check", np.nan))
        straight += bool(st.get("straight_line"))
    ms = lambda v, p=50: 1e3 * float(np.percentile(v, p)) if v else float("nan")  # noqa: E731
    return {"n": len(queries), "asked": n, "ok": ok, "straight": straight, "med": ms(total),
            "p90": ms(total, 90), "solve": ms(solve), "simplify": ms(simp), "dense": ms(dense)}


def verdict(value: float, target: float, higher_is_better: bool = True) -> str:
    good = value >= target if higher_is_better else value <= target
    return "ok" if good else "MISS"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robots", default=",".join(ROBOTS), help="comma-separated subset of " + ",".join(ROBOTS))
    ap.add_argument("--quick", action="store_true", help="fewer samples (smoke run)")
    args = ap.parse_args()
    robots = [r.strip() for r in args.robots.split(",") if r.strip()]
    bad = [r for r in robots if r not in ROBOTS]
    if bad:
        ap.error(f"unknown robot(s) {bad}; choose from {list(ROBOTS)}")
    n_col, n_ik, n_rrt = (200, 50, 4) if args.quick else (2000, 200, 10)
    mcfg = MotionConfig(timeout=2.0, attempts=2)

    import pinocchio  # noqa: PLC0415
    print(f"python {platform.python_version()}  numpy {np.__version__}  pinocchio {pinocchio.__version__}  "
          f"cpu_count {os.cpu_count()}  {platform.machine()}  threads OMP/OPENBLAS/MKL="
          f"{os.environ['OMP_NUM_THREADS']}/{os.environ['OPENBLAS_NUM_THREADS']}/{os.environ['MKL_NUM_THREADS']}")
    print(f"samples: {n_col} collision configs (best of 3 passes), {n_ik} IK targets, {n_rrt} RRTConnect queries "
          f"(timeout {mcfg.timeout} s x {mcfg.attempts} attempts){'  [--quick]' if args.quick else ''}")
    rows = []
    for robot in robots:
        t_robot = time.perf_counter()
        col = bench_collision(robot, n_col)
        ik = bench_ik(robot, n_ik)
        rrt = bench_rrt(robot, n_rrt, mcfg)
        ctarget = TARGETS["collision"] if robot == "panda" else None
        cmark = (lambda v: verdict(v, ctarget)) if ctarget else (lambda v: "")
        ctext = f">= {ctarget:,.0f}" if ctarget else "-"
        rows += [
            (robot, "config_collides(q)  [checks/s]", f"{col['cfg']:,.0f}", ctext, cmark(col["cfg"])),
            (robot, "in_collision()      [checks/s]", f"{col['full']:,.0f}", ctext, cmark(col["full"])),
            (robot, "IK                  [solves/s]", f"{ik['rate']:,.1f}", f">= {TARGETS['ik']:.0f}",
             verdict(ik["rate"], TARGETS["ik"])),
            (robot, "IK success          [1mm/0.01rad]", f"{ik['ok']}/{ik['n']} ({100 * ik['ok'] / ik['n']:.1f}%)",
             "-", ""),
            (robot, "IK unreachable      [ms/target]", f"{ik['far_ms']:.1f}", "-",
             f"{ik['far_failed']}/{ik['n']} failed"),
            (robot, "RRTConnect total    median [ms]", f"{rrt['med']:.1f}", f"<= {TARGETS['rrt_ms']:.0f}",
             verdict(rrt["med"], TARGETS["rrt_ms"], False)),
            (robot, "RRTConnect total    p90 [ms]", f"{rrt['p90']:.1f}", "-", ""),
            (robot, "RRTConnect solve    median [ms]", f"{rrt['solve']:.1f}", "-", ""),
            (robot, "RRTConnect simplify median [ms]", f"{rrt['simplify']:.1f}", "-", ""),
            (robot, "RRTConnect densify+check median [ms]", f"{rrt['dense']:.1f}", "-", ""),
            (robot, "RRTConnect success", f"{rrt['ok']}/{rrt['n']} (straight {rrt['straight']}"
             + (f", only {rrt['n']} of {rrt['asked']} queries had IK" if rrt["n"] < rrt["asked"] else "") + ")",
             "-", ""),
            (robot, "wall time of this robot [s]", f"{time.perf_counter() - t_robot:.1f}", "-", ""),
        ]
    widths = [max(len(r[i]) for r in rows + [("robot", "metric", "value", "target", "")]) for i in range(5)]
    header = ("robot", "metric", "value", "target", "")
    line = "  ".join("-" * w for w in widths)
    print(line)
    for r in [header] + rows:
        print("  ".join(c.ljust(w) if i != 2 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))).rstrip())
        if r is header:
            print(line)
    print(line)


if __name__ == "__main__":
    main()
