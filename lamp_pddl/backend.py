"""What any simulator must provide to lamp_pddl: the :class:`Backend` protocol.

A backend is a *stateful* kinematic world: ``load`` a scene, then ``set_state``/``get_state``
and query it. Demonstrators, the refiner and the validator only talk to this protocol, so a
different simulator (PyBullet, MuJoCo, a real robot's planning scene) plugs in by
implementing it and registering under the ``lamp_pddl.backends`` entry-point group::

    [project.entry-points."lamp_pddl.backends"]
    mysim = "mysim_lamp:MySimBackend"

Conventions: configurations are numpy vectors in the order of ``joint_names``; poses are
:class:`~lamp_pddl.geometry.Pose` in the world frame; paths are ``(N, n)`` arrays already
densified to ``MotionConfig``'s resolution and re-checked for collisions by the backend.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, Sequence, runtime_checkable

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import Scene, WorldState
from lamp_pddl.support import SupportConfig


@dataclass(frozen=True)
class IKConfig:
    """Damped-least-squares inverse kinematics."""

    position_tolerance: float = 1e-4
    rotation_tolerance: float = 1e-3
    max_iterations: int = 100
    restarts: int = 20
    damping: float = 1e-4
    step: float = 1.0
    collision_free: bool = True
    """Reject solutions in collision (with held objects) and try another restart."""
    seed: int = 0
    active_joints: tuple[str, ...] | None = None
    """Only these joints may move (others keep the seed's values); None = all. E.g. Tiago's arm
    and torso only, for a grasp from where the base stands."""


@dataclass(frozen=True)
class MotionConfig:
    """Sampling-based motion planning and the path resolution every consumer relies on."""

    planner: str = "RRTConnect"
    timeout: float = 5.0
    """Seconds OMPL may search per attempt."""
    attempts: int = 3
    simplify: bool = True
    """Shorten OMPL's path (vertex reduction + rope shortcutting, both bounded by step counts,
    never by wall-clock time, so the result does not depend on machine load)."""
    validity_resolution: float = 0.005
    """OMPL's edge-check resolution as a fraction of the space extent (see dependency notes:
    0.01 let 2 of 20 Panda paths clip obstacles, 0.002 none). Every returned path is densified
    and re-checked state by state, and a clipping one is discarded and planned again, so this
    trades OMPL's checks for occasional retries: 0.005 instead of 0.002 took expert Cafe with
    8 cans from 65 s to 43 s."""
    clip_retry: float = 1.0
    """When a path clipped an obstacle between OMPL's edge checks (the re-check found a colliding
    state), the attempts left, at least one more, check edges this many times finer; 1 (the
    default, which the demonstrator uses) does not. A narrow passage (a plank stood on end 3.5 cm
    from the next) makes every coarse path clip: a Keva expert solve failed 34 of 34 motions of
    one step so, each a new candidate pose."""
    max_joint_step: float = 0.02
    """Largest change of a revolute joint between consecutive path states (rad)."""
    max_linear_step: float = 0.01
    """Largest change of a prismatic/base-translation coordinate between states (m)."""
    max_gripper_step: float = 0.01
    """Largest gripper (TCP) travel between consecutive states (m)."""
    seed: int = 0
    active_joints: tuple[str, ...] | None = None
    """Plan only in these joints (the others must be equal at start and goal); None = all.
    Planning an arm motion of a mobile manipulator in 7 instead of 11 dimensions is much faster."""


@dataclass(frozen=True)
class ReleaseResult:
    """Outcome of a successful release."""

    obj: str
    supporters: tuple[str, ...]
    reason: str


@runtime_checkable
class Backend(Protocol):
    """The kinematic-world interface; see the module docstring."""

    name: str

    @classmethod
    def robot_names(cls) -> tuple[str, ...]:
        """Robot models this backend can load (``Scene.robot.model`` must be one)."""

    def load(self, scene: Scene) -> None:
        """Build the world for ``scene``; the state becomes the robot's home pose with every
        movable object at the identity pose until ``set_state`` is called."""

    @property
    def scene(self) -> Scene: ...

    @property
    def joint_names(self) -> tuple[str, ...]: ...

    @property
    def joint_limits(self) -> tuple[np.ndarray, np.ndarray]: ...

    @property
    def joint_kinds(self) -> tuple[str, ...]:
        """Per joint ``"revolute"`` (radians) or ``"linear"`` (metres): sets its step limit."""

    @property
    def arm_joints(self) -> tuple[str, ...]:
        """Joints that move the gripper relative to the robot's base (all, for a fixed arm);
        pass them as ``active_joints`` to manipulate without driving."""

    @property
    def grippers(self) -> tuple[str, ...]:
        """Gripper names (keys of ``WorldState.held``)."""

    @property
    def link_frames(self) -> tuple[str, ...]:
        """Named robot frames a recorder stores each step (e.g. ``gripper``, ``base``)."""

    def home(self) -> np.ndarray:
        """A collision-free reference configuration."""

    def get_state(self) -> WorldState: ...

    def set_state(self, state: WorldState) -> None:
        """Adopt ``state``; held objects keep their pose relative to their gripper."""

    def forward_kinematics(self, q: np.ndarray, frames: Sequence[str] | None = None) -> dict[str, Pose]:
        """World poses of ``frames`` (default: ``link_frames``) at configuration ``q``."""

    def inverse_kinematics(self, gripper: str, target: Pose, q_seed: np.ndarray | None = None,
                           config: IKConfig = IKConfig()) -> np.ndarray:
        """A configuration putting ``gripper`` at ``target``; raises ``IKFailure``."""

    def in_collision(self, state: WorldState | None = None) -> bool:
        """Is ``state`` (default: the current one) in collision? Resting contacts and the
        gripper's contact with its held object are not collisions."""

    def colliding_pairs(self, state: WorldState | None = None) -> list[tuple[str, str]]:
        """Every colliding pair of body/link names, for diagnostics."""

    def plan_motion(self, q_goal: np.ndarray, q_start: np.ndarray | None = None,
                    config: MotionConfig = MotionConfig()) -> np.ndarray:
        """A collision-free densified path from ``q_start`` (default: current) to ``q_goal``
        carrying the currently held objects; raises ``MotionPlanningFailure``."""

    def move_to(self, q: np.ndarray) -> None:
        """Set the robot configuration; held objects move with their grippers. (``set_state``
        instead takes every pose from the state it is given.)"""

    def config_collides(self, q: np.ndarray) -> bool:
        """Would the moving bodies (robot and held objects) collide at configuration ``q``?"""

    def path_states(self, path: np.ndarray) -> list[WorldState]:
        """World states along ``path`` (held objects moved with their gripper)."""

    def grasp(self, gripper: str, obj: str) -> None:
        """Attach ``obj`` to ``gripper`` with their current relative transform."""

    def release(self, gripper: str, support: SupportConfig = SupportConfig()) -> ReleaseResult:
        """Detach the held object if it is statically supported; else raise ``ReleaseError``."""
