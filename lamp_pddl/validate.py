"""An independent check that a trajectory is physically and kinematically possible.

It trusts nothing the producer of the trajectory says: every step is re-derived from the
recorded joints with the backend's kinematics and collision checker, and from the recorded
object poses with :mod:`lamp_pddl.support`. Checks, in order, at each step ``t``:

1. ``marker_held``: no gripper holds a marker (an invisible reference point has nothing to
   grasp; with ``unheld_moved`` this keeps every marker where it started);
2. ``kinematics``: recorded link frames agree with forward kinematics of the recorded joints;
3. ``teleport``: no joint moves more than the resolution (``max_joint_step`` rad for revolute,
   ``max_linear_step`` m for linear coordinates) and the gripper travels at most
   ``max_gripper_step`` m since ``t - 1``;
4. ``unheld_moved``: an object (or marker) held by no gripper at ``t - 1`` and ``t`` does not move;
5. ``held_not_rigid``: an object held at ``t - 1`` and ``t`` keeps its pose in the gripper frame;
6. ``grasp_moved``: an object does not jump when it is grasped;
7. ``floating_release``: a released object is statically supported where it is let go;
8. ``collision``: the state is collision-free (resting contacts and the holding gripper's
   contact excepted, as defined by the backend). Markers have no geometry and never collide.

The first violation is reported with the step, the bodies involved and why.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from lamp_pddl.dataset import Trajectory
from lamp_pddl.geometry import quat_angle, quat_conjugate, quat_multiply, quat_rotate
from lamp_pddl.shapes import is_marker
from lamp_pddl.support import SupportConfig, check_support

LINEAR = "linear"


@dataclass(frozen=True)
class ValidationConfig:
    max_joint_step: float = 0.02
    max_linear_step: float = 0.01
    max_gripper_step: float = 0.01
    step_slack: float = 1e-6
    """Numerical slack on the step limits."""
    still_position: float = 1e-6
    still_angle: float = 1e-5
    """An object moved if its pose changed by more than these (m, rad)."""
    rigid_position: float = 1e-5
    rigid_angle: float = 1e-4
    frame_tolerance: float = 1e-5
    """Largest disagreement (m / rad) between recorded link frames and forward kinematics."""
    support: SupportConfig = SupportConfig()

    @staticmethod
    def from_resolution(resolution: Mapping[str, float]) -> "ValidationConfig":
        keys = ("max_joint_step", "max_linear_step", "max_gripper_step")
        return ValidationConfig(**{k: float(resolution[k]) for k in keys if k in resolution})


@dataclass(frozen=True)
class ValidationResult:
    valid: bool
    step: int | None = None
    check: str = ""
    bodies: tuple[str, ...] = ()
    reason: str = ""
    steps_checked: int = 0
    stats: Mapping[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"valid": self.valid, "step": self.step, "check": self.check, "bodies": list(self.bodies),
                "reason": self.reason, "steps_checked": self.steps_checked, "stats": dict(self.stats)}

    def __str__(self) -> str:
        if self.valid:
            return f"valid: {self.steps_checked} steps"
        return f"invalid at step {self.step} [{self.check}] {', '.join(self.bodies)}: {self.reason}"


def _relative(p_a, q_a, p_b, q_b):
    qi = quat_conjugate(q_a)
    return quat_rotate(qi, p_b - p_a), quat_multiply(qi, q_b)


def validate_trajectory(backend, traj: Trajectory, config: ValidationConfig = ValidationConfig(),
                        joint_kinds: tuple[str, ...] | None = None, task=None) -> ValidationResult:
    """Validate ``traj`` in ``backend`` (already loaded with the trajectory's scene).

    With a ``task`` (:class:`lamp_pddl.task.Task`), the first state must be the task's initial
    state (``initial_mismatch``) and the last must meet its goal geometrically (``goal_missed``).
    """
    scene = backend.scene
    kinds = joint_kinds or tuple(getattr(backend, "joint_kinds", ("revolute",) * traj.joints.shape[1]))
    limits = np.array([config.max_linear_step if k == LINEAR else config.max_joint_step for k in kinds])
    limits = limits + config.step_slack
    fixed = [(f.spec, f.pose) for f in scene.fixed]
    specs = {m.name: m for m in scene.movable}
    markers = {b for b, name in enumerate(traj.bodies) if name in specs and is_marker(specs[name])}
    P, Q = traj.poses[..., :3], traj.poses[..., 3:]
    grip_index = {g: i for i, g in enumerate(traj.grippers)}
    link_index = {n: i for i, n in enumerate(traj.links)}
    tcp_prev, fk_prev = None, {}
    counts = {"collision_checks": 0, "releases": 0, "grasps": 0}

    def fail(t, check, bodies, reason):
        return ValidationResult(False, t, check, tuple(sorted(bodies)), reason, t, counts)

    if task is not None:
        first = traj.state(0)
        for name, pose in task.initial.poses.items():
            dp, da = pose.distance(first.poses[name]) if name in first.poses else (np.inf, np.inf)
            if dp > 1e-6 or da > 1e-5:
                return fail(0, "initial_mismatch", [name], f"{name} does not start at the task's initial pose")
        if np.max(np.abs(np.array(task.initial.joints) - traj.joints[0]), initial=0.0) > 1e-6:
            return fail(0, "initial_mismatch", ["robot"], "the robot does not start at the task's initial joints")
    # how far every body moved at every step, at once (the same numbers as per step)
    moved_p_all = np.linalg.norm(P[1:] - P[:-1], axis=-1)
    moved_a_all = quat_angle(Q[1:], Q[:-1])
    states = traj.states()
    for t in range(traj.n_steps):
        state = next(states)
        held_markers = sorted(traj.bodies[int(k)] for k in traj.held[t] if int(k) in markers)
        if held_markers:
            return fail(t, "marker_held", held_markers, f"{held_markers[0]} is a marker (an invisible reference "
                        "point): no gripper can hold it")
        q = traj.joints[t]
        fk = backend.forward_kinematics(q)
        for name, pose in fk.items():
            if name in link_index:
                rec = traj.link_poses[t, link_index[name]]
                dp = float(np.linalg.norm(rec[:3] - np.array(pose.position)))
                da = float(quat_angle(rec[3:], np.array(pose.quaternion)))
                if dp > config.frame_tolerance or da > config.frame_tolerance * 10:
                    return fail(t, "kinematics", [name], f"recorded frame {name} is {dp:.2e} m / {da:.2e} rad "
                                "from forward kinematics of the recorded joints")
        tcp = np.array(fk["gripper"].position) if "gripper" in fk else None
        if t > 0:
            dq = np.abs(q - traj.joints[t - 1])
            over = np.flatnonzero(dq > limits)
            if over.size:
                j = int(over[0])
                name = backend.joint_names[j] if hasattr(backend, "joint_names") else str(j)
                return fail(t, "teleport", [name], f"joint {name} moved {dq[j]:.4f} in one step "
                            f"(limit {limits[j] - config.step_slack:.4f})")
            if tcp is not None and tcp_prev is not None:
                travel = float(np.linalg.norm(tcp - tcp_prev))
                if travel > config.max_gripper_step + config.step_slack:
                    return fail(t, "teleport", ["gripper"], f"gripper travelled {travel:.4f} m in one step "
                                f"(limit {config.max_gripper_step})")
            held_prev = set(int(k) for k in traj.held[t - 1] if k >= 0)
            held_now = set(int(k) for k in traj.held[t] if k >= 0)
            for b, name in enumerate(traj.bodies):
                moved_p, moved_a = float(moved_p_all[t - 1, b]), float(moved_a_all[t - 1, b])
                moved = moved_p > config.still_position or moved_a > config.still_angle
                if b not in held_prev and b not in held_now and moved:
                    return fail(t, "unheld_moved", [name], f"{name} moved {moved_p:.4f} m / {moved_a:.4f} rad "
                                "without being held")
                if b in held_now and b not in held_prev:
                    counts["grasps"] += 1
                    if moved:
                        return fail(t, "grasp_moved", [name], f"{name} jumped {moved_p:.4f} m when grasped")
            for g, gi in grip_index.items():
                k_prev, k_now = int(traj.held[t - 1, gi]), int(traj.held[t, gi])
                if k_prev >= 0 and k_prev == k_now and g == "gripper" and tcp is not None:
                    prev_fk = fk_prev[g]  # forward kinematics of step t - 1, computed there
                    rp0, rq0 = _relative(np.array(prev_fk.position), np.array(prev_fk.quaternion),
                                         P[t - 1, k_now], Q[t - 1, k_now])
                    rp1, rq1 = _relative(tcp, np.array(fk[g].quaternion), P[t, k_now], Q[t, k_now])
                    dp, da = float(np.linalg.norm(rp1 - rp0)), float(quat_angle(rq0, rq1))
                    if dp > config.rigid_position or da > config.rigid_angle:
                        name = traj.bodies[k_now]
                        return fail(t, "held_not_rigid", [name, g], f"{name} slid {dp:.2e} m / {da:.2e} rad "
                                    f"in {g}")
                if k_prev >= 0 and k_now != k_prev:
                    counts["releases"] += 1
                    name = traj.bodies[k_prev]
                    still_held = set(int(k) for k in traj.held[t] if k >= 0)
                    others = fixed + [(specs[traj.bodies[b]], state.poses[traj.bodies[b]])
                                      for b in range(len(traj.bodies)) if b != k_prev and b not in still_held]
                    pose = state.poses[name]
                    verdict = check_support(specs[name], pose, others, config.support)
                    if not verdict.supported:
                        return fail(t, "floating_release", [name], verdict.reason)
        counts["collision_checks"] += 1
        if backend.in_collision(state):
            pairs = backend.colliding_pairs(state)
            bodies = sorted({n for pair in pairs for n in pair})
            return fail(t, "collision", bodies, "in collision: " + "; ".join(f"{a}-{b}" for a, b in pairs))
        tcp_prev, fk_prev = tcp, fk
    if task is not None and task.goal is not None:
        from lamp_pddl.task import goal_satisfied

        ok, problems = goal_satisfied(task, traj.state(traj.n_steps - 1), config.support)
        if not ok:
            return fail(traj.n_steps - 1, "goal_missed", [], "; ".join(problems))
    return ValidationResult(True, None, "", (), "", traj.n_steps, counts)


def validate_dataset(root, backend_name: str = "pinocchio") -> list[dict[str, Any]]:
    """Validate every demo of a dataset: motion checks for all, goals for successful ones.

    One row per demo (``demo``, ``success`` and :meth:`ValidationResult.to_dict`), in order.
    """
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.registry import BACKENDS
    from lamp_pddl.task import Task

    ds = Dataset.open(root)
    backend = BACKENDS.get(backend_name)()
    cfg = ValidationConfig.from_resolution(ds.manifest.resolution)
    rows = []
    for i, traj in ds:
        task = Task.load(ds.task_path(i))
        backend.load(task.scene)
        result = validate_trajectory(backend, traj, cfg, task=task if traj.success else None)
        rows.append({"demo": i, "success": traj.success, **result.to_dict()})
    return rows
