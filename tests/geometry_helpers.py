"""Random rotations and poses, axis rotations and a sign-blind rotation check for the geometry tests."""
from __future__ import annotations

import math

import numpy as np
from numpy.testing import assert_allclose

from lamp_pddl.geometry import Pose

N = 64  # batch size of the random tests

def random_quats(rng: np.random.Generator, n: int) -> np.ndarray:
    """Uniformly distributed unit quaternions, both signs of w (not canonical)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def random_poses(rng: np.random.Generator, n: int) -> list[Pose]:
    ps = rng.uniform(-2.0, 2.0, size=(n, 3))
    qs = random_quats(rng, n)
    return [Pose.normalized(p, q) for p, q in zip(ps, qs)]


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def assert_same_rotation(q1, q2, atol=1e-9):
    """q and -q are the same rotation: compare up to sign."""
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    sign = np.where(np.sum(q1 * q2, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    assert_allclose(q1, sign * q2, atol=atol)
