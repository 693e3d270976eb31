"""Backend self-checks (``lamp-pddl check-backend``), written against the Backend protocol only,
so any registered simulator can be checked the same way.

For each robot a small table-top scene is built (:func:`tabletop_scene`) and the backend must:
load it; return finite link frames; solve IK for poses produced by its own FK; tell a clear
gripper pose from a gripper buried in an obstacle; plan a collision-free path around a wall
(re-checked here state by state, at 5x finer interpolation); carry a grasped object rigidly;
and refuse to release an object in mid-air.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from lamp_pddl.backend import IKConfig, MotionConfig
from lamp_pddl.errors import LampError, ReleaseError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene
from lamp_pddl.shapes import Box, Cylinder

TOP_DOWN = (1.0, 0.0, 0.0, 0.0)
"""Gripper orientation pointing straight down (tool z = world -z)."""


@dataclass(frozen=True)
class TabletopLayout:
    """Where the standard check scene puts things for one robot (all world frame)."""

    table_centre: tuple[float, float]
    table_height: float
    robot_base: Pose


LAYOUTS = {
    "panda": TabletopLayout((0.5, 0.0), 0.0, Pose.identity()),
    "free_gripper": TabletopLayout((0.5, 0.0), 0.0, Pose.identity()),
    "tiago": TabletopLayout((0.95, 0.0), 0.63, Pose.identity()),
}


def tabletop_scene(robot: str, wall: bool = True) -> Scene:
    """A table (top at the layout height), a wall across it, an obstacle block and a can."""
    lay = LAYOUTS.get(robot, LAYOUTS["panda"])
    cx, cy = lay.table_centre
    h = lay.table_height
    fixed = [FixedObject(ObjectSpec("table", "table", Box((0.6, 1.0, 0.05))), Pose((cx, cy, h - 0.025)))]
    fixed.append(FixedObject(ObjectSpec("block", "obstacle", Box((0.16, 0.16, 0.16))), Pose((cx + 0.12, cy - 0.35, h + 0.08))))
    if wall:
        fixed.append(FixedObject(ObjectSpec("wall", "obstacle", Box((0.3, 0.02, 0.3))), Pose((cx, cy, h + 0.15))))
    can = ObjectSpec("can1", "can", Cylinder(0.0325, 0.15), symmetry_axis="z")
    return Scene(f"check_{robot}", ("table", "obstacle", "can"), tuple(fixed), (can,),
                 RobotSpec(robot, lay.robot_base))


def place_tabletop(backend) -> None:
    """Put the check scene's can on the table and the robot at home (after ``load``)."""
    lay = LAYOUTS.get(backend.scene.robot.model, LAYOUTS["panda"])
    cx, cy = lay.table_centre
    can = Pose((cx - 0.15, cy - 0.3, lay.table_height + 0.075))
    backend.set_state(backend.get_state().with_pose("can1", can).with_joints(backend.home()))


@dataclass(frozen=True)
class CheckResult:
    robot: str
    check: str
    passed: bool
    detail: str
    seconds: float


def _fine_path_clear(backend, path: np.ndarray, factor: int = 5) -> bool:
    """Independent re-check: interpolate every step ``factor`` times finer and test each state."""
    for a, b in zip(path[:-1], path[1:]):
        for t in np.linspace(0.0, 1.0, factor + 1)[1:]:
            if backend.config_collides(a + t * (b - a)):
                return False
    return True


