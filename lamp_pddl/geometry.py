"""Rigid poses and their vectorised algebra.

Conventions (used everywhere in lamp_pddl, in files and in code):

* A pose maps points from a body's local frame into its parent frame (usually the world):
  ``p_parent = R(q) @ p_local + t``.
* Positions are metres; quaternions are **unit, scalar-last** ``(x, y, z, w)``, the order of
  Pinocchio's ``XYZQUAT`` and of SciPy. ``q`` and ``-q`` are the same rotation; functions that
  return quaternions canonicalise to ``w >= 0``.
* ``a @ b`` composes (``T_a * T_b``); ``a.relative(b)`` is ``inv(T_a) * T_b``, the pose of ``b``
  seen from ``a``'s frame: the quantity LAMP learns regions over.
* The 6-D feature vector is ``[x, y, z, rx, ry, rz]``: position plus the rotation vector
  (axis * angle, angle in ``[0, pi]``). The rotation vector is the log map, smooth everywhere
  except at exactly ``pi``, where ``v`` and ``-v`` coincide; learners that need a feature without
  that seam should use :func:`rotation_features` (sin/cos style, continuous).

Array functions take ``(..., 3)`` positions and ``(..., 4)`` quaternions and broadcast, so a
whole demonstration (thousands of steps) is transformed in one call.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lamp_pddl.errors import InputError, NonFiniteError, QuaternionError

QUAT_TOLERANCE = 1e-6
"""Largest allowed ``| |q| - 1 |`` for a quaternion given as input."""


# ----------------------------------------------------------------------------- arrays
def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a * b`` of ``(..., 4)`` xyzw quaternions."""
    ax, ay, az, aw = np.moveaxis(np.asarray(a, float), -1, 0)
    bx, by, bz, bw = np.moveaxis(np.asarray(b, float), -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        axis=-1,
    )


def quat_conjugate(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, float)
    return np.concatenate([-q[..., :3], q[..., 3:]], axis=-1)


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``np.cross`` of ``(..., 3)`` vectors (broadcast), written out: ``np.cross`` spends most of
    its time on axis bookkeeping, which dominated pose arithmetic in refinement profiles."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate ``(..., 3)`` vectors by ``(..., 4)`` unit quaternions."""
    q = np.asarray(q, float)
    v = np.asarray(v, float)
    u = q[..., :3]
    w = q[..., 3:]
    t = 2.0 * cross3(u, v)
    return v + w * t + cross3(u, t)


