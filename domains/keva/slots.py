"""Slots of the Keva expert model: where the planks of the test structures stand relative to
the goal marker, which slots lie on which, and which would be in the hand's way.

Derived from :mod:`structures` by :func:`model_slots`; :mod:`expert_model` writes the model's
files from it (see its docstring for why a slot model).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lamp_pddl.geometry import Pose, matrix_to_quat

from lamp_pddl.domains.keva import structures as st

HALF = np.array([st.L, st.W, st.T]) / 2
"""Half extents of a plank along its local x (length), y (width) and z (thickness)."""
SYMMETRIES = np.array([np.eye(3), np.diag([1.0, -1.0, -1.0]), np.diag([-1.0, 1.0, -1.0]), np.diag([-1.0, -1.0, 1.0])])
"""A plank equals itself after a half turn about any of its axes."""
GAP = (0.0002, 0.0008)
"""Placements leave this gap to the support (the validator accepts up to 4 mm)."""
LEVEL_RISE = 0.0008
"""Each level of a structure is sampled this much higher than the one it stands on: a plank is
put relative to the marker, not to the planks under it (see the Jenga model's LAYER_RISE)."""


def kind(pose: Pose) -> str:
    """Which local axis of the plank points up: ``flat`` (z), ``end`` (x) or ``edge`` (y)."""
    return ("end", "edge", "flat")[int(np.argmax(np.abs(pose.rotation()[2])))]


MODELLED = tuple(sorted(st.TEST_STRUCTURES))
"""The test structures the model knows, by name: all of them."""


@dataclass(frozen=True, order=True)
class Slot:
    """A plank pose relative to the marker: position (m, 0.1 mm grid) and the plank's rotation
    in the marker frame (the representative of its four symmetric ones with the greatest
    entries, rounded). It is all a relation can see: "at the marker" is one slot whether the
    marker stands on end (a pi's first leg) or lies flat (a flat tower's first plank)."""

    position: tuple[float, float, float]
    rotation: tuple[float, ...]

    def quaternion(self) -> np.ndarray:
        return matrix_to_quat(np.array(self.rotation).reshape(3, 3))


@dataclass(frozen=True, order=True)
class Way:
    """How a structure has a plank at a slot: ``flat``, on ``end`` or on ``edge`` (:func:`kind`),
    and the world vertical in the marker frame (the marker stands as the structure's first plank
    does)."""

    kind: str
    up: tuple[float, float, float]


def _rounded(values, digits: int) -> tuple[float, ...]:
    return tuple(round(float(v), digits) + 0.0 for v in np.ravel(values))


def _slot(first: Pose, pose: Pose) -> tuple[Slot, Way]:
    rel = first.inverse() @ pose
    rot = rel.rotation()
    best = max((_rounded(rot @ g, 3) for g in SYMMETRIES))
    up = first.rotation().T @ np.array([0.0, 0.0, 1.0])
    return Slot(_rounded(rel.position, 4), best), Way(kind(pose), _rounded(up, 3))


def structure_slots(name: str) -> list[Slot]:
    """The slots of one structure, in its building order."""
    build, _ = st.TEST_STRUCTURES[name]
    poses = build(Pose())
    return [_slot(poses[0], p)[0] for p in poses]


def z_range(pose: Pose, half: np.ndarray = HALF) -> tuple[float, float]:
    """The heights of the plank's bottom and top at ``pose`` (its box, of half extents ``half``, spans them)."""
    reach = float(np.abs(pose.rotation()[2]) @ half)
    return pose.position[2] - reach, pose.position[2] + reach


def _footprint(pose: Pose, half: np.ndarray = HALF) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The plank's footprint on the table: centre, unit axes (2, 2) and half extents (2,)."""
    r = pose.rotation()
    flat_axes = [a for a in range(3) if abs(r[2, a]) < 0.5]
    axes = r[:2, flat_axes].T
    return np.asarray(pose.position[:2]), axes / np.linalg.norm(axes, axis=1, keepdims=True), half[flat_axes]


def footprints_overlap(a: Pose, b: Pose, margin: float = 0.001, half: np.ndarray = HALF) -> bool:
    """Do two footprints overlap by more than ``margin`` along every separating axis (SAT)? (A
    negative margin: do they come within ``-margin`` of each other along every axis?)"""
    (ca, ua, ha), (cb, ub, hb) = _footprint(a, half), _footprint(b, half)
    for axis in np.concatenate([ua, ub]):
        ra, rb = np.abs(ua @ axis) @ ha, np.abs(ub @ axis) @ hb
        if ra + rb - abs(float((cb - ca) @ axis)) <= margin:
            return False
    return True


def in_hand_room(other: Pose, pose: Pose) -> bool:
    """Would ``other`` be in the way of the hand putting a plank at ``pose``: its top more than
    HIGHER above ``pose``'s, its footprint within HAND_ROOM of ``pose``'s? (The hand is 0.2 m
    across its fingers and holds a plank 1.7 cm above its top: a leg already standing on the
    first of two cross planks is in the way of the hand laying the second.)"""
    return z_range(other)[1] > z_range(pose)[1] + HIGHER and footprints_overlap(other, pose, margin=-HAND_ROOM)


HAND_ROOM = 0.1
"""How near (m, footprint to footprint) a higher plank is in the hand's way: the hand reaches
0.1 m either side of the plank it puts down, across the plank."""
HIGHER = 0.005
"""How much higher (m) than the top of the plank being put a plank's top must be to be in the way."""


def lies_on(upper: Pose, lower: Pose, half: np.ndarray = HALF) -> bool:
    """Does ``upper`` rest on ``lower`` (its bottom at ``lower``'s top, their footprints overlapping)?
    (``half``: the boxes' half extents; the Jenga model's blocks use it too.)"""
    return abs(z_range(upper, half)[0] - z_range(lower, half)[1]) < 1e-3 and footprints_overlap(upper, lower, half=half)


@dataclass(frozen=True)
class SlotModel:
    """Every distinct slot of the modelled structures (sorted: numbered loc_plank_1.. in this
    order); per slot the slots that lie on it, the other slots of its structures that would be
    in the hand's way (:func:`in_hand_room`), its level (0 on the table, else one more than the
    highest slot it stands on) and the ways the structures have a plank there. A plank is put
    at a slot while both kinds are empty: building by height always can."""

    slots: tuple[Slot, ...]
    above: dict[Slot, tuple[Slot, ...]]
    in_the_way: dict[Slot, tuple[Slot, ...]]
    level: dict[Slot, int]
    ways: dict[Slot, tuple[Way, ...]]


def model_slots() -> SlotModel:
    """The slots of every modelled structure, merged where two structures share a relative pose
    (:class:`SlotModel`); raises ValueError for a plank standing on nothing or two slots the
    classifier could not tell apart."""
    above: dict[Slot, set[Slot]] = {}
    room: dict[Slot, set[Slot]] = {}
    level: dict[Slot, int] = {}
    ways: dict[Slot, set[Way]] = {}
    for name in MODELLED:
        build, _ = st.TEST_STRUCTURES[name]
        poses = build(Pose())
        slots = [_slot(poses[0], p) for p in poses]
        depth = [0] * len(poses)
        for i, p in enumerate(poses):  # building order: supports come first
            below = [j for j in range(len(poses)) if j != i and lies_on(p, poses[j])]
            if z_range(p)[0] > 1e-3 and not below:
                raise ValueError(f"{name}: plank {i + 1} stands on nothing")
            depth[i] = 1 + max((depth[j] for j in below), default=-1)
            for j in below:
                above.setdefault(slots[j][0], set()).add(slots[i][0])
            room.setdefault(slots[i][0], set()).update(slots[j][0] for j in range(len(poses))
                                                        if j != i and in_hand_room(poses[j], p))
        for (s, way), d in zip(slots, depth):
            above.setdefault(s, set())
            ways.setdefault(s, set()).add(way)
            level[s] = max(level.get(s, 0), d)
    ordered = tuple(sorted(above))
    model = SlotModel(ordered, {s: tuple(sorted(above[s])) for s in ordered},
                      {s: tuple(sorted(room.get(s, set()) - above[s])) for s in ordered}, level,
                      {s: tuple(sorted(ways[s])) for s in ordered})
    _check_apart(model)
    return model


TOLERANCE = 0.05
"""A slot's orientation tolerance (rad)."""


def _turned_apart(a: Slot, b: Slot) -> float:
    """The least angle (rad) between the two slots' plank orientations, symmetries included."""
    ra, rb = np.array(a.rotation).reshape(3, 3), np.array(b.rotation).reshape(3, 3)
    cos = [(np.trace(ra.T @ rb @ g) - 1.0) / 2.0 for g in SYMMETRIES]
    return float(np.arccos(np.clip(max(cos), -1.0, 1.0)))


def _check_apart(model: SlotModel) -> None:
    """Two slots of orientations within twice the tolerance whose classifier boxes come within
    0.5 mm of each other would make the abstraction ambiguous: refuse them rather than write
    such a model."""
    boxes = [region_boxes(model, s)[0] for s in model.slots]
    for i, a in enumerate(model.slots):
        for j in range(i + 1, len(model.slots)):
            b = model.slots[j]
            (alo, ahi), (blo, bhi) = boxes[i], boxes[j]
            if _turned_apart(a, b) < 2 * TOLERANCE and np.all(np.minimum(ahi, bhi) - np.maximum(alo, blo) > -0.0005):
                raise ValueError(f"slots {a} and {b} are too close to tell apart")


POSITION_SLACK = 0.0018
"""Half width of a slot's classifier box across the vertical (the sampler's is 0.5 mm)."""


def region_boxes(model: SlotModel, s: Slot) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """The slot's classifier and sampler boxes (low, high) in the marker frame. For each way
    a structure has a plank there, the sampler draws the placement gap above the nominal pose,
    raised by the slot's level, and the classifier takes from 1.5 mm below the nominal pose (a
    goal configuration's) to 3 mm above the rise, and POSITION_SLACK across. A slot of several
    ways classifies what any of them would and samples what all of them would."""
    rise = model.level[s] * LEVEL_RISE
    try:
        return way_boxes(np.array(s.position), [w.up for w in model.ways[s]], (-0.0015, rise + 0.003, POSITION_SLACK),
                         (GAP[0] + rise, GAP[1] + rise, 0.0005))
    except ValueError:
        raise ValueError(f"slot {s}: its ways {model.ways[s]} sample no common pose") from None


def way_boxes(pos: np.ndarray, ups, classify: tuple[float, float, float], sample: tuple[float, float, float]):
    """Classifier and sampler boxes (low, high) about ``pos`` for the world verticals ``ups`` of a
    slot's ways: each box spans ``(below, above, half width across)`` along and across each
    vertical; the classifier is their union, the sampler their intersection (ValueError if empty).
    The Jenga model's places use it too."""
    boxes = {"classify": [], "sample": []}
    for up in ups:
        up = np.array(up)
        vertical, across = np.abs(up), 1.0 - np.abs(up)
        for kind, (lo_up, hi_up, half_across) in (("classify", classify), ("sample", sample)):
            centre = pos + up * (lo_up + hi_up) / 2
            half = across * half_across + vertical * (hi_up - lo_up) / 2
            boxes[kind].append((centre - half, centre + half))
    c, d = boxes["classify"], boxes["sample"]
    c = (np.min([lo for lo, _ in c], axis=0), np.max([hi for _, hi in c], axis=0))
    d = (np.max([lo for lo, _ in d], axis=0), np.min([hi for _, hi in d], axis=0))
    if np.any(d[1] < d[0]):
        raise ValueError("the ways sample no common pose")
    return c, d
