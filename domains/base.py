"""What a benchmark domain provides, and the scripted pick-and-place demonstrator they share.

A domain (see :class:`Domain`) knows its scenery, object types, robots, how to draw a simple
training task, how to demonstrate it, and how to build larger test tasks. The demonstrator
knows grasps and targets (that knowledge never reaches the learner: a dataset stores only
poses); it plans every motion with the backend, never teleports, and records every state.

Goal locations are shown to the learner as :class:`~lamp_pddl.shapes.Marker` bodies of the
one type :data:`GOAL_TYPE` (:func:`goal_marker`): invisible reference points whose (constant)
poses every trajectory records, so a learner reading only trajectories can invent relations
such as "plank at the structure's goal location" (the paper's Keva ``loc_plank_k``).
Demonstrators never touch them.

Unsuccessful demonstrations (about half of a dataset, as in the paper) come from
:class:`FailurePlan`: the script is cut after a random number of segments, or its last
motion is aborted part-way.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol

import numpy as np

from lamp_pddl.backend import IKConfig, MotionConfig
from lamp_pddl.errors import BackendError
from lamp_pddl.geometry import Pose
from lamp_pddl.recorder import Recorder
from lamp_pddl.scene import ObjectSpec
from lamp_pddl.shapes import Marker
from lamp_pddl.task import Task

TOP_DOWN = (1.0, 0.0, 0.0, 0.0)
"""Tool z pointing straight down."""


GOAL_TYPE = "loc"
"""The type of every goal-location marker (add it to a scene's types)."""


def goal_marker(name: str) -> ObjectSpec:
    """A movable goal-location marker named ``name`` (its pose lives in the state)."""
    return ObjectSpec(name, GOAL_TYPE, Marker())


def top_down(yaw: float) -> tuple[float, float, float, float]:
    """Tool z down, rotated by ``yaw`` about the world vertical."""
    return (Pose((0, 0, 0), (0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2))) @ Pose((0, 0, 0), TOP_DOWN)).quaternion


class Domain(Protocol):
    name: str
    training_robot: str
    test_robot: str
    description: str

    def training_scene(self) -> object:
        """The scene every training demo shares (the dataset manifest stores it)."""

    def training_task(self, rng: np.random.Generator) -> Task:
        """A random simple training task in :meth:`training_scene`."""

    def demonstrate(self, demo: "ScriptedDemo", task: Task) -> list[Callable[[], None]]:
        """The scripted segments solving ``task`` (each a callable that moves and records)."""

    def test_tasks(self) -> dict[str, Callable[[], Task]]:
        """Named test-task builders."""


@dataclass(frozen=True)
class FailurePlan:
    """How (and whether) a demo fails: ``mode`` is None, "truncate" or "abort"."""

    mode: str | None
    keep_segments: int = 0
    abort_fraction: float = 1.0

    @staticmethod
    def draw(rng: np.random.Generator, n_segments: int, failure_rate: float = 0.5) -> "FailurePlan":
        if n_segments < 2 or rng.random() >= failure_rate:
            return FailurePlan(None, n_segments)
        keep = int(rng.integers(1, n_segments))
        if rng.random() < 0.5:
            return FailurePlan("truncate", keep)
        return FailurePlan("abort", keep, float(rng.uniform(0.2, 0.8)))


class ScriptedDemo:
    """Motion primitives that plan with the backend and record every state they pass."""

    def __init__(self, backend, rng: np.random.Generator, motion: MotionConfig = MotionConfig()):
        self.backend = backend
        self.rng = rng
        self.motion = motion
        self.recorder = Recorder(backend)
        self.abort_fraction: float | None = None
        self._plans = 0

    def _seed(self) -> int:
        self._plans += 1
        return int(self.rng.integers(0, 2**31 - 1))

    def move_gripper(self, target: Pose, active_joints: tuple[str, ...] | None = None) -> None:
        """IK (seeded from the current configuration), then a planned, recorded motion."""
        b = self.backend
        q0 = np.array(b.get_state().joints)
        q = b.inverse_kinematics("gripper", target, q_seed=q0,
                                 config=IKConfig(seed=self._seed(), active_joints=active_joints))
        self.move_joints(q, active_joints)

    def move_joints(self, q: np.ndarray, active_joints: tuple[str, ...] | None = None) -> None:
        cfg = MotionConfig(planner=self.motion.planner, timeout=self.motion.timeout, attempts=self.motion.attempts,
                           seed=self._seed(), active_joints=active_joints)
        path = self.backend.plan_motion(q, config=cfg)
        if self.abort_fraction is not None:  # an aborted motion: stop part-way
            path = path[: max(2, int(len(path) * self.abort_fraction))]
        self.recorder.follow(path)

    def grasp(self, obj: str) -> None:
        self.backend.grasp("gripper", obj)
        self.recorder.snapshot()

    def release(self) -> None:
        self.backend.release("gripper")
        self.recorder.snapshot()


@dataclass(frozen=True)
class DemoOutcome:
    success: bool
    failure: FailurePlan
    error: str = ""


def run_script(demo: ScriptedDemo, segments: list[Callable[[], None]], failure: FailurePlan) -> DemoOutcome:
    """Run ``segments`` under ``failure``; a planning error ends the demo as unsuccessful."""
    demo.recorder.snapshot()
    n = len(segments) if failure.mode is None else failure.keep_segments
    for k, segment in enumerate(segments[:n]):
        if failure.mode == "abort" and k == n - 1:
            demo.abort_fraction = failure.abort_fraction
        try:
            segment()
        except BackendError as exc:
            return DemoOutcome(False, failure, f"segment {k}: {exc}")
        finally:
            demo.abort_fraction = None
    return DemoOutcome(failure.mode is None, failure)
