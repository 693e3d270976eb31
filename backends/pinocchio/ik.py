"""Inverse kinematics: damped least squares with joint limits and random restarts.

The error is ``log6(oMf^-1 * target)`` in the tool frame and the step is
``J^T (J J^T + damping I)^-1 err`` with the frame Jacobian in the LOCAL frame, integrated on
the model's configuration manifold (so the planar base of Tiago is handled by Pinocchio), then
clamped to the joint limits. Restarts are seeded from ``IKConfig.seed`` so a solve is
reproducible. Tiago restarts also sample a base placement facing the target (base placement +
whole-body IK); the free-flying gripper is solved in closed form.
"""
from __future__ import annotations

import math
from typing import Callable

import numpy as np
import pinocchio as pin

from lamp_pddl.backend import IKConfig
from lamp_pddl.errors import IKFailure
from lamp_pddl.geometry import Pose, quat_to_rpy

from lamp_pddl.backends.pinocchio.robots import RobotModel


def _random_start(robot: RobotModel, target: pin.SE3, rng: np.random.Generator,
                  lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    q = rng.uniform(lower, upper)
    if robot.planar_base and lower[0] < upper[0]:
        # place the base at reach distance, roughly facing the target
        d = rng.uniform(0.35, 0.85)
        ang = rng.uniform(-np.pi, np.pi)
        x = target.translation[0] - d * np.cos(ang)
        y = target.translation[1] - d * np.sin(ang)
        q[0] = np.clip(x, lower[0], upper[0])
        q[1] = np.clip(y, lower[1], upper[1])
        q[2] = np.arctan2(np.sin(ang + rng.normal(0, 0.6)), np.cos(ang + rng.normal(0, 0.6)))
    return q


def _descend(robot: RobotModel, data: pin.Data, fid: int, target: pin.SE3, q0: np.ndarray,
             cfg: IKConfig, lower: np.ndarray, upper: np.ndarray,
             mask: np.ndarray | None = None) -> tuple[np.ndarray, float, float]:
    """One damped (Levenberg-Marquardt style) descent; gives up early when it stalls.

    It is the innermost loop of refinement (thousands of descents per solve), so each
    iteration does one kinematics pass (``computeJointJacobians`` also places the joints)
    and scalar arithmetic in plain Python rather than numpy calls on 3-vectors.
    """
    model = robot.model
    qp = robot.to_pin(q0)
    planar = robot.planar_base
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    # Clip in Pinocchio's coordinates, in place. A planar base's (cos, sin) pair needs no clip
    # when its yaw may take any angle, and keeps the seed's values when the yaw is frozen (a
    # masked base; integrating a zero velocity leaves it as it is). Only a yaw range in between
    # sends the configuration through yaw and back at every step.
    pin_clip = not planar or (lower[2] <= -np.pi and upper[2] >= np.pi) or lower[2] == upper[2]
    if pin_clip:
        lo_p, hi_p = lower, upper
        if planar:
            frozen = lower[2] == upper[2] and not (lower[2] <= -np.pi and upper[2] >= np.pi)
            c_lo, s_lo = (qp[2], qp[3]) if frozen else (-1.0, -1.0)
            c_hi, s_hi = (qp[2], qp[3]) if frozen else (1.0, 1.0)
            lo_p = np.concatenate([lower[:2], [c_lo, s_lo], lower[3:]])
            hi_p = np.concatenate([upper[:2], [c_hi, s_hi], upper[3:]])
    eye = np.eye(6)
    ep = er = np.inf
    checkpoint = np.inf
    for it in range(cfg.max_iterations):
        pin.computeJointJacobians(model, data, qp)
        iMd = pin.updateFramePlacement(model, data, fid).actInv(target)
        err = pin.log6(iMd).vector
        e0, e1, e2, e3, e4, e5 = err.tolist()
        ep, er = math.sqrt(e0 * e0 + e1 * e1 + e2 * e2), math.sqrt(e3 * e3 + e4 * e4 + e5 * e5)
        if ep < cfg.position_tolerance and er < cfg.rotation_tolerance:
            break
        total = ep + 0.1 * er
        if it % 10 == 0:
            if total > 0.5 * checkpoint:  # not halved in 10 steps: a joint-limit local minimum
                break
            checkpoint = total
        J = pin.Jlog6(iMd.inverse()) @ pin.getFrameJacobian(model, data, fid, pin.LOCAL)
        if mask is not None:  # every robot here has one velocity per configuration coordinate
            J = J * mask
        v = J.T @ np.linalg.solve(J @ J.T + (cfg.damping + 1e-3 * (ep * ep + er * er)) * eye, err)
        norm = math.sqrt(float(v @ v))
        if norm > 1.0:
            v *= 1.0 / norm
        qp = pin.integrate(model, qp, cfg.step * v)
        if pin_clip:
            np.clip(qp, lo_p, hi_p, out=qp)
        else:
            qp = robot.to_pin(np.clip(robot.from_pin(qp), lower, upper))
    return robot.from_pin(qp), ep, er


def _free_gripper_ik(robot: RobotModel, fid: int, target: pin.SE3) -> np.ndarray:
    # the tool frame sits on the rotation joint: undo the (re-rooted) base placement
    j_parent = robot.model.jointPlacements[1]
    local = j_parent.actInv(target)
    xyzq = pin.SE3ToXYZQUAT(local)
    roll, pitch, yaw = quat_to_rpy(xyzq[3:])
    return np.array([*xyzq[:3], yaw, pitch, roll])


def solve_ik(robot: RobotModel, gripper: str, target: Pose, q_seed: np.ndarray | None, cfg: IKConfig,
             lower: np.ndarray, upper: np.ndarray,
             in_collision: Callable[[np.ndarray], bool] | None = None,
             active: np.ndarray | None = None) -> np.ndarray:
    """A configuration within limits (and collision-free if asked) reaching ``target``.

    ``active`` (a boolean mask over the configuration) freezes the other coordinates at the
    seed's values, in the descent and in every random restart.
    """
    fid = robot.grippers[gripper]
    T = pin.XYZQUATToSE3(np.array(target.position + target.quaternion))
    data = robot.model.createData()
    check = in_collision if cfg.collision_free else None
    mask = None
    if active is not None and not np.all(active):
        mask = np.asarray(active, float)
        seed = robot.home.copy() if q_seed is None else np.asarray(q_seed, float)
        lower = np.where(active, lower, seed)
        upper = np.where(active, upper, seed)
    if robot.free_base and mask is None:
        q = _free_gripper_ik(robot, fid, T)
        if np.any(q < lower - 1e-9) or np.any(q > upper + 1e-9):
            raise IKFailure(f"target {target} is outside the free gripper's workspace bounds", q, None)
        if check is not None and check(robot.to_pin(q)):
            raise IKFailure(f"the free gripper collides at {target}", q, 0.0)
        return q
    rng = np.random.default_rng(cfg.seed)
    best, best_err = None, np.inf
    collided = 0
    for attempt in range(cfg.restarts + 1):
        if attempt == 0:
            q0 = robot.home.copy() if q_seed is None else np.asarray(q_seed, float)
        else:
            q0 = _random_start(robot, T, rng, lower, upper)
        q, ep, er = _descend(robot, data, fid, T, np.clip(q0, lower, upper), cfg, lower, upper, mask)
        ok = ep < cfg.position_tolerance and er < cfg.rotation_tolerance
        if ok and check is not None and check(robot.to_pin(q)):
            collided += 1
            ok = False
        if ok:
            return q
        if ep + 0.1 * er < best_err:
            best, best_err = q, ep + 0.1 * er
    why = f"; {collided} solutions were in collision" if collided else ""
    raise IKFailure(f"no IK solution for {gripper} at {target} after {cfg.restarts + 1} starts{why}",
                    best, best_err)
