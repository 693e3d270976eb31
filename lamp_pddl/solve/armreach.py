"""How far a mobile manipulator's arm reaches from where its base stands, for skipping hopeless IK.

An arm move's candidates come from a learned region around the reference body, in each of
its equivalent turns: for a square Cafe table, most of them lie on the table's other sides,
out of the arm's reach from where the base parked. Each one cost an IK search (10 restarts)
before it failed: 368 of the 372 arm moves "to the table" in a traced 8-can solve, 11 s.

:func:`arm_reach` samples the arm's joint space once (forward kinematics only, a fixed seed)
and keeps, per 10 cm band of height in the base frame, the largest horizontal distance of
the gripper from the base. A target farther than that (plus a margin for what sampling
misses) cannot be reached by the arm alone; it is not refused a base drive (the whole-body
reach of :mod:`lamp_pddl.solve.reach` does not ask this). Only a planar base has such a frame.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lamp_pddl.geometry import Pose


@dataclass(frozen=True)
class ArmReach:
    z0: float
    """Lower edge of the first band (m, base frame)."""
    band: float
    radius: np.ndarray
    """Largest sampled horizontal distance per band (NaN: no sample reached that height)."""
    margin: float

    def reaches(self, relative: np.ndarray) -> bool:
        """Could the arm alone put the gripper at ``relative`` (x, y, z in the base frame)?"""
        k = int(np.floor((relative[2] - self.z0) / self.band))
        near = self.radius[max(0, k - 1):max(0, k + 2)]
        if not len(near) or np.all(np.isnan(near)):
            return False  # above or below every sampled height, by more than a band
        return float(np.hypot(relative[0], relative[1])) <= float(np.nanmax(near)) + self.margin

    def reaches_from(self, base: Pose, target: Pose) -> bool:
        """:meth:`reaches` for ``target`` (world frame) with the base link at ``base``."""
        return self.reaches(_relative(base, target))


_CACHE: dict[tuple, ArmReach] = {}


def arm_reach(backend, gripper: str, base_link: str, samples: int = 3000, seed: int = 0,
              band: float = 0.1, margin: float = 0.08) -> ArmReach:
    """The reach table of ``backend``'s loaded robot (cached per robot and joint limits: an
    evaluation's worker solves many tasks with the same robot).

    Why 3000 samples and an 8 cm margin: on the Tiago, 3000 samples put the largest distance
    at every height within 3 cm of 20,000 samples' (0.45 s against 4.3 s)."""
    lo, hi = (np.asarray(x, dtype=float) for x in backend.joint_limits)
    key = (backend.scene.robot.model, tuple(backend.joint_names), tuple(backend.arm_joints), lo.tobytes(),
           hi.tobytes(), gripper, base_link, samples, seed, band, margin)
    if key in _CACHE:
        return _CACHE[key]
    names = list(backend.joint_names)
    arm = [names.index(n) for n in backend.arm_joints]
    rng = np.random.default_rng(seed)
    q = np.clip(np.zeros(len(names)), lo, hi)
    points = np.empty((samples, 3))
    for k in range(samples):
        q[arm] = rng.uniform(lo[arm], hi[arm])
        links = backend.forward_kinematics(q, [base_link, gripper])
        points[k] = _relative(links[base_link], links[gripper])
    z0 = float(np.floor(points[:, 2].min() / band) * band)
    bands = np.floor((points[:, 2] - z0) / band).astype(int)
    radius = np.full(bands.max() + 1, np.nan)
    r = np.hypot(points[:, 0], points[:, 1])
    np.fmax.at(radius, bands, r)
    out = ArmReach(z0, band, radius, margin)
    _CACHE[key] = out
    return out


def _relative(base: Pose, pose: Pose) -> np.ndarray:
    return np.asarray((base.inverse() @ pose).position, dtype=float)
