"""Grasps and pick-and-place segments for the building domains (Keva; Jenga reuses them).

A grasp is the tool pose in the object's frame. Every motion is an IK solution reached with
:meth:`ScriptedDemo.move_joints` (planned and recorded by the backend); revolute joints are
first unwrapped to the turn nearest the current configuration, and where several target
poses are equivalent (a box turned 180 degrees looks the same) the one nearest in joint
space is taken.
"""
from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

from lamp_pddl.backend import IKConfig
from lamp_pddl.errors import IKFailure
from lamp_pddl.geometry import Pose, matrix_to_quat, quat_from_axis_angle

PLACE_GAP = 0.001
"""Objects are let go this far above their support (release accepts up to 4 mm)."""
Segment = Callable[[], None]


def tool_frame(origin, z_axis, y_axis) -> Pose:
    """A tool pose from its origin, approach axis (z) and finger-closing axis (y)."""
    z = np.asarray(z_axis, float) / np.linalg.norm(z_axis)
    y = np.asarray(y_axis, float)
    y = y - np.dot(y, z) * z
    y /= np.linalg.norm(y)
    return Pose(tuple(float(v) for v in origin), tuple(matrix_to_quat(np.stack([np.cross(y, z), y, z], 1)).tolist()))


def turn(axis: Sequence[float], angle: float) -> Pose:
    return Pose((0.0, 0.0, 0.0), tuple(quat_from_axis_angle(np.asarray(axis, float), angle).tolist()))


BOX_SYMMETRIES = (Pose(), turn((1, 0, 0), np.pi), turn((0, 1, 0), np.pi), turn((0, 0, 1), np.pi))


def variants(pose: Pose, keep: Callable[[np.ndarray], bool] = lambda r: True) -> list[Pose]:
    """The box-symmetric equivalents of ``pose`` whose rotation matrix passes ``keep``."""
    out = [pose @ s for s in BOX_SYMMETRIES]
    return [p for p in out if keep(p.rotation())]


def raised(pose: Pose, dz: float) -> Pose:
    return Pose((pose.position[0], pose.position[1], pose.position[2] + dz), pose.quaternion)


def at_height(pose: Pose, z: float) -> Pose:
    return Pose((pose.position[0], pose.position[1], z), pose.quaternion)


BACK_OFF = (0.0, 0.0, -0.05)
"""Default retreat after a release, in the tool frame: 5 cm back along the approach axis."""


def _unwrap(backend, q: np.ndarray, ref: np.ndarray) -> np.ndarray:
    lo, hi = backend.joint_limits
    q = q.copy()
    for i, kind in enumerate(backend.joint_kinds):
        if kind != "revolute":
            continue
        options = [q[i] + k * 2 * np.pi for k in (-1, 0, 1)]
        options = [v for v in options if lo[i] - 1e-9 <= v <= hi[i] + 1e-9] or [q[i]]
        q[i] = min(options, key=lambda v: abs(v - ref[i]))
    return np.clip(q, lo, hi)


def solve(demo, poses: Sequence[Pose], active: tuple[str, ...] | None = None,
          tries: Sequence[tuple[str, int]] = (("current", 20), ("home", 20), ("current", 80)),
          ) -> tuple[np.ndarray, int]:
    """The IK solution nearest the current configuration among ``poses`` (equivalent targets),
    and the index of the pose it reaches. By default IK starts from the current configuration,
    then (if that fails) from the robot's home for the joints that may move, then with more
    random restarts (a descent from a far seed can stall at a joint limit): ``tries`` lists
    (seed, random restarts)."""
    b = demo.backend
    q0 = np.array(b.get_state().joints)
    home = q0.copy()
    mask = np.ones(len(q0), bool) if active is None else np.array([n in active for n in b.joint_names])
    home[mask] = np.asarray(b.home())[mask]
    best, best_k, best_cost, error = None, -1, np.inf, None
    for k, pose in enumerate(poses):
        for which, restarts in tries:
            seed = q0 if which == "current" else home
            try:
                q = b.inverse_kinematics("gripper", pose, q_seed=seed, config=IKConfig(
                    seed=int(demo.rng.integers(0, 2**31 - 1)), active_joints=active, restarts=restarts))
            except IKFailure as exc:
                error = exc
                continue
            q = _unwrap(b, q, q0)
            cost = float(np.max(np.abs(q - q0)))
            if cost < best_cost:
                best, best_k, best_cost = q, k, cost
            break
    if best is None:
        raise error
    return best, best_k