def quat_canonical(q: np.ndarray) -> np.ndarray:
    """Normalise and flip to ``w >= 0`` so equal rotations have equal coordinates."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., 3:] < 0.0, -q, q)


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """``(..., 4)`` xyzw -> ``(..., 3, 3)`` rotation matrices."""
    x, y, z, w = np.moveaxis(np.asarray(q, float), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=-2,
    )


def matrix_to_quat(m: np.ndarray) -> np.ndarray:
    """``(..., 3, 3)`` rotation matrices -> canonical xyzw quaternions (Shepperd's method)."""
    m = np.asarray(m, float)
    flat = m.reshape(-1, 3, 3)
    out = np.empty((flat.shape[0], 4))
    tr = np.trace(flat, axis1=1, axis2=2)
    diag = np.stack([flat[:, 0, 0], flat[:, 1, 1], flat[:, 2, 2], tr], axis=1)
    choice = np.argmax(diag, axis=1)
    for k in range(4):
        sel = choice == k
        if not np.any(sel):
            continue
        r = flat[sel]
        if k == 3:
            s = np.sqrt(1.0 + tr[sel]) * 2.0
            out[sel] = np.stack(
                [(r[:, 2, 1] - r[:, 1, 2]) / s, (r[:, 0, 2] - r[:, 2, 0]) / s,
                 (r[:, 1, 0] - r[:, 0, 1]) / s, 0.25 * s], axis=1)
        else:
            i, j, kk = k, (k + 1) % 3, (k + 2) % 3
            s = np.sqrt(np.maximum(1.0 + r[:, i, i] - r[:, j, j] - r[:, kk, kk], 0.0)) * 2.0
            vals = np.empty((r.shape[0], 4))
            vals[:, i] = 0.25 * s
            vals[:, j] = (r[:, j, i] + r[:, i, j]) / s
            vals[:, kk] = (r[:, kk, i] + r[:, i, kk]) / s
            vals[:, 3] = (r[:, kk, j] - r[:, j, kk]) / s
            out[sel] = vals
    return quat_canonical(out).reshape(m.shape[:-2] + (4,))


def quat_from_axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    axis = np.asarray(axis, float)
    axis = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    half = 0.5 * np.asarray(angle, float)[..., None]
    return np.concatenate([axis * np.sin(half), np.cos(half)], axis=-1)


def quat_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Fixed-axis roll (x), pitch (y), yaw (z): ``R = Rz(yaw) Ry(pitch) Rx(roll)`` as in URDF."""
    qx = quat_from_axis_angle(np.array([1.0, 0, 0]), roll)
    qy = quat_from_axis_angle(np.array([0, 1.0, 0]), pitch)
    qz = quat_from_axis_angle(np.array([0, 0, 1.0]), yaw)
    return quat_canonical(quat_multiply(qz, quat_multiply(qy, qx)))


def quat_to_rpy(q: np.ndarray) -> np.ndarray:
    """Inverse of :func:`quat_from_rpy` (``(..., 3)`` roll, pitch, yaw)."""
    r = quat_to_matrix(q)
    pitch = np.arcsin(np.clip(-r[..., 2, 0], -1.0, 1.0))
    roll = np.arctan2(r[..., 2, 1], r[..., 2, 2])
    yaw = np.arctan2(r[..., 1, 0], r[..., 0, 0])
    return np.stack([roll, pitch, yaw], axis=-1)


def quat_log(q: np.ndarray) -> np.ndarray:
    """Rotation vectors (axis * angle, angle in [0, pi]) of ``(..., 4)`` quaternions."""
    q = quat_canonical(q)
    v = q[..., :3]
    s = np.linalg.norm(v, axis=-1)
    angle = 2.0 * np.arctan2(s, q[..., 3])
    scale = np.where(s > 1e-12, angle / np.where(s > 1e-12, s, 1.0), 2.0)
    return v * scale[..., None]


def quat_exp(rotvec: np.ndarray) -> np.ndarray:
    rotvec = np.asarray(rotvec, float)
    angle = np.linalg.norm(rotvec, axis=-1)
    half = 0.5 * angle
    scale = np.where(angle > 1e-12, np.sin(half) / np.where(angle > 1e-12, angle, 1.0), 0.5)
    return np.concatenate([rotvec * scale[..., None], np.cos(half)[..., None]], axis=-1)


def quat_angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Geodesic angle in radians between rotations ``a`` and ``b``."""
    d = np.abs(np.sum(np.asarray(a, float) * np.asarray(b, float), axis=-1))
    return 2.0 * np.arccos(np.clip(d, 0.0, 1.0))


def compose_arrays(pa, qa, pb, qb) -> tuple[np.ndarray, np.ndarray]:
    """``T_a * T_b`` for arrays of positions/quaternions."""
    return np.asarray(pa, float) + quat_rotate(qa, pb), quat_multiply(qa, qb)


def _rotate_floats(q, v) -> tuple[float, float, float]:
    """:func:`quat_rotate` of one vector in plain floats, the same operations in the same order
    (so the same numbers): numpy's per-call overhead made one pose product cost 60 us."""
    ux, uy, uz, w = q
    vx, vy, vz = v
    tx, ty, tz = 2.0 * (uy * vz - uz * vy), 2.0 * (uz * vx - ux * vz), 2.0 * (ux * vy - uy * vx)
    return (vx + w * tx + (uy * tz - uz * ty), vy + w * ty + (uz * tx - ux * tz), vz + w * tz + (ux * ty - uy * tx))


def _compose_floats(pa, qa, pb, qb) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """:func:`compose_arrays` of one pair of poses in plain floats (same numbers)."""
    r = _rotate_floats(qa, pb)
    ax, ay, az, aw = qa
    bx, by, bz, bw = qb
    return (pa[0] + r[0], pa[1] + r[1], pa[2] + r[2]), (
        aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def inverse_arrays(p, q) -> tuple[np.ndarray, np.ndarray]:
    qi = quat_conjugate(q)
    return -quat_rotate(qi, p), qi


def relative_arrays(pa, qa, pb, qb) -> tuple[np.ndarray, np.ndarray]:
    """``inv(T_a) * T_b``: pose of ``b`` in ``a``'s frame, vectorised over leading axes."""
    qai = quat_conjugate(qa)
    return quat_rotate(qai, np.asarray(pb, float) - np.asarray(pa, float)), quat_canonical(
        quat_multiply(qai, qb))


def rotation_features(q: np.ndarray) -> np.ndarray:
    """Continuous 6-D rotation feature: the first two columns of ``R`` (Zhou et al. 2019).

    Unlike Euler angles or the rotation vector it has no seam, so nearby rotations always
    have nearby features.
    """
    r = quat_to_matrix(q)
    return np.concatenate([r[..., :, 0], r[..., :, 1]], axis=-1)


# ----------------------------------------------------------------------------- Pose
def finite_vector(values, n: int, field: str, fix: str = "replace NaN/inf by a finite number"
                  ) -> tuple[float, ...]:
    """``values`` as a tuple of ``n`` finite floats, else an InputError naming ``field``."""
    if isinstance(values, tuple) and len(values) == n:  # the common case, without numpy
        try:
            out = tuple(float(x) for x in values)
        except (TypeError, ValueError):
            out = None
        if out is not None and all(map(math.isfinite, out)):
            return out
    try:
        arr = np.asarray(values, dtype=float).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise InputError(field, f"expected {n} numbers, got {values!r}", f"give {n} numbers") from exc
    if arr.shape != (n,):
        raise InputError(field, f"expected {n} numbers, got {arr.size}", f"give exactly {n} numbers")
    if not np.all(np.isfinite(arr)):
        raise NonFiniteError(field, f"non-finite value in {arr.tolist()}", fix)
    return tuple(float(x) for x in arr)




@dataclass(frozen=True)
class Pose:
    """A rigid transform: ``position`` (m) and unit ``quaternion`` (x, y, z, w).

    Construction validates: a non-finite number or a quaternion whose norm is off by more than
    :data:`QUAT_TOLERANCE` raises :class:`~lamp_pddl.errors.InputError`. Use
    :meth:`normalized` to build from a quaternion that is only approximately unit.
    """

    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quaternion: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)

    def __post_init__(self) -> None:
        p = finite_vector(self.position, 3, "position")
        q = finite_vector(self.quaternion, 4, "quaternion")
        norm = math.sqrt(sum(x * x for x in q))
        if abs(norm - 1.0) > QUAT_TOLERANCE:
            raise QuaternionError(
                "quaternion", f"not a unit quaternion (norm {norm:.6g})",
                "normalise it (x, y, z, w order) or build the pose with Pose.normalized(...)")
        object.__setattr__(self, "position", p)
        object.__setattr__(self, "quaternion", q)

    # constructors -----------------------------------------------------------------
    @staticmethod
    def _checked(position: tuple[float, ...], quaternion: tuple[float, ...]) -> "Pose":
        """A pose from plain-float tuples the caller has already checked (finite, unit
        quaternion): skips validation, for building thousands of trajectory states at once."""
        p = object.__new__(Pose)
        object.__setattr__(p, "position", position)
        object.__setattr__(p, "quaternion", quaternion)
        return p

    @staticmethod
    def identity() -> "Pose":
        return Pose()

    @staticmethod
    def normalized(position, quaternion) -> "Pose":
        q = finite_vector(quaternion, 4, "quaternion")
        norm = math.sqrt(sum(x * x for x in q))
        if norm < 1e-9:
            raise InputError("quaternion", "zero quaternion", "give a non-zero (x, y, z, w)")
        p = finite_vector(tuple(position.tolist()) if isinstance(position, np.ndarray) and position.ndim == 1
                          else tuple(position), 3, "position")
        return Pose._unit(p, q)  # finite and non-zero: normalised and flipped to w >= 0 there

    @staticmethod
    def _unit(p: tuple[float, float, float], q: tuple[float, float, float, float]) -> "Pose":
        """Normalise plain-float tuples and flip to ``w >= 0`` (quat_canonical, the same
        numbers): pose algebra's results come here without :meth:`normalized`'s conversions;
        anything non-finite or degenerate goes through :meth:`normalized` for its error."""
        x, y, z, w = q
        norm = math.sqrt(x * x + y * y + z * z + w * w)
        if not 1e-9 <= norm < math.inf or not all(map(math.isfinite, p)):
            return Pose.normalized(p, q)
        x, y, z, w = x / norm, y / norm, z / norm, w / norm
        return Pose._checked(p, (-x, -y, -z, -w) if w < 0.0 else (x, y, z, w))

    @staticmethod
    def from_xyz_rpy(x=0.0, y=0.0, z=0.0, roll=0.0, pitch=0.0, yaw=0.0) -> "Pose":
        return Pose((x, y, z), tuple(quat_from_rpy(roll, pitch, yaw).tolist()))

    @staticmethod
    def from_matrix(m) -> "Pose":
        m = np.asarray(m, float)
        if m.shape != (4, 4) or not np.all(np.isfinite(m)):
            raise InputError("matrix", "expected a finite 4x4 homogeneous matrix", "pass a 4x4 array")
        return Pose.normalized(m[:3, 3], matrix_to_quat(m[:3, :3]))

    @staticmethod
    def from_feature(f) -> "Pose":
        f = np.asarray(f, float)
        return Pose.normalized(f[:3], quat_exp(f[3:6]))

    @staticmethod
    def from_array(a) -> "Pose":
        """From a 7-vector ``[x, y, z, qx, qy, qz, qw]`` (the dataset layout)."""
        a = np.asarray(a, float).reshape(-1)
        if a.shape != (7,):
            raise InputError("pose", f"expected 7 numbers, got {a.size}", "use [x, y, z, qx, qy, qz, qw]")
        return Pose(tuple(a[:3]), tuple(a[3:]))

    # algebra ------------------------------------------------------------------------
    def __matmul__(self, other: "Pose") -> "Pose":
        return Pose._unit(*_compose_floats(self.position, self.quaternion, other.position, other.quaternion))

    def inverse(self) -> "Pose":
        x, y, z, w = self.quaternion
        qi = (-x, -y, -z, w)
        return Pose._unit(tuple(-v for v in _rotate_floats(qi, self.position)), qi)

    def relative(self, other: "Pose") -> "Pose":
        """Pose of ``other`` in this pose's frame: ``inv(self) @ other``."""
        p, q = relative_arrays(self.position, self.quaternion, other.position, other.quaternion)
        return Pose.normalized(p, q)

    def transform_points(self, pts) -> np.ndarray:
        return np.asarray(self.position) + quat_rotate(np.array(self.quaternion), pts)

    # views --------------------------------------------------------------------------
    def matrix(self) -> np.ndarray:
        m = np.eye(4)
        m[:3, :3] = quat_to_matrix(np.array(self.quaternion))
        m[:3, 3] = self.position
        return m

    def rotation(self) -> np.ndarray:
        return quat_to_matrix(np.array(self.quaternion))

    def to_array(self) -> np.ndarray:
        return np.array(self.position + self.quaternion)

    def feature(self) -> np.ndarray:
        """6-D ``[x, y, z, rx, ry, rz]`` (position + rotation vector); see module docstring."""
        return np.concatenate([self.position, quat_log(np.array(self.quaternion))])

    def rpy(self) -> tuple[float, float, float]:
        return tuple(float(x) for x in quat_to_rpy(np.array(self.quaternion)))

    def distance(self, other: "Pose") -> tuple[float, float]:
        """(translation distance in m, rotation angle in rad) to ``other``."""
        dp = float(np.linalg.norm(np.subtract(self.position, other.position)))
        return dp, float(quat_angle(np.array(self.quaternion), np.array(other.quaternion)))

    def is_close(self, other: "Pose", pos_tol: float = 1e-6, ang_tol: float = 1e-6) -> bool:
        dp, da = self.distance(other)
        return dp <= pos_tol and da <= ang_tol

    def to_list(self) -> list[float]:
        return list(self.position + self.quaternion)
