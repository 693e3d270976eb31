"""Relative poses between object pairs, as continuous features with symmetries folded out.

For an ordered type pair ``(t1, t2)`` (``t1`` first in :func:`~lamp_pddl.learn.objects.type_order`)
every ordered object pair ``(a, b)`` gives, at each step, the pose of ``b`` in ``a``'s frame,
``inv(T_a) * T_b``. It becomes a feature vector::

    [x, y, z, rotation features]

Rotation features have no seam (no Euler angles, no rotation vector near pi):

* ``b`` without symmetry: the first two columns of the rotation matrix (6 numbers);
* ``b`` symmetric about its axis ``k`` with continuous symmetry (a can): only column ``k``, the
  direction of that axis in ``a``'s frame (3 numbers); the turn about it is meaningless;
* ``b`` with an ``n``-fold symmetry: the representative among the ``n`` equivalent rotations
  closest to identity, then 6 numbers.

If ``a`` itself is symmetric about axis ``k`` (a can seen as the reference), the whole relative
pose is turned about ``k`` until ``b`` lies at azimuth 0 (continuous), or into the first sector
of ``2 pi / n`` (discrete): a ring of grasps around a can is then one compact cluster. A movable
box is also the same box turned over; its frame is chosen among those that see the world vertical
alike (the turns about the vertical), so "on the plank" and "under it" stay two relations.

Two more per-step facts travel with each feature: the **grasp channel** for gripper pairs
(0 holds nothing, 1 holds ``b``, 2 holds another body; -1 when ``a`` is not a gripper) and a
**rest flag** (the pair's relative pose is the same as at the previous or next step): critical
regions are where bodies dwell relative to each other, not the places a motion sweeps through.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from lamp_pddl.geometry import (cross3, matrix_to_quat, quat_angle, quat_from_axis_angle, quat_multiply,
                                quat_to_matrix, relative_arrays)
from lamp_pddl.learn.objects import ROBOT, STATIC, LearnerObject

AXES = {"x": 0, "y": 1, "z": 2}
FOLD_REFERENCE = 0.3
"""Centre (radians) of the canonical sector of a discrete symmetry. Sector edges then fall at
odd angles (e.g. 107 deg for a half-turn symmetry), not at 0 or 90 deg where aligned objects sit;
a sample on an edge would be split between two mirrored clusters."""


@dataclass(frozen=True)
class RestConfig:
    """A pair is at rest at a step when its relative pose moved less than this to a neighbour step."""

    position: float = 1e-3
    angle: float = 1e-2


def feature_dim(secondary: LearnerObject) -> int:
    return 6 if secondary.symmetry_axis is None or secondary.symmetry_order else 3


FLIP_ROTATION_REFERENCE = (0.1, 0.2, 0.3)
"""Rotation vector of the reference a flip-symmetric body's rotation is folded towards: off
every axis, so that no two equivalent orientations of an axis-aligned body tie."""


def symmetry_group(obj: LearnerObject) -> np.ndarray:
    """``(m, 3, 3)`` rotations that leave a discretely symmetric body unchanged (identity first):
    the ``n`` turns about its axis, and with ``flip`` each of them after a half turn about the
    next axis (a box: ``n = 2``, the four half turns about x, y, z and the identity). Read-only."""
    return _symmetry_group(obj.symmetry_axis, obj.symmetry_order, obj.flip)


@lru_cache(maxsize=None)
def _symmetry_group(symmetry_axis: str, symmetry_order: int, flip: bool) -> np.ndarray:
    """:func:`symmetry_group` by its three inputs, built once: the features of every pair in
    every classified state need it (as do :func:`_axis_turns` and :func:`_reference_matrix`)."""
    k = AXES[symmetry_axis]
    axis = np.zeros(3)
    axis[k] = 1.0
    turns = [quat_to_matrix(quat_from_axis_angle(axis, 2 * np.pi * s / symmetry_order))
             for s in range(symmetry_order)]
    if flip:
        across = np.zeros(3)
        across[(k + 1) % 3] = 1.0
        half = quat_to_matrix(quat_from_axis_angle(across, np.pi))
        turns += [t @ half for t in turns]
    group = np.array(turns)
    group.setflags(write=False)
    return group


@lru_cache(maxsize=None)
def _axis_turns(k: int, n: int) -> tuple[np.ndarray, ...]:
    """The rotation matrices of the ``n``-fold turns about axis ``k`` (identity excluded)."""
    axis = np.zeros(3)
    axis[k] = 1.0
    turns = tuple(quat_to_matrix(quat_from_axis_angle(axis, 2 * np.pi * step / n)) for step in range(1, n))
    for t in turns:
        t.setflags(write=False)
    return turns


@lru_cache(maxsize=None)
def _reference_matrix(k: int) -> np.ndarray:
    """The transposed rotation by ``FOLD_REFERENCE`` about axis ``k`` (or, ``k = -1``, the flip
    reference :data:`FLIP_ROTATION_REFERENCE`)."""
    if k < 0:
        v = np.array(FLIP_ROTATION_REFERENCE)
        ref = quat_to_matrix(quat_from_axis_angle(v, np.linalg.norm(v)))
    else:
        axis = np.zeros(3)
        axis[k] = 1.0
        ref = quat_to_matrix(quat_from_axis_angle(axis, FOLD_REFERENCE)).T
    ref.setflags(write=False)
    return ref


def vertical_in_frame(quat: np.ndarray) -> np.ndarray:
    """``(..., 3)`` the world vertical seen in the frames of ``(..., 4)`` world orientations
    (the third row of each rotation matrix): what :func:`fold_primary` needs to keep "above"."""
    return quat_to_matrix(quat)[..., 2, :]


UP_REFERENCE = (0.2, 0.3, 0.93)
"""Direction (in a box's frame) its canonical frames' view of the world vertical is nearest to:
off every axis, so that of a box's equivalent frames one sees the vertical nearest it, with no
tie between frames that see it differently."""
SAME_VERTICAL = 0.3
"""Frames whose views of the world vertical differ by less than this (about 17 degrees) see it
alike: a box lying flat, and its half turn about the vertical, within noise."""


def _upright_frames(group: np.ndarray, up: np.ndarray | None, shape: tuple[int, ...]) -> np.ndarray:
    """``(..., m)`` which equivalent frames of a flip-symmetric primary are its *upright* ones:
    those that see the world vertical as the frame nearest :data:`UP_REFERENCE` sees it (a box
    lying flat: the frame with its z up and the half turn of it about z; a plank on end: those
    with its x up). They differ by turns about the vertical, a coset of the group, so a pose
    unfolded in any of them folds back to the same features. With no ``up`` (a caller that does
    not know the primary's orientation) every frame counts."""
    if up is None:
        return np.ones(shape + (len(group),), dtype=bool)
    seen = np.einsum("mji,...j->...mi", group, np.broadcast_to(up, shape + (3,)))  # g^T up per frame
    best = np.argmax(seen @ np.array(UP_REFERENCE), axis=-1)
    first = np.take_along_axis(seen, best[..., None, None], axis=-2)
    return np.linalg.norm(seen - first, axis=-1) < SAME_VERTICAL


def _flip_fold_primary(primary: LearnerObject, pos: np.ndarray, quat: np.ndarray, up: np.ndarray | None
                       ) -> tuple[np.ndarray, np.ndarray]:
    """The equivalent primary frame whose view of ``b`` is nearest a reference direction: at
    azimuth ``FOLD_REFERENCE`` about the axis (as without flips) and towards the axis' positive
    side (``b`` above a box rather than below the same box turned over).

    With ``up`` (the world vertical in the primary's frame) only the frames that keep the world's
    up are candidates (:func:`_upright_frames`): a plank lying on another and the other lying on
    it are then two relations, where the free choice among all four frames turns the lower
    plank over and folds "under" into "on". Only turns about the vertical are folded, which is
    what a box lying on a table may show."""
    k = AXES[primary.symmetry_axis]
    i, j = (k + 1) % 3, (k + 2) % 3
    ref = np.zeros(3)
    ref[i], ref[j], ref[k] = 0.8 * np.cos(FOLD_REFERENCE), 0.8 * np.sin(FOLD_REFERENCE), 0.6
    group = symmetry_group(primary)  # (m, 3, 3); the frame turned by g sees b at g^T pos
    cand = np.einsum("mji,...j->...mi", group, pos)
    score = np.where(_upright_frames(group, up, pos.shape[:-1]), cand @ ref, -np.inf)
    best = np.argmax(score, axis=-1)
    g = group[best]
    q_g = matrix_to_quat(np.swapaxes(g, -1, -2))
    return np.take_along_axis(cand, best[..., None, None], axis=-2)[..., 0, :], quat_multiply(q_g, quat)


def fold_primary(primary: LearnerObject, pos: np.ndarray, quat: np.ndarray, up: np.ndarray | None = None
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Turn relative poses about the primary's symmetry axis into a canonical sector.

    ``up``: the world vertical in the primary's frame (:func:`vertical_in_frame`), used by the
    flip fold of boxes; learning and classification always pass it."""
    if primary.symmetry_axis is None:
        return pos, quat
    if primary.flip and primary.symmetry_order:
        return _flip_fold_primary(primary, pos, quat, up)
    k = AXES[primary.symmetry_axis]
    i, j = (k + 1) % 3, (k + 2) % 3
    azimuth = np.arctan2(pos[..., j], pos[..., i])
    if primary.symmetry_order:
        sector = 2 * np.pi / primary.symmetry_order
        turn = -np.round((azimuth - FOLD_REFERENCE) / sector) * sector
    else:
        turn = np.where(np.hypot(pos[..., i], pos[..., j]) > 1e-9, -azimuth, 0.0)
    axis = np.zeros(3)
    axis[k] = 1.0
    q_turn = quat_from_axis_angle(np.broadcast_to(axis, turn.shape + (3,)), turn)
    r = quat_to_matrix(q_turn)
    return np.einsum("...ij,...j->...i", r, pos), quat_multiply(q_turn, quat)


def rotation_feature(secondary: LearnerObject, quat: np.ndarray) -> np.ndarray:
    """Seam-free rotation features of ``secondary`` with its symmetry folded out."""
    r = quat_to_matrix(quat)
    if secondary.symmetry_axis is None:
        return np.concatenate([r[..., :, 0], r[..., :, 1]], axis=-1)
    k = AXES[secondary.symmetry_axis]
    if not secondary.symmetry_order:
        return r[..., :, k].copy()
    n = secondary.symmetry_order
    if secondary.flip:
        ref = _reference_matrix(-1)
        cand = np.einsum("...ij,mjk->...mik", r, symmetry_group(secondary))
        best = np.argmax(np.einsum("ji,...mji->...m", ref, cand), axis=-1)
        pick = np.take_along_axis(cand, best[..., None, None, None], axis=-3)[..., 0, :, :]
        return np.concatenate([pick[..., :, 0], pick[..., :, 1]], axis=-1)
    ref = _reference_matrix(k)  # the representative nearest Rz(0.3)

    def closeness(m):
        return np.trace(ref @ m, axis1=-2, axis2=-1)

    best, best_trace = r, closeness(r)
    for turn in _axis_turns(k, n):
        rk = r @ turn
        tr = closeness(rk)
        better = tr > best_trace + 1e-12
        best = np.where(better[..., None, None], rk, best)
        best_trace = np.where(better, tr, best_trace)
    return np.concatenate([best[..., :, 0], best[..., :, 1]], axis=-1)


def pair_features(primary: LearnerObject, secondary: LearnerObject, pa, qa, pb, qb) -> np.ndarray:
    """``(..., 3 + feature rotation dims)`` features of ``b`` relative to ``a`` (vectorised)."""
    up = vertical_in_frame(np.asarray(qa, float)) if primary.flip else None
    return relative_features(primary, secondary, *relative_arrays(pa, qa, pb, qb), up)


def relative_features(primary: LearnerObject, secondary: LearnerObject, pos: np.ndarray, quat: np.ndarray,
                      up: np.ndarray | None = None) -> np.ndarray:
    """Features of relative poses already computed (``inv(T_a) * T_b`` positions and quaternions;
    ``up``: the world vertical in ``a``'s frames, see :func:`fold_primary`)."""
    pos, quat = fold_primary(primary, pos, quat, up)
    return np.concatenate([pos, rotation_feature(secondary, quat)], axis=-1)


def features_to_pose(secondary: LearnerObject, feats: np.ndarray, rng: np.random.Generator
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Relative poses (positions, xyzw quaternions) from features; free symmetric turns drawn at random.

    The inverse of :func:`pair_features` up to the folded symmetries, used by samplers.
    """
    feats = np.atleast_2d(np.asarray(feats, float))
    pos = feats[:, :3]
    if feats.shape[1] == 6:  # continuous symmetry: only the axis direction is known
        k = AXES[secondary.symmetry_axis]
        a = feats[:, 3:6] / np.linalg.norm(feats[:, 3:6], axis=1, keepdims=True)
        helper = np.where(np.abs(a[:, :1]) < 0.9, np.array([[1.0, 0, 0]]), np.array([[0, 1.0, 0]]))
        u = cross3(a, helper)
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        v = cross3(a, u)
        cols = [None, None, None]
        cols[k], cols[(k + 1) % 3], cols[(k + 2) % 3] = a, u, v
        r = np.stack(cols, axis=-1)
        spin = rng.uniform(-np.pi, np.pi, len(feats))
        axis = np.zeros((len(feats), 3))
        axis[:, k] = 1.0
        r = r @ quat_to_matrix(quat_from_axis_angle(axis, spin))
    else:
        r = column_rotations(feats[:, 3:9])
    return pos, matrix_to_quat(r)


def column_rotations(rot: np.ndarray) -> np.ndarray:
    """``(n, 3, 3)`` rotation matrices of ``(n, 6)`` rotation features (two matrix columns,
    made orthonormal again: a sampled feature is not exactly one)."""
    c0 = rot[:, 0:3] / np.linalg.norm(rot[:, 0:3], axis=1, keepdims=True)
    c1 = rot[:, 3:6] - np.sum(rot[:, 3:6] * c0, axis=1, keepdims=True) * c0
    c1 /= np.linalg.norm(c1, axis=1, keepdims=True)
    return np.stack([c0, c1, cross3(c0, c1)], axis=-1)


def unfold_primary(primary: LearnerObject, pos: np.ndarray, quat: np.ndarray, rng: np.random.Generator,
                   up: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Undo :func:`fold_primary` by a random symmetric turn (every turn is equally valid).

    ``up``: the world vertical in the frame of a flip-symmetric primary that stays where it is
    (the poses are then placements relative to it): the turn is one of those that keep the
    world's up, so "on the plank" stays on it. A primary that is itself placed needs none: each
    turn puts it in the same place."""
    if primary.symmetry_axis is None:
        return pos, quat
    n = len(pos)
    if primary.flip and primary.symmetry_order and up is not None:
        group = symmetry_group(primary)
        keep = _upright_frames(group, np.asarray(up, float), (n,))
        g = group[np.argmax(np.where(keep, rng.random(keep.shape), -1.0), axis=1)]
        return np.einsum("nij,nj->ni", g, pos), quat_multiply(matrix_to_quat(g), quat)
    if primary.flip and primary.symmetry_order:
        g = symmetry_group(primary)[rng.integers(0, 2 * primary.symmetry_order, n)]
        return np.einsum("nij,nj->ni", g, pos), quat_multiply(matrix_to_quat(g), quat)
    k = AXES[primary.symmetry_axis]
    if primary.symmetry_order:
        turn = 2 * np.pi / primary.symmetry_order * rng.integers(0, primary.symmetry_order, n)
    else:
        turn = rng.uniform(-np.pi, np.pi, n)
    axis = np.zeros((n, 3))
    axis[:, k] = 1.0
    q_turn = quat_from_axis_angle(axis, turn)
    return np.einsum("nij,nj->ni", quat_to_matrix(q_turn), pos), quat_multiply(q_turn, quat)


def rest_flags(pos: np.ndarray, quat: np.ndarray, cfg: RestConfig = RestConfig(),
               channel: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Rest flags and dwell starts of one pair along one demo.

    ``rest[t]``: the relative pose at ``t`` equals (within tolerance) the previous or the next
    step's. ``start[t]``: ``t`` is at rest and begins a dwell (it differs from step ``t - 1`` in
    pose or grasp channel), so one sample per dwell interval can be kept.
    """
    T = len(pos)
    same = np.zeros(max(T - 1, 0), dtype=bool)
    if T > 1:
        dp = np.linalg.norm(np.diff(pos, axis=0), axis=-1)
        da = quat_angle(quat[1:], quat[:-1])
        same = (dp <= cfg.position) & (da <= cfg.angle)
    rest = np.zeros(T, dtype=bool)
    rest[:-1] |= same
    rest[1:] |= same
    cont = same.copy()
    if channel is not None and T > 1:
        cont &= channel[1:] == channel[:-1]
    start = rest.copy()
    start[1:] &= ~cont
    return rest, start


def grasp_channel(primary_index: int, secondary_index: int, held: np.ndarray) -> np.ndarray:
    """Channel per step from the held matrix: 0 nothing, 1 this body, 2 another body."""
    h = held[:, primary_index]
    return np.where(h < 0, 0, np.where(h == secondary_index, 1, 2)).astype(np.int8)


def pair_is_learnable(a: LearnerObject, b: LearnerObject) -> bool:
    """Pairs of two bodies that can never move relative to each other carry no relation."""
    return not (a.role == STATIC and b.role == STATIC)


def is_gripper(o: LearnerObject, grippers: tuple[str, ...]) -> bool:
    return o.role == ROBOT and o.name in grippers
