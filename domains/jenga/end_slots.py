"""Slots of the Jenga expert's structures with blocks on end: the arch, two arches side by side,
two stacked, three in a row, and the arch on a tower (the stonehenge is not modelled, see below).

The flat model (:func:`expert_model.model_slots`) knows the slots of the flat structures, relative
to a marker lying flat. An arch structure's marker stands on end with its first leg, so its slots
are other poses relative to the marker: a :class:`Place` is a block pose in the marker frame (as a
Keva slot, :class:`lamp_pddl.domains.keva.slots.Slot`: position and the representative of the
block's four symmetric rotations). A place the flat model has too (the marker's own, "at the
marker", whether the marker lies or stands; the tower under the arch on a tower) keeps its number
there; the others are numbered after the flat slots.

How a block is put at a place (its :class:`Way`): lying flat, laid by the palm grasp from above
(fingers across the block, so the base faces across it); on end, stood directly by the *side
grasp*: the palm on the top face of the lying block near one end, fingers along it to the other
end, turned so that the palm holds a wide face and the fingers point down (the demonstrator's
direct placement, :func:`lamp_pddl.domains.jenga.block_segments`). The base then faces that wide
face. Either face (a box is the same turned), so each way has two *headings*: base poses relative
to the marker with the base's heading along a marker axis (:func:`base_rotation`), each a
``base_loc_k`` relation; which one the arm can use, where the table and the other blocks allow, is
refinement's to find.

Why no stonehenge: its legs' wide faces look along the ring, 3.5 cm from the next arch's legs at
the ring's corners, where the hand does not fit once both stand; the demonstrator stands such a
leg at a staging spot and takes it again by its top end, which this model does not have. With
the stonehenge's places added (31 new places, 16 base relations, 64 placements) a solve timed
out at 300 s: its first plans took the supply's inner rows before the rows between them and the
base, and their side grasps found no room (16,601 IK failures).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lamp_pddl.geometry import Pose, matrix_to_quat

from lamp_pddl.domains.jenga import expert_model as em
from lamp_pddl.domains.jenga import structures as st
from lamp_pddl.domains.keva.slots import SYMMETRIES, lies_on, way_boxes

HALF = np.array([st.BL, st.BW, st.BH]) / 2
ARCHES = tuple(n for n in sorted(st.TEST_STRUCTURES) if n not in em.FLAT and n != "stonehenge_18")
"""The structures with blocks on end that the model knows, by name."""
UP_FLAT = (0.0, 0.0, 1.0)
"""The world vertical in the frame of a marker lying flat."""


@dataclass(frozen=True, order=True)
class Place:
    """A block pose relative to the marker: position (m, 0.1 mm grid) and rotation (the greatest
    of its four symmetric ones, rounded)."""

    position: tuple[float, float, float]
    rotation: tuple[float, ...]

    def matrix(self) -> np.ndarray:
        return np.array(self.rotation).reshape(3, 3)

    def quaternion(self) -> np.ndarray:
        return matrix_to_quat(self.matrix())


@dataclass(frozen=True, order=True)
class Way:
    """How a structure has a block at a place: ``flat`` or on ``end``, and the world vertical in
    the marker frame (the marker lies flat or stands on end, as the structure's first block)."""

    kind: str
    up: tuple[float, float, float]


def _rounded(values, digits: int) -> tuple[float, ...]:
    return tuple(round(float(v), digits) + 0.0 for v in np.ravel(values))


def place_of(rel: Pose) -> Place:
    return Place(_rounded(rel.position, 4), max(_rounded(rel.rotation() @ g, 3) for g in SYMMETRIES))


def flat_place(slot: em.Slot) -> Place:
    """The place of a flat-model slot."""
    yaw = np.pi / 2 if slot.across else 0.0
    return place_of(Pose((slot.x, slot.y, slot.z), (0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2))))


def _kind(pose: Pose) -> str:
    up = int(np.argmax(np.abs(pose.rotation()[2])))
    if up == 1:
        raise ValueError("a block on its long edge: the Jenga structures have none")
    return "end" if up == 0 else "flat"


def base_rotation(heading: np.ndarray, up: np.ndarray) -> tuple[float, ...]:
    """The marker's rotation in the base frame when the base's heading is ``heading`` (a unit
    vector in the marker frame, across ``up``): rows heading, up x heading, up."""
    return _rounded(np.stack([heading, np.cross(up, heading), up]), 3)


FLAT_BASE = {base_rotation(np.array([1.0, 0.0, 0.0]), np.array(UP_FLAT)): 1,
             base_rotation(np.array([0.0, -1.0, 0.0]), np.array(UP_FLAT)): 2}
"""The flat model's base relations: base_loc_1 (marker along the heading), base_loc_2 (across)."""


