"""Record what a backend does, step by step, as a :class:`~lamp_pddl.dataset.Trajectory`.

The recorder stores exactly what a robot's logger would: each state's body poses, joints,
held objects and the backend's link frames. Demonstrators and the refiner both use it, so a
refined plan and a demonstration have the same format and pass the same validator.
"""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from lamp_pddl.dataset import Trajectory
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import WorldState


class Recorder:
    def __init__(self, backend):
        self.backend = backend
        self.states: list[WorldState] = []
        self.links: list[Mapping[str, Pose]] = []

    def snapshot(self) -> None:
        """Record the backend's current state."""
        state = self.backend.get_state()
        self._add(state)

    def _add(self, state: WorldState) -> None:
        self.states.append(state)
        self.links.append(self.backend.forward_kinematics(np.array(state.joints)))

    def follow(self, path: np.ndarray) -> None:
        """Move along ``path`` (carrying held objects), recording every state after the first."""
        states = self.backend.path_states(path)
        for s in states[1:]:
            self._add(s)
        self.backend.move_to(path[-1])

    def __len__(self) -> int:
        return len(self.states)

    def trajectory(self, success: bool, meta: Mapping[str, Any] | None = None) -> Trajectory:
        return Trajectory.from_states(self.states, self.links, success, meta)