def run_checks(backend_factory: Callable[[], object], robot: str, seed: int = 0) -> list[CheckResult]:
    """Run every self-check for ``robot`` on a fresh backend; never raises for a failed check."""
    results: list[CheckResult] = []
    ctx: dict = {}

    def check(name: str, fn: Callable[[], str]) -> None:
        t0 = time.perf_counter()
        try:
            detail = fn()
            results.append(CheckResult(robot, name, True, detail, time.perf_counter() - t0))
        except (AssertionError, LampError, RuntimeError, ValueError) as exc:
            results.append(CheckResult(robot, name, False, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0))

    lay = LAYOUTS.get(robot, LAYOUTS["panda"])
    cx, cy = lay.table_centre
    h = lay.table_height

    def load() -> str:
        b = backend_factory()
        b.load(tabletop_scene(robot))
        place_tabletop(b)
        ctx["b"] = b
        assert not b.in_collision(), f"home state collides: {b.colliding_pairs()}"
        return f"{len(b.joint_names)} joints, frames {list(b.link_frames)}"

    def fk() -> str:
        b = ctx["b"]
        frames = b.forward_kinematics(b.home())
        for name, p in frames.items():
            assert np.all(np.isfinite(p.position)), name
        return ", ".join(f"{n}@({p.position[0]:.2f},{p.position[1]:.2f},{p.position[2]:.2f})" for n, p in frames.items())

    def ik() -> str:
        b = ctx["b"]
        rng = np.random.default_rng(seed)
        lo, hi = b.joint_limits
        solved = tried = 0
        while tried < 20:
            q = rng.uniform(lo, hi)
            if b.config_collides(q):
                continue
            tried += 1
            target = b.forward_kinematics(q, ["gripper"])["gripper"]
            try:
                sol = b.inverse_kinematics("gripper", target, config=IKConfig(collision_free=False, seed=tried))
            except LampError:
                continue
            dp, da = b.forward_kinematics(sol, ["gripper"])["gripper"].distance(target)
            assert dp <= 1e-3 and da <= 1e-2, f"IK result off by {dp:.2e} m / {da:.2e} rad"
            solved += 1
        assert solved >= 18, f"only {solved}/20 reachable poses solved"
        return f"{solved}/20 poses within 1 mm / 0.01 rad"

    def collision() -> str:
        b = ctx["b"]
        clear = b.inverse_kinematics("gripper", Pose((cx - 0.1, cy + 0.3, h + 0.25), TOP_DOWN))
        assert not b.config_collides(clear), "a clear pose is reported in collision"
        block = b.scene.fixed_pose("block")
        inside = b.inverse_kinematics("gripper", Pose(block.position, TOP_DOWN), config=IKConfig(collision_free=False))
        assert b.config_collides(inside), "a gripper inside the obstacle block is not in collision"
        return "clear pose free, gripper in block collides"

    def motion() -> str:
        b = ctx["b"]
        arm = tuple(b.arm_joints)
        # place the base (if any) once, over the wall, then move only the arm
        over = b.inverse_kinematics("gripper", Pose((cx - 0.2, cy + 0.2, h + 0.2), TOP_DOWN))
        a, c = (b.inverse_kinematics("gripper", Pose((cx, cy + s, h + 0.12), TOP_DOWN), q_seed=over,
                                     config=IKConfig(active_joints=arm)) for s in (0.2, -0.2))
        path = b.plan_motion(c, a, MotionConfig(seed=seed, active_joints=arm))
        assert np.allclose(path[0], a) and np.allclose(path[-1], c), "path does not join start and goal"
        assert _fine_path_clear(b, path), "path collides when re-checked 5x finer"
        return f"{len(path)} states around the wall, clear at 5x finer resolution"

    def grasp_release() -> str:
        b = ctx["b"]
        can = b.get_state().poses["can1"]
        # side grasp at the can's centre: tool z horizontal (+x), fingers closing along y
        grasp = Pose(can.position, (0.0, 0.7071067811865476, 0.0, 0.7071067811865476))
        q = b.inverse_kinematics("gripper", grasp, config=IKConfig(collision_free=False))
        b.set_state(b.get_state().with_joints(q))
        b.grasp("gripper", "can1")
        lift = b.inverse_kinematics("gripper", Pose((can.position[0], can.position[1], can.position[2] + 0.15),
                                                    grasp.quaternion), q_seed=q, config=IKConfig(collision_free=False))
        before = b.forward_kinematics(q, ["gripper"])["gripper"].relative(can)
        b.move_to(lift)
        after_state = b.get_state()
        rel = b.forward_kinematics(lift, ["gripper"])["gripper"].relative(after_state.poses["can1"])
        assert rel.is_close(before, 1e-6, 1e-6), "held can did not move rigidly with the hand"
        assert after_state.poses["can1"].position[2] > can.position[2] + 0.14, "held can did not lift"
        try:
            b.release("gripper")
        except ReleaseError as exc:
            detail = exc.reason
        else:
            raise AssertionError("releasing a can in mid-air succeeded")
        return f"rigid carry; mid-air release refused ({detail})"

    for name, fn in (("load", load), ("fk", fk), ("ik", ik), ("collision", collision),
                     ("motion", motion), ("grasp_release", grasp_release)):
        if name != "load" and "b" not in ctx:
            results.append(CheckResult(robot, name, False, "skipped: load failed", 0.0))
            continue
        check(name, fn)
    return results