def headings(place: Place, way: Way) -> list[tuple[float, ...]]:
    """The base rotations (:func:`base_rotation`) from which a block is put at ``place`` that
    way: facing across a flat block (its local y), or facing a wide face of a block on end (its
    local z), from either side."""
    axis = place.matrix()[:, 2 if way.kind == "end" else 1]
    axis = axis / np.linalg.norm(axis)
    return sorted({base_rotation(s * axis, np.array(way.up)) for s in (1.0, -1.0)})


@dataclass(frozen=True)
class EndModel:
    """The arch structures' places beyond the flat model's (``new``, sorted, numbered after the
    flat slots), the ways of every place they use (old places included), what lies on each
    (``above``: additions for old places too), each place's level (0 on the table, else one
    more than the highest place under it) and the base relations (``bases``: rotation ->
    base_loc number, the flat model's two first)."""

    new: tuple[Place, ...]
    ways: dict[Place, tuple[Way, ...]]
    above: dict[Place, tuple[Place, ...]]
    level: dict[Place, int]
    bases: dict[tuple[float, ...], int]

    def number(self) -> dict[Place, int]:
        """Every place's loc_block number: the flat slots' own, then the new ones."""
        slots, _ = em.model_slots()
        out = {flat_place(s): k for k, s in enumerate(slots, start=1)}
        out.update({p: len(slots) + i for i, p in enumerate(self.new, start=1)})
        return out

    def actions(self) -> list[tuple[Place, Way, int]]:
        """(place, way, base relation) of every placement the flat model lacks, sorted."""
        old = {flat_place(s) for s in em.model_slots()[0]}
        out = []
        for p in sorted(self.ways):
            for w in self.ways[p]:
                if p in old and w == Way("flat", UP_FLAT):
                    continue  # the flat model's own placement
                out += [(p, w, self.bases[r]) for r in headings(p, w)]
        return out


SNAP = 0.003
"""A place this near (m, each coordinate) a flat-model slot of the same rotation is that slot: the
arch on a tower lays its cross block 2 mm above the middle block of the 24-block tower's top
layer, and two boxes that close would overlap. The slot's sampler (its layer's rise) leaves the
cross block 1.4-2.6 mm above the legs, within the 4 mm a placement may fall."""


def _snapped(place: Place, old: list[Place]) -> Place:
    near = [o for o in old if o.rotation == place.rotation
            and max(abs(a - b) for a, b in zip(o.position, place.position)) <= SNAP]
    return near[0] if near else place


def end_model() -> EndModel:
    old = sorted(flat_place(s) for s in em.model_slots()[0])
    ways: dict[Place, set[Way]] = {}
    above: dict[Place, set[Place]] = {}
    level: dict[Place, int] = {}
    for name in ARCHES:
        build, _ = st.TEST_STRUCTURES[name]
        poses = build(Pose())
        first = poses[0]
        up = _rounded(first.rotation().T @ np.array([0.0, 0.0, 1.0]), 3)
        places = [_snapped(place_of(first.inverse() @ p), old) for p in poses]
        depth = [0] * len(poses)
        for i, p in enumerate(poses):  # building order: supports come first
            below = [j for j in range(len(poses)) if j != i and lies_on(p, poses[j], HALF)]
            if p.position[2] - float(np.abs(p.rotation()[2]) @ HALF) > 1e-3 and not below:
                raise ValueError(f"{name}: block {i + 1} stands on nothing")
            depth[i] = 1 + max((depth[j] for j in below), default=-1)
            for j in below:
                above.setdefault(places[j], set()).add(places[i])
            ways.setdefault(places[i], set()).add(Way(_kind(p), up))
            level[places[i]] = max(level.get(places[i], 0), depth[i])
    new = tuple(sorted(set(ways) - set(old)))
    rotations = sorted({r for p, ws in ways.items() for w in ws for r in headings(p, w)} - set(FLAT_BASE))
    bases = dict(FLAT_BASE) | {r: k for k, r in enumerate(rotations, start=len(FLAT_BASE) + 1)}
    return EndModel(new, {p: tuple(sorted(ws)) for p, ws in sorted(ways.items())},
                    {p: tuple(sorted(a)) for p, a in sorted(above.items())}, level, bases)


CLASSIFY_ACROSS, SAMPLE_ACROSS = 0.0012, 0.0005
"""Half widths (m) across the vertical of a place's classifier and sampler boxes (the flat model's)."""


def place_boxes(place: Place, ways: tuple[Way, ...], level: int) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
    """Classifier and sampler boxes (low, high) of a place in the marker frame, as the flat
    model's (2 mm below to 3 mm above the nominal pose and the level's rise; samples 0.2-0.8 mm
    above it and the rise), along the world vertical of each way: a place of several ways
    classifies what any would and samples what all would (the Keva model's rule)."""
    rise = level * em.LAYER_RISE
    try:
        return way_boxes(np.array(place.position), [w.up for w in ways], (-0.002, 0.003 + rise, CLASSIFY_ACROSS),
                         (0.0002 + rise, 0.0008 + rise, SAMPLE_ACROSS))
    except ValueError:
        raise ValueError(f"{place}: its ways {ways} sample no common pose") from None


