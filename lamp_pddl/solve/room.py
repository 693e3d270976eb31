"""Room: placements ranked by how many more bodies of their type still fit (the paper's free volume).

A box filled from its centre has room for fewer cans than one filled from its sides, and the
learned region says only "inside the box". So the candidates of a placement are ranked by the
region's own samples left clear after it (:func:`room_counts`), and candidates that would put a
body into another of its type are left out before any IK (:meth:`RoomRanking._overlapping`), as
are hand poses whose tool point lies inside a body (:meth:`RoomRanking._tool_inside`).

Mixed into :class:`~lamp_pddl.solve.targets.TargetSampler` (uses ``view`` and
``_sample_relative``).
"""
from __future__ import annotations

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.shapes import Box, Cylinder, Tray


TOOL_DEPTH = 0.002
"""How deep (m) a tool point must lie inside a body for :meth:`RoomRanking._tool_inside` to
rule its pose out: a hand touching a surface is the collision checker's to judge."""


class RoomRanking:
    def _overlapping(self, b: str, poses: list[Pose], world: dict[str, Pose]) -> np.ndarray:
        """Per world pose of ``b``: would it overlap a body of its own type (centres closer than
        its size)? One numpy pass over all poses and bodies (skips hopeless IK)."""
        ob = self.view.objects[self.view.index(b)]
        others = [world[o.name].position for o in self.view.objects
                  if o.type == ob.type and o.name != b and o.name in world]
        if not poses or not others:
            return np.zeros(len(poses), dtype=bool)
        d = np.array([p.position for p in poses])[:, None, :] - np.array(others)[None, :, :]
        close = (np.hypot(d[..., 0], d[..., 1]) < 2 * ob.radius - 1e-3) & (np.abs(d[..., 2]) < 2 * ob.half_extents[2])
        return close.any(axis=1)

    def _tool_inside(self, poses: list[Pose], world: dict[str, Pose], skip: tuple[str, ...]) -> np.ndarray:
        """Per gripper pose: does its tool point lie more than :data:`TOOL_DEPTH` inside a body
        (fixed or movable; a box, cylinder or tray) other than ``skip``? The tool point is on the
        hand (between the fingertips, or at the palm), so such a pose has the hand in that body
        whatever IK finds.

        Why: a grasp region sampled about a block lying flat comes in each of the block's
        equivalent turns, and half of them put the hand under the block, inside the table
        (learned Jenga, ``arch_3``: the 32 turns nearest the wrist's were all there, so every
        whole-body reach tried only those and failed IK). One numpy pass per body."""
        if not poses:
            return np.zeros(0, dtype=bool)
        pts = np.array([p.position for p in poses], dtype=float)
        bodies = [(f.name, f.spec.shape, f.pose) for f in self.view.scene.fixed]
        bodies += [(m.name, m.shape, world[m.name]) for m in self.view.scene.movable if m.name in world]
        inside = np.zeros(len(poses), dtype=bool)
        for name, shape, pose in bodies:
            # a mesh answers for its bounding box, not its surface (a shelf's or bowl's hollow)
            if name not in skip and isinstance(shape, (Box, Cylinder, Tray)):
                inside |= shape.contains(pose.inverse().transform_points(pts), -TOOL_DEPTH)
        return inside

    def _rank_by_room(self, a: str, b: str, region, rels: list[Pose], world: dict[str, Pose]) -> list[Pose]:
        """Placements of ``b`` relative to ``a``, most room left for further ``b``-type bodies first.

        Room = how many more bodies fit after the placement: the region's own samples (probes)
        farther than two radii from every body already there and from the candidate, packed
        greedily from the region's rim inwards. Ties go to candidates nearer the rim.
        """
        ob = self.view.objects[self.view.index(b)]
        ta_inv = world[a].inverse()
        occupied = np.array([(ta_inv @ world[o.name]).position for o in self.view.objects
                             if o.type == ob.type and o.name != b and o.name in world]).reshape(-1, 3)
        probes = np.array([r.position for r in self._sample_relative(a, b, region, 192, frame=world[a])])
        centre = probes.mean(axis=0)
        probes = probes[np.argsort(-np.linalg.norm(probes[:, :2] - centre[:2], axis=1))]
        cands = np.array([r.position for r in rels]).reshape(-1, 3)
        counts = room_counts(probes, occupied, cands, 2.0 * ob.radius, 2.0 * ob.half_extents[2])
        scores = [(n, float(np.linalg.norm(c[:2] - centre[:2]))) for n, c in zip(counts, cands)]
        order = sorted(range(len(rels)), key=lambda i: (-scores[i][0], -scores[i][1], i))
        return [rels[i] for i in order]


def room_counts(probes: np.ndarray, occupied: np.ndarray, candidates: np.ndarray, clear: float,
                tall: float) -> list[int]:
    """Per candidate position, how many more bodies fit among ``probes`` (in their order, each
    kept when it overlaps neither the candidate, an ``occupied`` position nor a probe kept
    before it). Two positions overlap when closer than ``clear`` in the plane and ``tall`` in
    height. Greedy packing on bitsets: a candidate costs one step per body placed, not one
    numpy pass per probe (0.3 s per Cafe placement's 256 candidates before)."""
    def apart(p, q):  # (len(p), len(q)): True where p[i] and q[j] do not overlap
        return (np.linalg.norm(p[:, None, :2] - q[None, :, :2], axis=-1) >= clear) | (
            np.abs(p[:, None, 2] - q[None, :, 2]) >= tall)

    def masks(rows):  # each boolean row as an int, bit i for column i
        return [int.from_bytes(r.tobytes(), "little") for r in np.packbits(rows, axis=1, bitorder="little")]

    probes, occupied, candidates = (np.asarray(x, float).reshape(-1, 3) for x in (probes, occupied, candidates))
    base_free = apart(probes, occupied).all(axis=1)
    clear_of = masks(apart(probes, probes))  # probe i clears its own bit too: it overlaps itself
    out = []
    for free in masks(apart(candidates, probes) & base_free[None, :]):
        count = 0
        while free:
            count += 1
            free &= clear_of[(free & -free).bit_length() - 1]
        out.append(count)
    return out
