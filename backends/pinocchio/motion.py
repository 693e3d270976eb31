"""Motion planning with OMPL, densified to a fixed resolution and re-checked by lamp_pddl.

OMPL checks edges at ``validity_resolution`` (a fraction of the space extent); the dependency
notes show that 0.01 lets paths clip obstacles, so after OMPL returns, the path is

1. simplified (step-bounded passes, so the result never depends on machine load),
2. densified so no step moves a revolute joint more than ``max_joint_step``, a linear
   coordinate more than ``max_linear_step`` or the gripper more than ``max_gripper_step``,
3. re-checked state by state with our own collision checker; a path failing the re-check is
   discarded and planning is retried.

A straight line in configuration space is tried first: it passes the same densify + re-check,
so it is just the cheapest motion plan, not a shortcut around checking.
"""
from __future__ import annotations

import time
from typing import Callable

import numpy as np
import pinocchio as pin

from lamp_pddl.backend import MotionConfig
from lamp_pddl.errors import MotionPlanningFailure

from lamp_pddl.backends.pinocchio.robots import LINEAR, RobotModel

_OMPL_READY = False


def _ompl():
    global _OMPL_READY
    from ompl import base as ob, geometric as og, util as ou

    if not _OMPL_READY:
        ou.setLogLevel(ou.LogLevel.LOG_ERROR)  # Info/Warn lines go to stdout otherwise
        _OMPL_READY = True
    return ob, og, ou


def _seed_ompl(ou, seed: int) -> None:
    """Make the next planner's random stream a function of ``seed`` alone.

    OMPL seeds each new RNG from a global seed generator; resetting it right before the planner
    is created makes every query reproducible. OMPL logs an error that sampling "already
    started": expected here, so logging is muted for the call.
    """
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    try:
        ou.RNG.setSeed(int(seed) % (2**31 - 1) + 1)
    finally:
        ou.setLogLevel(ou.LogLevel.LOG_ERROR)


def step_limits(robot: RobotModel, cfg: MotionConfig) -> np.ndarray:
    return np.array([cfg.max_linear_step if k == LINEAR else cfg.max_joint_step for k in robot.kinds])


def _tcp_positions(robot: RobotModel, data: pin.Data, path: np.ndarray) -> np.ndarray:
    model = robot.model
    fid = robot.grippers["gripper"]
    out = np.empty((len(path), 3))
    for i, q in enumerate(path):
        pin.forwardKinematics(model, data, robot.to_pin(q))
        out[i] = pin.updateFramePlacement(model, data, fid).translation
    return out


def densify(robot: RobotModel, waypoints: np.ndarray, cfg: MotionConfig) -> np.ndarray:
    """Linear interpolation meeting the joint, linear and gripper-travel step limits."""
    waypoints = np.asarray(waypoints, float)
    if len(waypoints) == 1:
        return waypoints.copy()
    limits = step_limits(robot, cfg)
    data = robot.model.createData()
    pieces = [waypoints[:1]]
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        n = max(1, int(np.ceil(np.max(np.abs(b - a) / limits) - 1e-12)))
        for _ in range(6):
            t = np.linspace(0.0, 1.0, n + 1)[:, None]
            seg = a + t * (b - a)
            travel = np.linalg.norm(np.diff(_tcp_positions(robot, data, seg), axis=0), axis=1)
            worst = float(travel.max())
            if worst <= cfg.max_gripper_step:
                break
            n = int(np.ceil(n * worst / cfg.max_gripper_step * 1.05))
        pieces.append(seg[1:])
    return np.concatenate(pieces)


def first_collision(path: np.ndarray, collides: Callable[[np.ndarray], bool]) -> int | None:
    for i, q in enumerate(path):
        if collides(q):
            return i
    return None