def _box(lo: np.ndarray, hi: np.ndarray) -> str:
    return f"{{low: [{', '.join(f'{v:.4f}' for v in lo)}], high: [{', '.join(f'{v:.4f}' for v in hi)}]}}"


def _quat(rotation) -> str:
    return ", ".join(f"{round(float(v), 8) + 0.0:.8f}" for v in matrix_to_quat(np.array(rotation).reshape(3, 3)))


def place_region(k: int, model: EndModel, place: Place) -> str:
    """The ``loc_block_k`` region of a place (expert.yaml)."""
    (clo, chi), (slo, shi) = place_boxes(place, model.ways[place], model.level[place])
    how = " or ".join(f"{'lies flat' if w.kind == 'flat' else 'stands on end'} (the marker "
                      f"{'lying flat' if w.up == UP_FLAT else 'on end'})" for w in model.ways[place])
    return (f"  loc_block_{k}:\n"
            f"    meaning: the block {how} at a place of level {model.level[place]}, "
            f"({', '.join(f'{v:.3f}' for v in place.position)}) m from the marker\n"
            f"    position: {_box(clo, chi)}\n"
            f"    sample: {_box(slo, shi)}\n"
            f"    orientation: [{_quat(place.rotation)}]\n"
            f"    tolerance: 0.05\n")


AXES = {(1.0, 0.0, 0.0): "+x", (-1.0, 0.0, 0.0): "-x", (0.0, 1.0, 0.0): "+y", (0.0, -1.0, 0.0): "-y",
        (0.0, 0.0, 1.0): "+z", (0.0, 0.0, -1.0): "-z"}


def heading_text(rotation: tuple[float, ...]) -> str:
    """Where the base heads in the marker frame (the first row of a base relation's rotation)."""
    axis = AXES.get(tuple(rotation[:3]))
    return f"along its {axis} axis" if axis else f"along ({', '.join(f'{v:.3f}' for v in rotation[:3])}) in its frame"


def on_end(rotation: tuple[float, ...]) -> bool:
    """Is the marker of a base relation (its rotation in the base frame) standing on end?"""
    return tuple(rotation[6:]) != UP_FLAT


def base_region(k: int, rotation: tuple[float, ...]) -> str:
    """A ``base_loc_k`` region beyond the flat model's two: the marker in reach ahead of the base,
    the base heading along one of its axes (rows of ``rotation``: heading, left, up)."""
    z = (0.52, 0.56, 0.536) if on_end(rotation) else (0.44, 0.52, 0.475)
    return (f"  base_loc_{k}:\n"
            f"    meaning: the goal marker in reach of the base, {'on end' if on_end(rotation) else 'lying flat'}, "
            f"the base heading {heading_text(rotation)}\n"
            f"    position: {{low: [0.30, -0.35, {z[0]:.2f}], high: [0.85, 0.35, {z[1]:.2f}]}}\n"
            f"    sample: {{low: [0.35, -0.30, {z[2]:.3f}], high: [0.80, 0.30, {z[2]:.3f}]}}\n"
            f"    orientation: [{_quat(rotation)}]\n"
            f"    tolerance: 0.15\n")


SIDE_REGIONS = """\
  base_block_2:
    meaning: a block lying flat on the table in reach in front of the base, along the base's heading (for the side grasp)
    position: {low: [0.50, -0.08, 0.46], high: [0.85, 0.08, 0.50]}
    sample: {low: [0.58, -0.03, 0.475], high: [0.72, 0.03, 0.475]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.15
  gripper_block_3:
    meaning: the open hand at the side grasp, palm down on the block's top face 3.5 cm from one end, fingers along it to the other end
    grasp: none
    position: {low: [-0.003, 0.023, 0.030], high: [0.003, 0.027, 0.040]}
    sample: {low: [-0.0005, 0.0245, 0.0345], high: [0.0005, 0.025, 0.0355]}
    orientation: [0.5, -0.5, 0.5, 0.5]
    tolerance: 0.1
  gripper_block_4:
    meaning: the hand holds the block at the side grasp
    grasp: holding
    position: {low: [-0.003, 0.023, 0.030], high: [0.003, 0.027, 0.040]}
    sample: {low: [-0.0005, 0.0245, 0.0345], high: [0.0005, 0.025, 0.0355]}
    orientation: [0.5, -0.5, 0.5, 0.5]
    tolerance: 0.1
  table_block_2:
    meaning: the block stands on end on the table (any yaw)
    position: {low: [-0.30, -0.47, 0.3040], high: [0.30, 0.47, 0.3100]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    turn: any
    tolerance: 0.1
"""