def goto(demo, poses: Pose | Sequence[Pose], active: tuple[str, ...] | None = None, **solve_options) -> None:
    """Move the gripper to (the nearest of) ``poses``."""
    demo.move_joints(solve(demo, [poses] if isinstance(poses, Pose) else poses, active, **solve_options)[0], active)


def descend(demo, pose: Pose, active: tuple[str, ...] | None = None, step: float = 0.1,
            prefer: tuple[str, ...] | None = None, last: float = 0.02) -> list[np.ndarray]:
    """Move the tool straight to ``pose`` (same orientation) in pieces of at most ``step``
    metres, the last one ``last`` long (a joint-space piece strays from the line: near contact
    it must be short), each IK solution seeded from the last, so the arm stays on one IK branch; each
    piece moves only the joints ``prefer`` if it can (e.g. Tiago's arm without its torso,
    which left to itself would sink into the torso column), else ``active``. Returns the
    configurations passed through (start first)."""
    tcp = demo.backend.forward_kinematics(np.array(demo.backend.get_state().joints), ["gripper"])["gripper"]
    a, b = np.array(tcp.position), np.array(pose.position)
    length = float(np.linalg.norm(b - a))
    n = max(1, int(np.ceil(max(length - last, 0.0) / step)))
    stops = list(np.linspace(0.0, max(length - last, 0.0), n + 1)[1:]) + [length]
    passed = [np.array(demo.backend.get_state().joints)]
    for d in stops:
        if d <= 1e-9:
            continue
        target = Pose(tuple(a + (b - a) * (d / length)), pose.quaternion)
        try:
            if prefer is None:
                raise IKFailure("no preferred joints")
            goto(demo, target, prefer, tries=(("current", 0),))
        except IKFailure:
            goto(demo, target, active)
        passed.append(np.array(demo.backend.get_state().joints))
    return passed


def pick_segments(demo, obj: str, grasp_pose: Pose, clear_z: float,
                  active: tuple[str, ...] | None = None, prefer: tuple[str, ...] | None = None) -> list[Segment]:
    """Over the object at ``clear_z``, straight down to the grasp, grasp, and back up the same
    way (through the same configurations, now carrying the object)."""
    way: list[np.ndarray] = []

    def over() -> None:
        demo.move_joints(solve(demo, [at_height(grasp_pose, clear_z)], active)[0], active)

    def down() -> None:
        way[:] = descend(demo, grasp_pose, active, prefer=prefer)

    def up() -> None:
        for q in way[-2::-1]:
            demo.move_joints(q, active)

    return [over, down, lambda: demo.grasp(obj), up]


def place_segments(demo, grasp: Pose, targets: Sequence[Pose], clear_z: float,
                   active: tuple[str, ...] | None = None, retreat: Sequence[float] = BACK_OFF,
                   prefer: tuple[str, ...] | None = None) -> list[Segment]:
    """Over the target at ``clear_z``, down to ``PLACE_GAP`` above it, release, and move by
    ``retreat`` (in the tool frame) away from the object.

    ``targets`` are equivalent object poses; the tool pose nearest the current configuration
    is chosen when the arm gets there, and the descent keeps that choice.
    """
    tools = [raised(t, PLACE_GAP) @ grasp for t in targets]
    chosen = [0]

    def over() -> None:
        q, chosen[0] = solve(demo, [at_height(t, clear_z) for t in tools], active)
        demo.move_joints(q, active)

    def down() -> None:
        descend(demo, tools[chosen[0]], active, prefer=prefer)

    def away() -> None:
        tcp = demo.backend.forward_kinematics(np.array(demo.backend.get_state().joints), ["gripper"])["gripper"]
        descend(demo, tcp @ Pose(tuple(float(v) for v in retreat)), active, prefer=prefer)

    return [over, down, demo.release, away]
