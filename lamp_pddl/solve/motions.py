"""Motion primitives of the refiner: arm moves, base drives and their recorded segments.

Every motion comes from the backend's motion planner (OMPL for the default backend); these
methods turn a target (a gripper pose, a base pose) into a :class:`Segment` of recorded states
or ``None``, counting why they failed in the refiner's statistics. Split from
:mod:`lamp_pddl.solve.refine`, which decides *what* to reach; this module only knows *how*.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lamp_pddl.backend import IKConfig, MotionConfig
from lamp_pddl.errors import BackendError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.armreach import arm_reach


@dataclass
class Segment:
    states: list[WorldState]
    links: list[dict[str, Pose]]


class Motions:
    """Mixin for :class:`~lamp_pddl.solve.refine.Refiner` (uses its backend, rng, cfg, stats,
    gripper and ``_links``)."""

    def _snapshot(self) -> Segment:
        s = self.backend.get_state()
        return Segment([s], [self._links(s)])

    def _move(self, gripper_pose: Pose) -> Segment | None:
        """The gripper to ``gripper_pose`` with the arm only (a mobile base stays where it is)."""
        b = self.backend
        q0 = np.array(b.get_state().joints)
        seed = int(self.rng.integers(0, 2**31 - 1))
        arm = tuple(b.arm_joints)
        if not self._in_arm_reach(q0, gripper_pose):
            self.stats.fail("beyond the arm's reach from the base")
            return None
        try:
            q = b.inverse_kinematics(self.gripper, gripper_pose, q_seed=q0,
                                     config=IKConfig(seed=seed, restarts=self.cfg.ik_restarts, active_joints=arm))
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        return self._follow(q, arm, seed)

    def _in_arm_reach(self, q: np.ndarray, gripper_pose: Pose) -> bool:
        """False only when the arm alone surely cannot reach ``gripper_pose`` from the base at
        ``q`` (:mod:`lamp_pddl.solve.armreach`; robots without a planar base are not asked)."""
        if not self._base_joints():
            return True
        b = self.backend
        bases = [f for f in b.link_frames if f not in b.grippers]
        if not bases:
            return True
        reach = arm_reach(b, self.gripper, bases[0])
        base = b.forward_kinematics(q, [bases[0]])[bases[0]]
        return reach.reaches_from(base, gripper_pose)

    def _base_joints(self) -> tuple[str, ...]:
        """The planar base's (x, y, yaw) joints; empty for a fixed or free-flying robot."""
        b = self.backend
        base = tuple(n for n in b.joint_names if n not in b.arm_joints)
        return base if len(base) == 3 else ()

    def _drive(self, base_pose: Pose) -> Segment | None:
        """The mobile base to ``base_pose`` (x, y, yaw), the arm keeping its configuration."""
        if not self._base_joints():
            self.stats.fail("robot has no planar base")
            return None
        yaw = float(np.arctan2(2 * (base_pose.quaternion[3] * base_pose.quaternion[2]),
                               1 - 2 * base_pose.quaternion[2] ** 2))
        return self._drive_joints(np.array([base_pose.position[0], base_pose.position[1], yaw]))

    def _drive_joints(self, values: np.ndarray) -> Segment | None:
        """The base joints to ``values`` (x, y, yaw), the arm keeping its configuration."""
        b = self.backend
        names = list(b.joint_names)
        base = self._base_joints()
        q = np.array(b.get_state().joints, dtype=float)
        lo, hi = b.joint_limits
        for name, value in zip(base, values):
            i = names.index(name)
            if not lo[i] <= value <= hi[i]:
                self.stats.fail("base pose outside the joint limits")
                return None
            q[i] = value
        if b.config_collides(q):
            self.stats.fail("base pose in collision")
            return None
        return self._follow(q, base, int(self.rng.integers(0, 2**31 - 1)))

    def _follow(self, q: np.ndarray, active: tuple[str, ...], seed: int) -> Segment | None:
        b = self.backend
        try:
            path = b.plan_motion(q, config=MotionConfig(seed=seed, timeout=self.cfg.motion_timeout,
                                                        attempts=self.cfg.motion_attempts, active_joints=active,
                                                        clip_retry=self.cfg.motion_clip_retry))
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        states = b.path_states(path)[1:] or [b.get_state()]
        b.move_to(path[-1])
        return Segment(states, [self._links(s) for s in states])