def plan_path(robot: RobotModel, q_start: np.ndarray, q_goal: np.ndarray, lower: np.ndarray,
              upper: np.ndarray, collides: Callable[[np.ndarray], bool], cfg: MotionConfig,
              stats: dict | None = None, active: np.ndarray | None = None) -> np.ndarray:
    """Plan, densify and re-check; ``collides`` takes a configuration vector.

    ``stats`` (if given) is filled with timings in seconds (``solve``, ``simplify``,
    ``densify_check``), ``attempts``, ``straight_line`` and ``states``.
    """
    stats = {} if stats is None else stats
    stats.update(solve=0.0, simplify=0.0, densify_check=0.0, attempts=0, straight_line=False, states=0)
    q_start = np.asarray(q_start, float)
    q_goal = np.asarray(q_goal, float)
    for name, q in (("start", q_start), ("goal", q_goal)):
        if np.any(q < lower - 1e-9) or np.any(q > upper + 1e-9):
            raise MotionPlanningFailure(f"{name} configuration is outside the joint limits", None,
                                        f"{name}_out_of_bounds")
        if collides(q):
            raise MotionPlanningFailure(f"{name} configuration is in collision", None, f"{name}_in_collision")
    # within the tolerance above but outside the bounds OMPL is given, a start is no valid state
    # to OMPL ("start tree could not be initialized"), and every attempt fails
    q_start, q_goal = np.clip(q_start, lower, upper), np.clip(q_goal, lower, upper)
    t0 = time.perf_counter()
    straight = densify(robot, np.stack([q_start, q_goal]), cfg)
    clear = first_collision(straight, collides) is None
    stats["densify_check"] += time.perf_counter() - t0
    if clear:
        stats.update(straight_line=True, states=len(straight))
        return straight
    dims = np.arange(robot.dof) if active is None else np.flatnonzero(active)
    frozen = np.setdiff1d(np.arange(robot.dof), dims)
    if np.any(np.abs(q_start[frozen] - q_goal[frozen]) > 1e-9):
        raise MotionPlanningFailure("start and goal differ in joints outside active_joints", None,
                                    "inactive_joints_differ")
    ob, og, ou = _ompl()
    # before any OMPL object exists: the path simplifier and samplers take their seeds at
    # construction, so seeding later would let earlier queries leak into this one
    _seed_ompl(ou, cfg.seed)
    n = len(dims)
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for k, i in enumerate(dims):
        bounds.setLow(k, float(lower[i]))
        bounds.setHigh(k, float(upper[i]))
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)
    template = q_start.copy()

    def full(values) -> np.ndarray:
        q = template.copy()
        q[dims] = values
        return q

    def valid(state) -> bool:
        return not collides(full(np.fromiter((state[i] for i in range(n)), float, n)))

    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(cfg.validity_resolution)
    start, goal = space.allocState(), space.allocState()
    for k, i in enumerate(dims):
        start[k] = float(q_start[i])
        goal[k] = float(q_goal[i])
    planner_cls = getattr(og, cfg.planner, None)
    if planner_cls is None:
        raise MotionPlanningFailure(f"OMPL has no planner {cfg.planner!r}", None, "unknown_planner")
    partial = None
    reason = "timeout"
    attempts, finer = cfg.attempts, False
    while stats["attempts"] < attempts:
        ss.clear()
        ss.setStartAndGoalStates(start, goal)
        ss.setPlanner(planner_cls(si))
        stats["attempts"] += 1
        t0 = time.perf_counter()
        solved = ss.solve(cfg.timeout)
        stats["solve"] += time.perf_counter() - t0
        if not solved or not ss.haveExactSolutionPath():
            reason = "no_exact_solution"
            continue
        t0 = time.perf_counter()
        p = ss.getSolutionPath()
        if cfg.simplify:
            # OMPL's time-bounded simplify() overran its budget 4x here, and a time budget would
            # make paths depend on machine load: two step-bounded passes instead
            simplifier = ss.getPathSimplifier()
            simplifier.reduceVertices(p)
            simplifier.ropeShortcutPath(p)
        way = np.array([full([p.getState(k)[i] for i in range(n)]) for k in range(p.getStateCount())])
        stats["simplify"] += time.perf_counter() - t0
        t0 = time.perf_counter()
        dense = densify(robot, way, cfg)
        bad = first_collision(dense, collides)
        stats["densify_check"] += time.perf_counter() - t0
        if bad is None:
            stats["states"] = len(dense)
            return dense
        partial, reason = dense[:bad], "recheck_failed"
        if cfg.clip_retry > 1 and not finer:  # see MotionConfig.clip_retry
            finer = True
            si.setStateValidityCheckingResolution(cfg.validity_resolution / cfg.clip_retry)
            attempts = max(attempts, stats["attempts"] + 1)
    raise MotionPlanningFailure(f"no collision-free path found ({reason}) with {cfg.planner} in "
                                f"{stats['attempts']} attempts of {cfg.timeout} s", partial, reason)
