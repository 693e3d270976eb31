"""``PinocchioBackend``: the default implementation of :class:`lamp_pddl.backend.Backend`."""
from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from lamp_pddl.backend import IKConfig, MotionConfig, ReleaseResult
from lamp_pddl.errors import BackendError, GraspError, IKFailure, InputError, ReleaseError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import Scene, WorldState
from lamp_pddl.support import SupportConfig, check_support

from lamp_pddl.backends.pinocchio.ik import solve_ik
from lamp_pddl.backends.pinocchio.motion import plan_path
from lamp_pddl.backends.pinocchio.robots import ROBOT_BUILDERS, RobotModel, build_robot
from lamp_pddl.backends.pinocchio.world import CollisionWorld

WORKSPACE_MARGIN = 1.0
"""How far (m) beyond the scenery's bounding box a mobile or free-flying robot may go."""


class PinocchioBackend:
    """Pinocchio kinematics + coal collision + OMPL planning. See the package docs."""

    name = "pinocchio"

    def __init__(self, contact_tolerance: float = 0.002, grasp_reach: float = 0.03,
                 mesh_base: str | Path | None = None):
        self.contact_tolerance = contact_tolerance
        self.grasp_reach = grasp_reach
        self.mesh_base = Path(mesh_base) if mesh_base else None
        self._scene: Scene | None = None
        self.robot: RobotModel | None = None
        self.world: CollisionWorld | None = None
        self.last_motion_stats: dict = {}
        """Timings and counts of the last ``plan_motion`` call (see ``motion.plan_path``)."""

    @classmethod
    def robot_names(cls) -> tuple[str, ...]:
        return tuple(sorted(ROBOT_BUILDERS))

    # ------------------------------------------------------------------ loading
    def load(self, scene: Scene) -> None:
        if scene.robot.model not in ROBOT_BUILDERS:
            raise InputError("robot.model", f"backend 'pinocchio' has no robot {scene.robot.model!r}",
                             f"use one of {sorted(ROBOT_BUILDERS)}")
        robot = build_robot(scene.robot.model, scene.robot.base_pose)
        lower, upper = robot.lower.copy(), robot.upper.copy()
        if robot.base_xy_bounds_from_scene:
            lo, hi = self._scene_bounds(scene)
            dims = 3 if robot.free_base else 2
            lower[:dims] = lo[:dims] - WORKSPACE_MARGIN
            upper[:dims] = hi[:dims] + WORKSPACE_MARGIN
            if robot.free_base:
                lower[2] = max(lower[2], lo[2])
        self._scene = scene
        self.robot = robot
        self._lower, self._upper = lower, upper
        self.world = CollisionWorld(robot, scene, self.contact_tolerance, self.mesh_base)
        self._q = np.clip(robot.home.copy(), lower, upper)
        self._poses = {m.name: Pose.identity() for m in scene.movable}
        self._held: dict[str, str | None] = {g: None for g in robot.grippers}
        for name, pose in self._poses.items():
            self.world.set_object_pose(name, pose)

    @staticmethod
    def _scene_bounds(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
        pts = [np.array(scene.robot.base_pose.position)]
        for f in scene.fixed:
            r = f.spec.shape.bounding_radius
            pts += [np.array(f.pose.position) - r, np.array(f.pose.position) + r]
        pts = np.array(pts)
        return pts.min(axis=0), pts.max(axis=0)

    def _need(self) -> tuple[RobotModel, CollisionWorld]:
        if self.robot is None or self.world is None:
            raise BackendError("call load(scene) first")
        return self.robot, self.world

    # ------------------------------------------------------------------ properties
    @property
    def scene(self) -> Scene:
        if self._scene is None:
            raise BackendError("call load(scene) first")
        return self._scene

    @property
    def joint_names(self) -> tuple[str, ...]:
        return self._need()[0].joint_names

    @property
    def joint_limits(self) -> tuple[np.ndarray, np.ndarray]:
        self._need()
        return self._lower.copy(), self._upper.copy()

    @property
    def joint_kinds(self) -> tuple[str, ...]:
        return self._need()[0].kinds

    @property
    def arm_joints(self) -> tuple[str, ...]:
        robot = self._need()[0]
        return robot.arm_joints or robot.joint_names

    @property
    def grippers(self) -> tuple[str, ...]:
        return tuple(sorted(self._need()[0].grippers))

    @property
    def link_frames(self) -> tuple[str, ...]:
        return tuple(sorted(self._need()[0].frames))

    def home(self) -> np.ndarray:
        return np.clip(self._need()[0].home.copy(), self._lower, self._upper)

    # ------------------------------------------------------------------ state
    def get_state(self) -> WorldState:
        robot, world = self._need()
        poses = dict(self._poses)
        for g, obj in self._held.items():
            if obj is not None:
                poses[obj] = world.object_world_pose(obj, robot.to_pin(self._q))
        return WorldState(poses, tuple(self._q), dict(self._held))

    def set_state(self, state: WorldState) -> None:
        robot, world = self._need()
        state.validate_for(self.scene)
        q = np.asarray(state.joints, float)
        if q.shape != (robot.dof,):
            raise InputError("joints", f"expected {robot.dof} joint values for {robot.name}, got {q.size}",
                             f"give values for {list(robot.joint_names)}")
        for g, obj in state.held.items():
            if g not in robot.grippers:
                raise InputError(f"held.{g}", f"robot {robot.name} has no gripper {g!r}",
                                 f"use one of {sorted(robot.grippers)}")
            if obj in world.markers:
                raise InputError(f"held.{g}", f"{obj!r} is a marker (an invisible reference point) and cannot be held",
                                 "hold a physical movable object or None")
        keep = {(gripper, world.owner[g_idx]) for g_idx, gripper in world.held.items()}
        keep &= {(g, o) for g, o in state.held.items() if o is not None}
        for g_idx, gripper in list(world.held.items()):
            obj = world.owner[g_idx]
            if (gripper, obj) not in keep:
                world.detach(obj, state.poses[obj])
        self._q = q.copy()
        self._poses = dict(state.poses)
        self._held = {g: None for g in robot.grippers}
        for name, pose in self._poses.items():
            world.set_object_pose(name, pose)
        for g, obj in state.held.items():
            if obj is not None:
                self._attach(g, obj)  # held before too: only the grasp transform is updated

    def _attach(self, gripper: str, obj: str) -> None:
        robot, world = self._need()
        tcp = self.forward_kinematics(self._q, [gripper])[gripper]
        world.attach(obj, gripper, tcp.relative(self._poses[obj]))
        self._held[gripper] = obj

    # ------------------------------------------------------------------ kinematics
    def forward_kinematics(self, q: np.ndarray, frames: Sequence[str] | None = None) -> dict[str, Pose]:
        robot, world = self._need()
        names = list(frames) if frames is not None else list(robot.frames)
        unknown = [n for n in names if n not in robot.frames]
        if unknown:
            raise InputError("frames", f"unknown robot frames {unknown}", f"use {sorted(robot.frames)}")
        return world.frame_poses(robot.to_pin(np.asarray(q, float)), {n: robot.frames[n] for n in names})

    def inverse_kinematics(self, gripper: str, target: Pose, q_seed: np.ndarray | None = None,
                           config: IKConfig = IKConfig()) -> np.ndarray:
        robot, world = self._need()
        if gripper not in robot.grippers:
            raise InputError("gripper", f"no gripper {gripper!r}", f"use one of {sorted(robot.grippers)}")
        active = self._active(config.active_joints)
        if config.collision_free and world.tool_collides(gripper, target):
            # what is rigid with the tool meets the scene there: no restart can be clear
            raise IKFailure(f"the hand, or what it holds, collides at {target} (before IK)", None, None)
        return solve_ik(robot, gripper, target, q_seed, config, self._lower, self._upper,
                        lambda qp: world.collides(qp, moving_only=True), active)

    def _active(self, names: tuple[str, ...] | None) -> np.ndarray | None:
        if names is None:
            return None
        robot = self._need()[0]
        unknown = [n for n in names if n not in robot.joint_names]
        if unknown:
            raise InputError("active_joints", f"unknown joints {unknown}", f"use names from {list(robot.joint_names)}")
        return np.array([n in names for n in robot.joint_names])

    # ------------------------------------------------------------------ collision
    def _apply(self, state: WorldState | None):
        if state is not None:
            self.set_state(state)
        return self.robot.to_pin(self._q)

    def in_collision(self, state: WorldState | None = None) -> bool:
        self._need()
        return self.world.collides(self._apply(state))

    def colliding_pairs(self, state: WorldState | None = None) -> list[tuple[str, str]]:
        self._need()
        return self.world.colliding_pairs(self._apply(state))

    def config_collides(self, q: np.ndarray) -> bool:
        """Collision of the moving bodies at configuration ``q`` (the current held objects)."""
        robot, world = self._need()
        return world.collides(robot.to_pin(np.asarray(q, float)), moving_only=True)

    # ------------------------------------------------------------------ motion
    def plan_motion(self, q_goal: np.ndarray, q_start: np.ndarray | None = None,
                    config: MotionConfig = MotionConfig()) -> np.ndarray:
        robot, world = self._need()
        start = self._q if q_start is None else np.asarray(q_start, float)
        self.last_motion_stats: dict = {}
        return plan_path(robot, start, q_goal, self._lower, self._upper, self.config_collides, config,
                         self.last_motion_stats, self._active(config.active_joints))

    def path_states(self, path: np.ndarray) -> list[WorldState]:
        robot, world = self._need()
        held = [(g, o) for g, o in self._held.items() if o is not None]
        out = []
        for q in np.asarray(path, float):
            poses = dict(self._poses)
            qp = robot.to_pin(q)
            for _, obj in held:
                poses[obj] = world.object_world_pose(obj, qp)
            out.append(WorldState(poses, tuple(q), dict(self._held)))
        return out

    def move_to(self, q: np.ndarray) -> None:
        """Set the robot configuration (held objects follow)."""
        robot, _ = self._need()
        q = np.asarray(q, float)
        if q.shape != (robot.dof,):
            raise InputError("q", f"expected {robot.dof} values", f"give values for {list(robot.joint_names)}")
        self._q = q.copy()

    # ------------------------------------------------------------------ grasp / release
    def grasp(self, gripper: str, obj: str) -> None:
        robot, world = self._need()
        if gripper not in robot.grippers:
            raise GraspError(f"robot {robot.name} has no gripper {gripper!r}")
        if obj not in self._poses:
            raise GraspError(f"{obj!r} is not a movable object")
        if obj in world.markers:
            raise GraspError(f"{obj} is a marker (an invisible reference point, e.g. a goal location): "
                             "it has nothing to grasp and never moves")
        if self._held.get(gripper) is not None:
            raise GraspError(f"{gripper} already holds {self._held[gripper]}")
        if obj in self._held.values():
            raise GraspError(f"{obj} is already held")
        tcp = self.forward_kinematics(self._q, [gripper])[gripper]
        spec = self.scene.body(obj)
        rel = tcp.relative(self._poses[obj])
        inside = spec.shape.contains(
            np.array(self._poses[obj].relative(tcp).position)[None], self.grasp_reach)[0]
        if not inside:
            raise GraspError(f"{obj} is out of reach of {gripper}: the tool point is "
                             f"{np.linalg.norm(rel.position):.3f} m from its centre, more than "
                             f"{self.grasp_reach} m outside its shape")
        self._attach(gripper, obj)

    def release(self, gripper: str, support: SupportConfig = SupportConfig()) -> ReleaseResult:
        robot, world = self._need()
        obj = self._held.get(gripper)
        if obj is None:
            raise ReleaseError(f"{gripper} holds nothing", "not_holding")
        pose = world.object_world_pose(obj, robot.to_pin(self._q))
        others = [(f.spec, f.pose) for f in self.scene.fixed]
        others += [(self.scene.body(n), p) for n, p in self._poses.items()
                   if n != obj and n not in self._held.values()]
        result = check_support(self.scene.body(obj), pose, others, support)
        if not result.supported:
            raise ReleaseError(f"cannot release {obj}: {result.reason}", result.reason)
        world.detach(obj, pose)
        self._poses[obj] = pose
        self._held[gripper] = None
        return ReleaseResult(obj, result.supporters, result.reason)
