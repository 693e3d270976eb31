"""Stage 3: regions -> invented relations, and the classifiers that evaluate them on any state.

For each ordered type pair ``(t1, t2)`` with regions ``1..K`` (LAMP Sec. 3.2):

* ``t1_t2_k(x, y)``: ``y``'s pose relative to ``x`` (and, for gripper pairs, the grasp channel)
  is in region ``k``. A pair is in at most one region (the best-scoring member), so the pair's
  relations are mutually exclusive;
* ``t1_t2_0(x, y)``: in none of the pair's regions;
* ``free_t1_t2_k(x)``: region ``k`` of ``x`` has room for another ``t2``: some stored sample of
  the region is at least two radii from every ``t2`` already in it (the paper's free-volume
  relation: a gripper's holding region holds one can). Only for regions of robot parts and
  movable objects: the capacity of a table or a box is not something one-object demonstrations
  can reveal (every demo leaves it with room), so it is left to refinement's collision checks.
* ``holding_t1_t2(x, y)``: gripper ``x`` holds ``y`` (the grasp channel the demos record),
  for gripper pairs. The regions of a gripper pair split one grasp into several relations when
  the demonstrator grasps in several ways (a plank lying or standing, held nearer either end);
  "the plank is held" is then true in every pre-state of a placement although no single grasp
  relation is, and without this relation the intersected preconditions of "put the plank at
  its goal" require no grasp at all (a plan would move a plank nobody holds).
* ``empty_t(x)``: gripper ``x`` (of type ``t``) holds nothing, from the same channel. A grasp
  the regions do not cover (Keva's leg held on end) leaves every ``free_gripper_*`` region
  free, so without this relation a plan grasps a second plank with the first still in hand,
  and refinement can only reject it. Every demonstrated grasp starts from an empty hand, so
  grasps require it and the learner needs no notion of "one object at a time".

:class:`Vocabulary` labels whole trajectories at once: ``labels[t, p]`` is the region index
(0 = none) of object pair ``p`` of each pair table at step ``t``.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from lamp_pddl.geometry import relative_arrays
from lamp_pddl.learn.objects import STATIC, LearnerObject
from lamp_pddl.learn.relposes import fold_primary, grasp_channel, vertical_in_frame
from lamp_pddl.learn.regions import Region
from lamp_pddl.learn.samples import PairTable, demo_pair_features, nearest_static_mask, reference_group

Atom = tuple[str, tuple[str, ...]]


def score_groups(regions) -> tuple[tuple[object, tuple[int, ...]], ...]:
    """Which regions :func:`region_scores` scores together: ``(score_many or None, indices)``,
    one group per class with a ``score_many`` and grasp channel, every other region alone."""
    groups: dict[tuple, list[int]] = {}
    for k, r in enumerate(regions):
        many = getattr(type(r), "score_many", None)
        groups.setdefault((many, r.channel) if many is not None else (None, k), []).append(k)
    return tuple((many, tuple(ks)) for (many, _), ks in groups.items())


def region_scores(regions, feats: np.ndarray, channels: np.ndarray, groups=None) -> np.ndarray:
    """``(rows, regions)`` score of each feature row in each region (member iff >= 0), ``-inf``
    where the row's grasp channel is not the region's. Regions whose class scores several at
    once (``score_many``: the hand-written boxes, 42 slots in one Jenga table) are scored
    together, the others one by one (``groups``: :func:`score_groups` of ``regions``, if known)."""
    out = np.full((len(feats), len(regions)), -np.inf)
    for many, ks in (score_groups(regions) if groups is None else groups):
        rows = channels == regions[ks[0]].channel
        if not rows.any():
            continue
        sub = feats if rows.all() else feats[rows]
        if many is None:
            out[rows, ks[0]] = regions[ks[0]].score(sub)
        else:
            out[np.ix_(np.flatnonzero(rows), list(ks))] = many([regions[k] for k in ks], sub)
    return out


def relation_name(types: tuple[str, str], k: int) -> str:
    return f"{types[0]}_{types[1]}_{k}"


def free_name(types: tuple[str, str], k: int) -> str:
    return f"free_{types[0]}_{types[1]}_{k}"


def holding_name(types: tuple[str, str]) -> str:
    return f"holding_{types[0]}_{types[1]}"


def empty_name(gripper_type: str) -> str:
    return f"empty_{gripper_type}"


@dataclass(frozen=True, eq=False)
class PairVocabulary:
    table: PairTable
    regions: tuple[Region, ...]

    @cached_property
    def groups(self) -> tuple[tuple[object, tuple[int, ...]], ...]:
        """:func:`score_groups` of the regions, once (classification runs per candidate state)."""
        return score_groups(self.regions)

    @cached_property
    def by_primary(self) -> tuple[tuple[int, list[int], list[int]], ...]:
        """Per primary body (in index order): its pair columns and their secondaries."""
        out = []
        for a in sorted({i for i, _ in self.table.pairs}):
            cols = [c for c, (i, _) in enumerate(self.table.pairs) if i == a]
            out.append((a, cols, [self.table.pairs[c][1] for c in cols]))
        return tuple(out)


class Vocabulary:
    """The invented relations of a model, evaluated on learner objects."""

    def __init__(self, objects: tuple[LearnerObject, ...], pairs: tuple[PairVocabulary, ...],
                 holding: frozenset[tuple[str, str]] = frozenset(), empty: frozenset[str] = frozenset(),
                 free: frozenset[tuple[str, str]] | None = None):
        self.objects = objects
        self.free_types = free
        """Type pairs with ``free_`` relations (a model's ``free_pairs``); None: those whose primary
        is not static, the learner's rule (see the module doc)."""
        self.pairs = tuple(p for p in pairs if p.regions)
        self.holding = tuple(p for p in self.pairs if p.table.has_channel and p.table.types in holding)
        """Gripper pairs with a ``holding_t1_t2`` relation."""
        self.empty_types = tuple(sorted(empty))
        self.empty_grippers = tuple(sorted({i for pv in self.pairs if pv.table.has_channel
                                            for i, _ in pv.table.pairs if objects[i].type in empty}))
        """Indices of the grippers with an ``empty_t`` relation."""
        self.index = {o.name: i for i, o in enumerate(objects)}
        self._layout = None  # built by _columns on the first decode
        self._rows: list[dict] | None = None  # per table: input row -> code (remember_rows)
        self._rows_size = 0
        self._deps: dict[int, list[int]] = {}

    # ------------------------------------------------------------------ names
    def predicates(self) -> list[tuple[str, tuple[str, ...]]]:
        """(name, argument types) of every relation, in a fixed order."""
        out = []
        for pv in self.pairs:
            t = pv.table.types
            out += [(relation_name(t, k), t) for k in range(len(pv.regions) + 1)]
        for pv in self.pairs:
            if self._has_free(pv):
                t = pv.table.types
                out += [(free_name(t, k), (t[0],)) for k in range(1, len(pv.regions) + 1)]
        out += [(holding_name(pv.table.types), pv.table.types) for pv in self.holding]
        out += [(empty_name(t), (t,)) for t in self.empty_types]
        return out

    def exclusions(self) -> dict[str, tuple[int, tuple[tuple[str, str, int], ...]]]:
        """Per region relation with a fixed body on one side: the position of the other body (the
        *mover*) in it, and the relations it rules out for the mover, as ``(relation, its none
        relation, the mover's position in that relation)``.

        Why: :meth:`labels` relates a mover to its nearest piece of scenery only (and to the
        nearest marker of each marker type; :func:`nearest_static_mask`), so "can5 on table4"
        implies "can5 in no region of the counter or of another table" in every state this
        vocabulary abstracts. A learned action names only the bodies the demos saw change:
        placing a can on a table names no counter, so without this the model keeps believing
        the can is on the counter it was fetched from, and plans fetch it there again. The
        learner turns these into :class:`~lamp_pddl.pddl.structs.Reset` effects.
        """
        # (pair vocabulary, the mover's position, (reference group, mover type)) of every pair
        # with exactly one fixed side
        fixed = []
        for pv in self.pairs:
            sides = [s for s in (0, 1) if self.objects[pv.table.pairs[0][s]].role == STATIC]
            if len(sides) == 1:
                f, m = (self.objects[pv.table.pairs[0][s]] for s in (sides[0], 1 - sides[0]))
                fixed.append((pv, 1 - sides[0], (reference_group(f), m.type)))
        out: dict[str, tuple[int, tuple[tuple[str, str, int], ...]]] = {}
        for pv, mover, group in fixed:
            ruled = sorted((relation_name(o.table.types, k), relation_name(o.table.types, 0), pos)
                           for o, pos, g in fixed if g == group for k in range(1, len(o.regions) + 1))
            for k in range(1, len(pv.regions) + 1):
                out[relation_name(pv.table.types, k)] = (mover, tuple(ruled))
        return out

    def _has_free(self, pv: PairVocabulary) -> bool:
        if self.free_types is not None:
            return pv.table.types in self.free_types
        return self.objects[pv.table.pairs[0][0]].role != STATIC

    def none_predicates(self) -> set[str]:
        return {relation_name(pv.table.types, 0) for pv in self.pairs}

    # ------------------------------------------------------------------ classification
    def labels(self, poses: np.ndarray, held: np.ndarray) -> list[np.ndarray]:
        """Per pair table, ``(steps, pairs)`` region labels (0 = none) for poses ``(T, n, 7)``."""
        return [self._table_labels(pv, poses, held) for pv in self.pairs]

    def _table_labels(self, pv: PairVocabulary, poses: np.ndarray, held: np.ndarray) -> np.ndarray:
        feats, ch = demo_pair_features(self.objects, pv.table, poses, held)
        sc = region_scores(pv.regions, feats.reshape(-1, feats.shape[-1]), ch.reshape(-1), pv.groups)
        member = sc >= 0
        # the best-scoring member region (the first of equals), 0 where the pair is in none
        lab = np.where(member.any(axis=1), np.argmax(np.where(member, sc, -np.inf), axis=1) + 1, 0)
        lab = lab.astype(np.int16).reshape(ch.shape)
        lab[~nearest_static_mask(self.objects, pv.table, poses)] = 0
        return lab

    def free(self, poses: np.ndarray, labels: list[np.ndarray]) -> list[np.ndarray]:
        """Per pair table, ``(steps, primaries, K)`` booleans: region k of a primary has room."""
        return [self._table_free(pv, poses, lab) for pv, lab in zip(self.pairs, labels)]

    def _table_free(self, pv: PairVocabulary, poses: np.ndarray, lab: np.ndarray) -> np.ndarray:
        T = poses.shape[0]
        if not self._has_free(pv):
            return np.ones((T, 0, 0), dtype=bool)
        res = np.ones((T, len(pv.by_primary), len(pv.regions)), dtype=bool)
        for pi, (a, cols, bs) in enumerate(pv.by_primary):
            mine = lab[:, cols]
            occupied = np.unique(mine[mine > 0]).tolist()  # of the 42 Jenga slots, a few
            if not occupied:
                continue
            rel, q = relative_arrays(poses[:, [a], :3], poses[:, [a], 3:], poses[:, bs, :3], poses[:, bs, 3:])
            up = vertical_in_frame(poses[:, [a], 3:]) if self.objects[a].flip else None
            rel, _ = fold_primary(self.objects[a], rel, q, up)
            clear = np.array([2.0 * self.objects[b].radius for b in bs])
            for k in occupied:
                r = pv.regions[k - 1]
                inside = mine == k  # (T, nb)
                rows = np.flatnonzero(inside.any(axis=1))
                d = np.linalg.norm(r.samples[None, :, None, :3] - rel[rows, None, :, :], axis=-1)
                blocked = (d < clear[None, None, :]) & inside[rows, None, :]
                res[rows, pi, k - 1] = ~np.all(blocked.any(axis=2), axis=1)
        return res

    def holds(self, held: np.ndarray) -> list[np.ndarray]:
        """Per holding pair table, ``(steps, pairs)`` booleans: the gripper holds the secondary."""
        return [np.stack([grasp_channel(i, j, held) == 1 for i, j in pv.table.pairs], axis=1) for pv in self.holding]

    def codes(self, poses: np.ndarray, held: np.ndarray) -> np.ndarray:
        """``(steps, columns)`` integer code of the abstract state: labels, free, holding and empty flags."""
        parts = [self._table_code(t, poses, held) for t in range(len(self.pairs))]
        cols = [lab for lab, _ in parts] + [free for _, free in parts]
        cols += [h.astype(np.int16) for h in self.holds(held)]
        if self.empty_grippers:
            cols.append((held[:, list(self.empty_grippers)] < 0).astype(np.int16))
        return np.concatenate(cols, axis=1) if cols else np.zeros((poses.shape[0], 0), np.int16)

    def remember_rows(self, size: int = 4096) -> None:
        """Keep each pair table's code per distinct input (the poses and grasps of the bodies it
        depends on), up to ``size`` per table, for a caller that classifies many states of one
        scene. A refiner's candidate states differ from each other in the moved bodies only:
        about half of a Cafe or Jenga solve's table rows repeat one seen before, and the tables
        cost about 0.2-3 ms each per call, almost whatever the number of rows. The codes are the
        same with or without it."""
        self._rows = [{} for _ in self.pairs]
        self._rows_size = size

    def _table_code(self, t: int, poses: np.ndarray, held: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Table ``t``'s label and free columns, ``(T, pairs)`` and ``(T, primaries * K)`` int16."""
        if self._rows is None:
            return self._compute_table_code(self.pairs[t], poses, held)
        deps = self._depends(t)
        sub_p, sub_h = np.ascontiguousarray(poses[:, deps]), np.ascontiguousarray(held[:, deps])
        keys = [sub_p[i].tobytes() + sub_h[i].tobytes() for i in range(len(sub_p))]
        memo = self._rows[t]
        rows = [memo.get(key) for key in keys]
        missing = [i for i, row in enumerate(rows) if row is None]
        if missing:
            lab, free = self._compute_table_code(self.pairs[t], poses[missing], held[missing])
            if len(memo) + len(missing) > self._rows_size:
                memo.clear()
            for r, i in enumerate(missing):
                rows[i] = memo[keys[i]] = (lab[r], free[r])
        return np.stack([r[0] for r in rows]), np.stack([r[1] for r in rows])

    def _compute_table_code(self, pv: PairVocabulary, poses: np.ndarray, held: np.ndarray
                            ) -> tuple[np.ndarray, np.ndarray]:
        lab = self._table_labels(pv, poses, held)
        free = self._table_free(pv, poses, lab)
        return lab, free.reshape(free.shape[0], -1).astype(np.int16)

    def _depends(self, t: int) -> list[int]:
        """The bodies table ``t``'s code depends on: its pairs' bodies, and every static body
        (each may be the nearest reference, :func:`nearest_static_mask`)."""
        if t not in self._deps:
            pv = self.pairs[t]
            self._deps[t] = sorted({i for pair in pv.table.pairs for i in pair}
                                   | {k for k, o in enumerate(self.objects) if o.role == STATIC})
        return self._deps[t]

    def decode(self, code: np.ndarray) -> frozenset[Atom]:
        """The set of ground atoms a code row stands for."""
        relations, flags = self._columns()
        values = np.asarray(code).tolist()
        if len(values) != len(relations) + len(flags):
            raise ValueError(f"a code row of this vocabulary has {len(relations) + len(flags)} columns, "
                             f"not {len(values)}: it was made by another vocabulary")
        atoms = {(names[v], args) for (names, args), v in zip(relations, values)}
        atoms.update(flags[c] for c in np.flatnonzero(np.asarray(code)[len(relations):]).tolist())
        return frozenset(atoms)

    def _columns(self) -> tuple[list[tuple[tuple[str, ...], tuple[str, str]]], list[Atom]]:
        """The code's layout (:meth:`codes`), built once: per region-label column the relation
        name of each label and the pair's bodies; per flag column (free, holding, empty) its
        atom. Decoding is then a lookup per column: a 16-can Cafe state has 600 columns, and
        naming each atom afresh was a tenth of a solve."""
        if self._layout is None:
            names = [o.name for o in self.objects]
            relations = [(tuple(relation_name(pv.table.types, k) for k in range(len(pv.regions) + 1)),
                          (names[i], names[j])) for pv in self.pairs for i, j in pv.table.pairs]
            flags = [(free_name(pv.table.types, k), (names[a],)) for pv in self.pairs if self._has_free(pv)
                     for a in sorted({i for i, _ in pv.table.pairs}) for k in range(1, len(pv.regions) + 1)]
            flags += [(holding_name(pv.table.types), (names[i], names[j])) for pv in self.holding
                      for i, j in pv.table.pairs]
            flags += [(empty_name(self.objects[i].type), (names[i],)) for i in self.empty_grippers]
            self._layout = (relations, flags)
        return self._layout

    def abstract(self, poses: np.ndarray, held: np.ndarray) -> tuple[np.ndarray, list[frozenset[Atom]]]:
        """Steps where the abstract state changes (the first step included) and those states."""
        code = self.codes(poses, held)
        change = np.ones(len(code), dtype=bool)
        change[1:] = np.any(code[1:] != code[:-1], axis=1)
        steps = np.flatnonzero(change)
        return steps, [self.decode(code[t]) for t in steps]

    def state(self, poses: np.ndarray, held: np.ndarray) -> frozenset[Atom]:
        """The abstract state of one world state (``poses`` ``(n, 7)``, ``held`` ``(n,)``)."""
        return self.decode(self.codes(poses[None], held[None])[0])
