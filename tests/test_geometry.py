"""Unit tests of lamp_pddl.geometry: poses, their vectorised algebra and input validation.

Reference values are plain 4x4 / 3x3 matrix products, independent of the quaternion code.
Conventions: quaternions (x, y, z, w), poses map local -> parent. Quaternion functions alone:
test_geometry_quaternions.py.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from geometry_helpers import N, assert_same_rotation, random_poses
from lamp_pddl.errors import InputError, NonFiniteError, QuaternionError
from lamp_pddl.geometry import (
    QUAT_TOLERANCE,
    Pose,
    compose_arrays,
    inverse_arrays,
    quat_angle,
    quat_from_axis_angle,
    quat_log,
    quat_to_matrix,
    relative_arrays,
    rotation_features,
)


# ----------------------------------------------------------------------------- Pose algebra
def test_compose_matches_matrix_product(rng):
    for a, b in zip(random_poses(rng, N), random_poses(rng, N)):
        c = a @ b
        assert isinstance(c, Pose)
        assert_allclose(c.matrix(), a.matrix() @ b.matrix(), atol=1e-12)
        assert c.quaternion[3] >= 0


def test_inverse_matches_matrix_inverse(rng):
    for a in random_poses(rng, N):
        assert_allclose(a.inverse().matrix(), np.linalg.inv(a.matrix()), atol=1e-12)
        assert (a @ a.inverse()).is_close(Pose.identity(), 1e-12, 1e-7)


def test_relative_is_inverse_times_other(rng):
    for a, b in zip(random_poses(rng, N), random_poses(rng, N)):
        r = a.relative(b)
        assert_allclose(r.matrix(), np.linalg.inv(a.matrix()) @ b.matrix(), atol=1e-12)
        assert (a @ r).is_close(b, 1e-12, 1e-7)
        assert a.relative(a).is_close(Pose.identity(), 1e-12, 1e-7)


def test_relative_differs_from_swapped_order():
    a = Pose.from_xyz_rpy(1, 0, 0, yaw=math.pi / 2)
    b = Pose.from_xyz_rpy(1, 1, 0)
    # b seen from a: one metre along a's -x (a's x axis points along world +y)
    assert_allclose(a.relative(b).position, [1, 0, 0], atol=1e-12)
    assert_allclose(b.relative(a).position, [0, -1, 0], atol=1e-12)


def test_pose_maps_local_to_parent():
    p = Pose.from_xyz_rpy(1.0, 2.0, 3.0, yaw=math.pi / 2)
    # local +x of a body turned 90 degrees about z points along world +y
    assert_allclose(p.transform_points(np.array([1.0, 0, 0])), [1.0, 3.0, 3.0], atol=1e-12)
    pts = np.array([[0.0, 0, 0], [0, 1, 0], [0, 0, 1]])
    h = np.column_stack([pts, np.ones(3)])
    assert_allclose(p.transform_points(pts), (p.matrix() @ h.T).T[:, :3], atol=1e-12)


def test_from_matrix_round_trip(rng):
    for a in random_poses(rng, 16):
        b = Pose.from_matrix(a.matrix())
        assert b.is_close(a, 1e-12, 1e-7)
        assert_allclose(b.matrix(), a.matrix(), atol=1e-12)


def test_from_matrix_rejects_bad_shape_and_nan():
    with pytest.raises(InputError) as info:
        Pose.from_matrix(np.eye(3))
    assert info.value.field == "matrix"
    m = np.eye(4)
    m[0, 3] = np.nan
    with pytest.raises(InputError):
        Pose.from_matrix(m)


def test_array_round_trip(rng):
    for a in random_poses(rng, 8):
        arr = a.to_array()
        assert arr.shape == (7,)
        assert Pose.from_array(arr) == a
        assert a.to_list() == list(arr)
    with pytest.raises(InputError) as info:
        Pose.from_array([0, 0, 0, 0, 0, 1])
    assert info.value.field == "pose"


def test_feature_round_trip(rng):
    for a in random_poses(rng, N):
        f = a.feature()
        assert f.shape == (6,)
        assert_allclose(f[:3], a.position, atol=0)
        assert np.linalg.norm(f[3:]) <= math.pi + 1e-12
        assert Pose.from_feature(f).is_close(a, 1e-12, 1e-7)


def test_feature_of_known_pose():
    p = Pose.from_xyz_rpy(0.1, 0.2, 0.3, roll=0.4)
    assert_allclose(p.feature(), [0.1, 0.2, 0.3, 0.4, 0, 0], atol=1e-12)


def test_feature_is_sign_invariant():
    q = quat_from_axis_angle(np.array([1.0, 2.0, 3.0]), 2.0)
    assert_allclose(Pose((0, 0, 0), tuple(q)).feature(), Pose((0, 0, 0), tuple(-q)).feature(), atol=1e-12)


def test_rotation_features_continuity_across_half_turn():
    axis = np.array([0.3, -0.5, 0.8])
    eps = 1e-4
    # rotations by pi - eps about axis and pi - eps about -axis are 2*eps apart ...
    a = quat_from_axis_angle(axis, math.pi - eps)
    b = quat_from_axis_angle(-axis, math.pi - eps)
    assert quat_angle(a, b) == pytest.approx(2 * eps, rel=1e-6)
    # ... but their rotation vectors jump by almost 2*pi (the log-map seam) ...
    assert np.linalg.norm(quat_log(a) - quat_log(b)) > 6.0
    # ... while the continuous features stay close (|dF| <= sqrt(2) * angle)
    fa, fb = rotation_features(a), rotation_features(b)
    assert fa.shape == (6,)
    assert np.linalg.norm(fa - fb) < 2 * 2 * eps
    # and the feature is sign-invariant
    assert_allclose(rotation_features(a), rotation_features(-a), atol=1e-15)


def test_rotation_features_lipschitz_on_a_path():
    # a path of rotations through a half turn: features change smoothly at every step
    angles = np.linspace(math.pi - 0.05, math.pi + 0.05, 201)
    q = quat_from_axis_angle(np.array([0.0, 1.0, 1.0]), angles)
    f = rotation_features(q)
    step = np.linalg.norm(np.diff(f, axis=0), axis=1)
    dtheta = angles[1] - angles[0]
    assert np.all(step <= 2.0 * dtheta)
    assert_allclose(f[:, :3], quat_to_matrix(q)[:, :, 0], atol=0)
    assert_allclose(f[:, 3:], quat_to_matrix(q)[:, :, 1], atol=0)


# ----------------------------------------------------------------------------- vectorised
def test_compose_arrays_agrees_with_pose(rng):
    a, b = random_poses(rng, N), random_poses(rng, N)
    pa = np.array([x.position for x in a]); qa = np.array([x.quaternion for x in a])
    pb = np.array([x.position for x in b]); qb = np.array([x.quaternion for x in b])
    p, q = compose_arrays(pa, qa, pb, qb)
    assert p.shape == (N, 3) and q.shape == (N, 4)
    for i in range(N):
        c = a[i] @ b[i]
        assert_allclose(p[i], c.position, atol=1e-12)
        assert_same_rotation(q[i], c.quaternion, atol=1e-12)


def test_relative_arrays_agrees_with_pose(rng):
    a, b = random_poses(rng, N), random_poses(rng, N)
    pa = np.array([x.position for x in a]); qa = np.array([x.quaternion for x in a])
    pb = np.array([x.position for x in b]); qb = np.array([x.quaternion for x in b])
    p, q = relative_arrays(pa, qa, pb, qb)
    assert np.all(q[:, 3] >= 0)
    for i in range(N):
        r = a[i].relative(b[i])
        assert_allclose(p[i], r.position, atol=1e-12)
        assert_allclose(q[i], r.quaternion, atol=1e-12)


def test_relative_arrays_broadcasts_one_frame_over_a_trajectory(rng):
    frame = random_poses(rng, 1)[0]
    traj = random_poses(rng, N)
    pb = np.array([x.position for x in traj]); qb = np.array([x.quaternion for x in traj])
    p, q = relative_arrays(np.array(frame.position), np.array(frame.quaternion), pb, qb)
    assert p.shape == (N, 3)
    for i in range(N):
        assert Pose(tuple(p[i]), tuple(q[i])).is_close(frame.relative(traj[i]), 1e-12, 1e-7)


def test_inverse_arrays_agrees_with_pose(rng):
    a = random_poses(rng, N)
    p, q = inverse_arrays(np.array([x.position for x in a]), np.array([x.quaternion for x in a]))
    for i in range(N):
        inv = a[i].inverse()
        assert_allclose(p[i], inv.position, atol=1e-12)
        assert_same_rotation(q[i], inv.quaternion, atol=1e-12)


# ----------------------------------------------------------------------------- validation
@pytest.mark.parametrize("bad", [(np.nan, 0, 0), (0, np.inf, 0), (0, 0, -np.inf)])
def test_non_finite_position(bad):
    with pytest.raises(NonFiniteError) as info:
        Pose(bad, (0, 0, 0, 1))
    assert info.value.field == "position"
    assert isinstance(info.value, InputError) and isinstance(info.value, ValueError)
    assert "position" in str(info.value)


def test_non_finite_quaternion():
    with pytest.raises(NonFiniteError) as info:
        Pose((0, 0, 0), (0, 0, np.nan, 1))
    assert info.value.field == "quaternion"


@pytest.mark.parametrize("q", [(0, 0, 0, 2.0), (0.1, 0, 0, 1), (0, 0, 0, 1 + 1e-5), (0, 0, 0, 0)])
def test_non_unit_quaternion(q):
    with pytest.raises(QuaternionError) as info:
        Pose((0, 0, 0), q)
    assert info.value.field == "quaternion"
    assert "Pose.normalized" in info.value.fix


def test_quaternion_within_tolerance_is_accepted():
    Pose((0, 0, 0), (0, 0, 0, 1 + 0.5 * QUAT_TOLERANCE))
    Pose((0, 0, 0), (0, 0, 0, -1))  # -identity is a unit quaternion


@pytest.mark.parametrize("kwargs,field", [
    ({"position": (0, 0), "quaternion": (0, 0, 0, 1)}, "position"),
    ({"position": (0, 0, 0, 0), "quaternion": (0, 0, 0, 1)}, "position"),
    ({"position": (0, 0, 0), "quaternion": (0, 0, 1)}, "quaternion"),
    ({"position": "abc", "quaternion": (0, 0, 0, 1)}, "position"),
    ({"position": None, "quaternion": (0, 0, 0, 1)}, "position"),
])
def test_wrong_length_or_type(kwargs, field):
    with pytest.raises(InputError) as info:
        Pose(**kwargs)
    assert type(info.value) is InputError
    assert info.value.field == field


def test_normalized_accepts_approximately_unit_quaternion():
    q = np.array([0.1, 0.2, 0.3, 0.9])
    q = q / np.linalg.norm(q) * (1 + 1e-3)
    with pytest.raises(QuaternionError):
        Pose((0, 0, 0), tuple(q))
    p = Pose.normalized((1, 2, 3), q)
    assert math.sqrt(sum(x * x for x in p.quaternion)) == pytest.approx(1.0, abs=1e-12)
    assert_allclose(p.quaternion, q / np.linalg.norm(q), atol=1e-12)
    assert p.position == (1.0, 2.0, 3.0)
    # and canonicalises to w >= 0
    assert Pose.normalized((0, 0, 0), (0, 0, 0, -3.0)).quaternion == (0.0, 0.0, 0.0, 1.0)


def test_normalized_rejects_zero_and_nan():
    with pytest.raises(InputError) as info:
        Pose.normalized((0, 0, 0), (0, 0, 0, 0))
    assert info.value.field == "quaternion"
    with pytest.raises(NonFiniteError) as info:
        Pose.normalized((np.nan, 0, 0), (0, 0, 0, 1))
    assert info.value.field == "position"


def test_pose_is_a_hashable_value():
    a = Pose((1, 2, 3), (0, 0, 0, 1))
    b = Pose(np.array([1.0, 2.0, 3.0]), np.array([0.0, 0.0, 0.0, 1.0]))
    assert a == b and hash(a) == hash(b)
    assert isinstance(b.position, tuple) and all(type(x) is float for x in b.position)
    with pytest.raises(AttributeError):
        a.position = (0, 0, 0)  # type: ignore[misc]


def test_distance():
    a = Pose.from_xyz_rpy(0, 0, 0)
    b = Pose.from_xyz_rpy(3, 4, 0, yaw=0.5)
    dp, da = a.distance(b)
    assert dp == pytest.approx(5.0)
    assert da == pytest.approx(0.5, abs=1e-9)
    assert not a.is_close(b)
    assert a.is_close(Pose((1e-7, 0, 0), (0, 0, 0, 1)))


def test_pose_product_and_inverse_in_floats_give_the_array_functions_numbers():
    from lamp_pddl.geometry import compose_arrays, inverse_arrays

    rng = np.random.default_rng(7)
    for _ in range(500):
        a = Pose.normalized(rng.normal(size=3) * 3, rng.normal(size=4))
        b = Pose.normalized(rng.normal(size=3), rng.normal(size=4))
        assert a @ b == Pose.normalized(*compose_arrays(a.position, a.quaternion, b.position, b.quaternion))
        assert a.inverse() == Pose.normalized(*inverse_arrays(np.array(a.position), np.array(a.quaternion)))
        assert all(type(x) is float for x in (a @ b).position + a.inverse().quaternion)
