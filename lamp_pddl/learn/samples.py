"""Stage 1: demonstrations -> relative-pose samples per ordered type pair.

Everything the later stages need is computed here in one pass over the demos, vectorised over
the steps of each demo: for every learnable ordered object pair, the folded features
(:mod:`~lamp_pddl.learn.relposes`), the grasp channel and the rest flag. Only the *rest*
samples of successful demos are kept, one per dwell interval (a pose held for 300 steps is one
observation, not 300), so memory grows with the number of distinct placements, not with steps.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lamp_pddl.learn.objects import STATIC, LearnerObject, held_matrix, trajectory_poses, type_order
from lamp_pddl.learn.relposes import (RestConfig, grasp_channel, is_gripper, pair_is_learnable, relative_features,
                                      rest_flags, vertical_in_frame)
from lamp_pddl.geometry import relative_arrays

TypePair = tuple[str, str]


@dataclass(frozen=True)
class PairTable:
    """The object pairs of one ordered type pair, as indices into the learner objects."""

    types: TypePair
    pairs: tuple[tuple[int, int], ...]
    has_channel: bool


def pair_tables(objects: tuple[LearnerObject, ...], grippers: tuple[str, ...]) -> tuple[PairTable, ...]:
    """Every ordered type pair present, primary first by :func:`type_order`, with its object pairs."""
    order = type_order(objects)
    rank = {t: i for i, t in enumerate(order)}
    tables: dict[TypePair, list[tuple[int, int]]] = {}
    for i, a in enumerate(objects):
        for j, b in enumerate(objects):
            if i == j or rank[a.type] > rank[b.type] or not pair_is_learnable(a, b):
                continue
            tables.setdefault((a.type, b.type), []).append((i, j))
    out = []
    for types in sorted(tables, key=lambda tp: (rank[tp[0]], rank[tp[1]])):
        ps = tuple(sorted(tables[types]))
        out.append(PairTable(types, ps, all(is_gripper(objects[i], grippers) for i, _ in ps)))
    return tuple(out)


@dataclass
class PairSamples:
    """Rest samples of one type pair: feature rows, the demo each came from, and the channel."""

    types: TypePair
    features: list[np.ndarray] = field(default_factory=list)
    demos: list[np.ndarray] = field(default_factory=list)
    channels: list[np.ndarray] = field(default_factory=list)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if not self.features:
            return np.zeros((0, 0)), np.zeros(0, np.int64), np.zeros(0, np.int8)
        return (np.concatenate(self.features), np.concatenate(self.demos), np.concatenate(self.channels))


def _box_distances(objs: list[LearnerObject], poses: np.ndarray, points: np.ndarray) -> np.ndarray:
    """``(T, P, N)`` distances from ``points`` ``(T, N, 3)`` to the oriented bounding box of each
    of ``objs`` at ``poses`` ``(T, P, 7)``, all at once (five tables and a counter: one pass)."""
    from lamp_pddl.geometry import quat_conjugate, quat_rotate

    local = quat_rotate(quat_conjugate(poses[:, :, None, 3:]), points[:, None, :, :] - poses[:, :, None, :3])
    half = np.array([o.half_extents for o in objs], float)
    excess = np.maximum(np.abs(local) - half[None, :, None, :], 0.0)
    return np.linalg.norm(excess, axis=-1)


def reference_group(o: LearnerObject) -> tuple:
    """The fixed bodies that compete to be a body's reference (:func:`nearest_static_mask`):
    the markers of one type among themselves, every other piece of scenery together."""
    return ("marker", o.type) if o.marker else ("scenery",)


def nearest_static_mask(objects: tuple[LearnerObject, ...], table: PairTable, poses: np.ndarray) -> np.ndarray:
    """``(steps, pairs)``: False where the static side is not the body's nearest static reference.

    A can on one of five identical tables is far from the other four at offsets that recur in
    every demo (tables never move); a can in the box also floats above the table. Without this
    rule those would become relations ("two metres west of a table", "on the table" while in the
    box). So a body relates only to the piece of fixed scenery whose bounding box is nearest to
    its centre (inside counts as 0; ties go to the smaller piece), and only to the nearest marker
    of each marker type.
    """
    mask = np.ones((poses.shape[0], len(table.pairs)), dtype=bool)
    for side in (0, 1):
        first = objects[table.pairs[0][side]]
        if first.role != STATIC:
            continue
        peers = [k for k, o in enumerate(objects) if o.role == STATIC and reference_group(o) == reference_group(first)]
        if len(peers) < 2:
            continue
        size = np.array([np.prod(np.asarray(objects[k].half_extents) + 1e-9) for k in peers])
        others = sorted({pair[1 - side] for pair in table.pairs})  # the nearest peer of each, at once
        pts = poses[:, others, :3]  # (T, O, 3)
        if first.marker:
            d = np.linalg.norm(poses[:, peers, None, :3] - pts[:, None, :, :], axis=-1)
        else:
            d = _box_distances([objects[q] for q in peers], poses[:, peers], pts)
        d = d + 1e-9 * size[None, :, None] / size.max()  # (T, P, O); ties: the smaller piece wins
        nearest = np.asarray(peers)[np.argmin(d, axis=1)]  # (T, O)
        column = {o: c for c, o in enumerate(others)}
        for k, pair in enumerate(table.pairs):
            mask[:, k] &= nearest[:, column[pair[1 - side]]] == pair[side]
    return mask


def relative_poses(table: PairTable, poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(steps, pairs, 3)`` positions and ``(steps, pairs, 4)`` quaternions of each pair's secondary."""
    ia = np.array([i for i, _ in table.pairs])
    ib = np.array([j for _, j in table.pairs])
    return relative_arrays(poses[:, ia, :3], poses[:, ia, 3:], poses[:, ib, :3], poses[:, ib, 3:])


def demo_pair_features(objects, table: PairTable, poses: np.ndarray, held: np.ndarray,
                       relative: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(steps, pairs, d)`` features and ``(steps, pairs)`` channels of one demo for one table."""
    a, b = objects[table.pairs[0][0]], objects[table.pairs[0][1]]
    up = vertical_in_frame(poses[:, [i for i, _ in table.pairs], 3:]) if a.flip else None
    feats = relative_features(a, b, *(relative if relative is not None else relative_poses(table, poses)), up)
    if table.has_channel:
        ch = np.stack([grasp_channel(i, j, held) for i, j in table.pairs], axis=1)
    else:
        ch = np.full(feats.shape[:2], -1, np.int8)
    return feats, ch


def collect(objects: tuple[LearnerObject, ...], tables: tuple[PairTable, ...], scene, demos,
            rest: RestConfig = RestConfig()) -> dict[TypePair, PairSamples]:
    """Rest samples per type pair over ``demos`` (an iterable of ``(demo_number, Trajectory)``)."""
    out = {t.types: PairSamples(t.types) for t in tables}
    for number, traj in demos:
        poses = trajectory_poses(objects, scene, traj)
        held = held_matrix(objects, traj)
        for table in tables:
            rel_pos, rel_quat = relative_poses(table, poses)
            feats, ch = demo_pair_features(objects, table, poses, held, (rel_pos, rel_quat))
            valid = nearest_static_mask(objects, table, poses)
            for k in range(len(table.pairs)):
                chk = ch[:, k]
                _, start = rest_flags(rel_pos[:, k], rel_quat[:, k], rest, chk)
                start &= valid[:, k]
                if not start.any():
                    continue
                s = out[table.types]
                s.features.append(feats[start, k].astype(np.float64))
                s.demos.append(np.full(int(start.sum()), number, np.int64))
                s.channels.append(chk[start])
    return out
