"""Unit tests of lamp_pddl.geometry's quaternion functions (conversions, products, log/exp, angles).

Reference values are plain 3x3 matrix products, independent of the quaternion code.
Convention: quaternions (x, y, z, w). Poses and the vectorised algebra: test_geometry.py.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from geometry_helpers import N, assert_same_rotation, random_quats, rot_x, rot_y, rot_z
from lamp_pddl.geometry import (
    Pose,
    matrix_to_quat,
    quat_angle,
    quat_canonical,
    quat_conjugate,
    quat_exp,
    quat_from_axis_angle,
    quat_from_rpy,
    quat_log,
    quat_multiply,
    quat_rotate,
    quat_to_matrix,
    quat_to_rpy,
)


def test_quat_to_matrix_known_rotations():
    a = 0.7
    assert_allclose(quat_to_matrix(quat_from_axis_angle(np.array([1.0, 0, 0]), a)), rot_x(a), atol=1e-12)
    assert_allclose(quat_to_matrix(quat_from_axis_angle(np.array([0, 1.0, 0]), a)), rot_y(a), atol=1e-12)
    assert_allclose(quat_to_matrix(quat_from_axis_angle(np.array([0, 0, 1.0]), a)), rot_z(a), atol=1e-12)
    # scalar-last: (0, 0, sin(a/2), cos(a/2)) is a rotation about z
    q = np.array([0.0, 0.0, math.sin(a / 2), math.cos(a / 2)])
    assert_allclose(quat_to_matrix(q), rot_z(a), atol=1e-12)


def test_quat_to_matrix_is_orthonormal(rng):
    r = quat_to_matrix(random_quats(rng, N))
    assert r.shape == (N, 3, 3)
    assert_allclose(r @ np.swapaxes(r, -1, -2), np.broadcast_to(np.eye(3), (N, 3, 3)), atol=1e-12)
    assert_allclose(np.linalg.det(r), np.ones(N), atol=1e-12)


def test_quat_multiply_matches_matrix_product(rng):
    a, b = random_quats(rng, N), random_quats(rng, N)
    assert_allclose(quat_to_matrix(quat_multiply(a, b)), quat_to_matrix(a) @ quat_to_matrix(b), atol=1e-12)


def test_quat_multiply_is_not_commutative():
    qx = quat_from_axis_angle(np.array([1.0, 0, 0]), 0.5)
    qy = quat_from_axis_angle(np.array([0, 1.0, 0]), 0.5)
    assert not np.allclose(quat_multiply(qx, qy), quat_multiply(qy, qx))


def test_quat_rotate_matches_matrix(rng):
    q = random_quats(rng, N)
    v = rng.normal(size=(N, 3))
    assert_allclose(quat_rotate(q, v), np.einsum("nij,nj->ni", quat_to_matrix(q), v), atol=1e-12)


def test_quat_conjugate_inverts(rng):
    q = random_quats(rng, N)
    ident = quat_multiply(q, quat_conjugate(q))
    assert_allclose(ident, np.broadcast_to([0, 0, 0, 1.0], (N, 4)), atol=1e-12)


def test_quat_canonical_normalises_and_flips(rng):
    q = random_quats(rng, N) * rng.uniform(0.5, 3.0, size=(N, 1))
    c = quat_canonical(q)
    assert_allclose(np.linalg.norm(c, axis=1), np.ones(N), atol=1e-12)
    assert np.all(c[:, 3] >= 0)
    assert_same_rotation(c, q / np.linalg.norm(q, axis=1, keepdims=True))


def test_matrix_quat_round_trip_random(rng):
    q = quat_canonical(random_quats(rng, N))
    back = matrix_to_quat(quat_to_matrix(q))
    assert back.shape == (N, 4)
    assert np.all(back[:, 3] >= 0)
    assert_allclose(back, q, atol=1e-10)


def test_matrix_to_quat_keeps_leading_shape(rng):
    q = quat_canonical(random_quats(rng, 12)).reshape(3, 4, 4)
    back = matrix_to_quat(quat_to_matrix(q))
    assert back.shape == (3, 4, 4)
    assert_allclose(back, q, atol=1e-10)


@pytest.mark.parametrize("angle", [math.pi, math.pi - 1e-9, math.pi - 1e-4, math.pi - 0.01])
def test_matrix_quat_round_trip_near_half_turn(rng, angle):
    # axes along each coordinate axis (each Shepperd branch) and random ones
    axes = np.vstack([np.eye(3), [1.0, 1.0, 0.0], [0.0, -1.0, 1.0], rng.normal(size=(20, 3))])
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    q = quat_from_axis_angle(axes, np.full(len(axes), angle))
    m = quat_to_matrix(q)
    back = matrix_to_quat(m)
    assert_allclose(np.linalg.norm(back, axis=1), np.ones(len(axes)), atol=1e-12)
    # at exactly pi, q and -q both have w = 0: compare rotations, and quaternions up to sign
    assert_allclose(quat_to_matrix(back), m, atol=1e-9)
    assert_same_rotation(back, q, atol=1e-8)


def test_matrix_to_quat_identity_and_half_turns():
    assert_allclose(matrix_to_quat(np.eye(3)), [0, 0, 0, 1], atol=1e-15)
    assert_same_rotation(matrix_to_quat(rot_x(math.pi)), [1, 0, 0, 0])
    assert_same_rotation(matrix_to_quat(rot_y(math.pi)), [0, 1, 0, 0])
    assert_same_rotation(matrix_to_quat(rot_z(math.pi)), [0, 0, 1, 0])


def test_quat_from_rpy_is_urdf_convention():
    roll, pitch, yaw = 0.3, -0.4, 1.2
    expected = rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)
    assert_allclose(quat_to_matrix(quat_from_rpy(roll, pitch, yaw)), expected, atol=1e-12)


def test_rpy_round_trip(rng):
    n = 200
    rpy = np.column_stack([rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, n),
                           rng.uniform(-math.pi / 2 + 1e-3, math.pi / 2 - 1e-3, n),
                           rng.uniform(-math.pi + 1e-3, math.pi - 1e-3, n)])
    qs = np.array([quat_from_rpy(*row) for row in rpy])
    assert np.all(qs[:, 3] >= 0)
    assert_allclose(quat_to_rpy(qs), rpy, atol=1e-9)
    # and Pose.rpy / Pose.from_xyz_rpy agree with it
    for row in rpy[:10]:
        assert_allclose(Pose.from_xyz_rpy(0, 0, 0, *row).rpy(), row, atol=1e-9)


def test_quat_log_exp_round_trip(rng):
    q = quat_canonical(random_quats(rng, N))
    v = quat_log(q)
    angles = np.linalg.norm(v, axis=1)
    assert np.all(angles <= math.pi + 1e-12)
    assert_allclose(quat_exp(v), q, atol=1e-12)
    # the log is axis * angle
    assert_allclose(quat_log(quat_from_axis_angle(np.array([0, 0, 1.0]), 0.5)), [0, 0, 0.5], atol=1e-12)
    assert_allclose(quat_log(np.array([0, 0, 0, 1.0])), [0, 0, 0], atol=1e-15)
    assert_allclose(quat_exp(np.zeros(3)), [0, 0, 0, 1.0], atol=1e-15)


def test_quat_log_small_angles_are_accurate():
    for angle in (1e-13, 1e-10, 1e-6):
        q = quat_from_axis_angle(np.array([0.0, 1.0, 0.0]), angle)
        assert_allclose(quat_log(q), [0, angle, 0], rtol=1e-6, atol=1e-20)


def test_quat_angle(rng):
    a = quat_from_axis_angle(np.array([0.0, 0.0, 1.0]), 0.2)
    b = quat_from_axis_angle(np.array([0.0, 0.0, 1.0]), 0.9)
    assert quat_angle(a, b) == pytest.approx(0.7, abs=1e-9)
    assert quat_angle(a, -a) == pytest.approx(0.0, abs=1e-7)  # q and -q are one rotation
    q = random_quats(rng, N)
    assert np.all(quat_angle(q, random_quats(rng, N)) <= math.pi + 1e-12)
