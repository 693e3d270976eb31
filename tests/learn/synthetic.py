"""Small synthetic datasets with known regions (no simulator needed).

A fixed ``anchor`` box and a movable ``puck``: in every demo the puck travels in 5 mm steps to
region A (5 cm in +x of the anchor, above it), dwells, then to region B (7 cm in +y), dwells.
Nothing else dwells anywhere, so exactly two anchor-puck regions exist.
"""
from __future__ import annotations

import numpy as np

from lamp_pddl.dataset import Dataset, Manifest, Trajectory
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene
from lamp_pddl.shapes import Box

REGION_A = np.array([0.05, 0.0, 0.06])
REGION_B = np.array([0.0, 0.07, 0.06])


def scene() -> Scene:
    return Scene("synthetic", ("anchor", "puck"), (FixedObject(ObjectSpec("anchor1", "anchor", Box((0.1, 0.2, 0.04))),
                                                               Pose()),),
                 (ObjectSpec("puck1", "puck", Box((0.03, 0.03, 0.02)), "z", 0),), RobotSpec("none"))


def manifest() -> Manifest:
    return Manifest("synthetic", "none", "none", scene(), (), (), (), (), {"max_linear_step": 0.01}, 0, "test")


def _line(a: np.ndarray, b: np.ndarray, step: float = 0.005) -> np.ndarray:
    n = max(2, int(np.ceil(np.linalg.norm(b - a) / step)) + 1)
    return a + np.linspace(0, 1, n)[:, None] * (b - a)


def demo_positions(rng: np.random.Generator, dwell: int = 5) -> np.ndarray:
    start = np.array([rng.uniform(0.3, 0.5), rng.uniform(-0.3, 0.3), 0.06])
    a = REGION_A + rng.normal(0, 0.002, 3)
    b = REGION_B + rng.normal(0, 0.002, 3)
    return np.concatenate([_line(start, a), np.repeat(a[None], dwell, 0), _line(a, b)[1:],
                           np.repeat(b[None], dwell, 0)])


def trajectory(positions: np.ndarray, success: bool) -> Trajectory:
    T = len(positions)
    poses = np.zeros((T, 1, 7))
    poses[:, 0, :3] = positions
    poses[:, 0, 6] = 1.0
    return Trajectory(("puck1",), (), (), poses, np.zeros((T, 0, 7)), np.zeros((T, 0)), np.zeros((T, 0), np.int32),
                      success)


def write_dataset(root, n: int = 12, truncated: int = 0, seed: int = 0) -> Dataset:
    ds = Dataset.create(root, manifest())
    rng = np.random.default_rng(seed)
    for i in range(n):
        ds.write_demo(i, trajectory(demo_positions(rng), True))
    for i in range(n, n + truncated):
        pos = demo_positions(rng)
        ds.write_demo(i, trajectory(pos[: int(rng.integers(3, len(pos) - 3))], False))
    return ds
