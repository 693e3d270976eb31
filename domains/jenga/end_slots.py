"""Slots of the Jenga expert's structures with blocks on end: the arch, two arches side by side,
two stacked, three in a row, the arch on a tower, and the stonehenge (six arches in a ring).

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

The stonehenge's legs (:data:`TOP`) are put another way: their wide faces look along the ring,
3.5 cm from the next arch's legs at the ring's corners, where the hand holding a wide face does
not fit once both stand. As the demonstrator does, a leg is stood at a *staging spot* first
(``table_block_3``, 23.5 cm from the table's centre towards either end, where nothing else
stands), by a palm grasp 5 cm from one end (the hand clear of the table), and taken again by the
*top grasp* (the palm on its upper end face, fingers across it), which puts it at its place from
above. Every block of the ring is put from outside it, the base facing the ring's centre
(:attr:`Way.toward`: one heading per place, and base relations of their own whose samplers put
the place in reach, :meth:`EndModel.base_boxes`), and a leg only while the cross block of the next
arch beside it is not there yet (:attr:`EndModel.in_the_way`). The first attempt, standing the
legs directly (31 new places, 16 base relations, 64 placements), timed out at 300 s: the side
grasps found no room between the supply's rows (16,601 IK failures).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lamp_pddl.geometry import Pose, matrix_to_quat

from lamp_pddl.domains.jenga import expert_model as em
from lamp_pddl.domains.jenga import structures as st
from lamp_pddl.domains.keva.slots import SYMMETRIES, footprints_overlap, lies_on, way_boxes, z_range

HALF = np.array([st.BL, st.BW, st.BH]) / 2
ARCHES = tuple(n for n in sorted(st.TEST_STRUCTURES) if n not in em.FLAT)
"""The structures with blocks on end, by name."""
TOP = ("stonehenge_18",)
"""Structures whose legs are stood at the staging spot and put in place by the top grasp (see
the module doc), every block put from outside the structure (:attr:`Way.toward`)."""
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
    """How a structure has a block at a place: ``flat``, on ``end`` (by the side grasp) or on end
    by the ``top`` grasp, and the world vertical in the marker frame (the marker lies flat or
    stands on end, as the structure's first block)."""

    kind: str
    up: tuple[float, float, float]
    toward: tuple[float, ...] = ()
    """The structure's centre in the marker frame, for a structure of :data:`TOP`: the base then
    faces it (the block is put from outside the ring, the arm over no other block); ``()``: from
    either side."""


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
    way: facing across a flat block (its local y), facing a wide face of a block on end (its
    local z, the side grasp) or across it (its local y, the top grasp: the fingers across the
    end face), from either side, or from the side away from :attr:`Way.toward`."""
    axis = place.matrix()[:, 2 if way.kind == "end" else 1]
    axis = axis / np.linalg.norm(axis)
    signs = (1.0, -1.0)
    if way.toward:
        inward = np.array(way.toward) - np.array(place.position)
        inward -= (inward @ np.array(way.up)) * np.array(way.up)
        signs = (1.0 if float(axis @ inward) > 0 else -1.0,)
    return sorted({base_rotation(s * axis, np.array(way.up)) for s in signs})


@dataclass(frozen=True)
class EndModel:
    """The arch structures' places beyond the flat model's (``new``, sorted, numbered after the
    flat slots), the ways of every place they use (old places included), what lies on each
    (``above``: additions for old places too), each place's level (0 on the table, else one
    more than the highest place under it) and the base relations (``bases``: (rotation, whether
    it puts a block from outside a structure of :data:`TOP`) ->
    base_loc number, the flat model's two first)."""

    new: tuple[Place, ...]
    ways: dict[Place, tuple[Way, ...]]
    above: dict[Place, tuple[Place, ...]]
    level: dict[Place, int]
    bases: dict[tuple[tuple[float, ...], bool], int]
    in_the_way: dict[Place, tuple[Place, ...]]
    """Per place of a :data:`TOP` structure, the places of that structure (none lying on it) a
    block at which would be in the way of the hand putting one there by the top grasp
    (:func:`in_top_hand_room`): a ring's cross block reaches to 1.7 cm from its corner, where the
    next arch's leg stands 3.5 cm off, and the hand over that leg's top is at the cross block's
    height. So a ring's legs go up before the cross blocks beside them."""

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
                out += [(p, w, self.bases[(r, bool(w.toward))]) for r in headings(p, w)]
        return out

    def base_boxes(self) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        """Per base relation beyond the flat model's two: the marker's position in the base frame,
        classifier and sampler boxes (low, high, sample low, sample high). A way from either side
        gets :func:`base_region`'s box (the marker anywhere in reach); a way toward a structure's
        centre, boxes putting each of its places :data:`TOP_REACH` ahead and a sampler aimed at
        their middle, so a ring's far places are not sampled from bases parked for its near ones."""
        boxes: dict[int, list] = {}
        toward: dict[int, list] = {}
        rotation = {k: np.array(r).reshape(3, 3) for (r, _), k in self.bases.items()}
        for p, w, k in self.actions():
            if k <= len(FLAT_BASE):
                continue
            if not w.toward:
                boxes.setdefault(k, []).append(in_reach_box(tuple(rotation[k].ravel())))
                continue
            toward.setdefault(k, []).append(rotation[k] @ np.array(p.position))  # place from marker, base frame
        (lo, hi), (slo, shi) = TOP_REACH
        for k, offs in sorted(toward.items()):
            # the classifier covers each place; the sampler aims at their middle (an arch's legs
            # and cross block), so a base parked for one leg is not parked past the other
            mid = np.mean(offs, axis=0)
            z = ON_END_Z if on_end(tuple(rotation[k].ravel())) else FLAT_Z
            sample = (np.array([slo[0] - mid[0], slo[1] - mid[1], z[2]]), np.array([shi[0] - mid[0], shi[1] - mid[1], z[2]]))
            boxes.setdefault(k, []).extend((np.array([lo[0] - o[0], lo[1] - o[1], z[0]]),
                                            np.array([hi[0] - o[0], hi[1] - o[1], z[1]])) + sample for o in offs)
        for (r, _), k in self.bases.items():  # a relation no placement uses (the flat model's other sides)
            if k > len(FLAT_BASE) and k not in boxes:
                boxes[k] = [in_reach_box(r)]
        return {k: (np.min([b[0] for b in bs], axis=0), np.max([b[1] for b in bs], axis=0),
                    np.min([b[2] for b in bs], axis=0), np.max([b[3] for b in bs], axis=0))
                for k, bs in sorted(boxes.items())}


SNAP = 0.003
"""A place this near (m, each coordinate) a flat-model slot of the same rotation is that slot: the
arch on a tower lays its cross block 2 mm above the middle block of the 24-block tower's top
layer, and two boxes that close would overlap. The slot's sampler (its layer's rise) leaves the
cross block 1.4-2.6 mm above the legs, within the 4 mm a placement may fall."""


def in_top_hand_room(other: Pose, pose: Pose) -> bool:
    """Would a block at ``other`` be in the way of the hand putting one at ``pose`` by the top
    grasp? The flat slots' rule (:data:`expert_model.HAND_ROOM`, ``HIGHER``) on places."""
    return (z_range(other, HALF)[1] > z_range(pose, HALF)[1] + em.HIGHER
            and footprints_overlap(other, pose, margin=-em.HAND_ROOM, half=HALF))


def _snapped(place: Place, old: list[Place]) -> Place:
    near = [o for o in old if o.rotation == place.rotation
            and max(abs(a - b) for a, b in zip(o.position, place.position)) <= SNAP]
    return near[0] if near else place


def end_model() -> EndModel:
    old = sorted(flat_place(s) for s in em.model_slots()[0])
    ways: dict[Place, set[Way]] = {}
    above: dict[Place, set[Place]] = {}
    level: dict[Place, int] = {}
    room: dict[Place, set[Place]] = {}
    for name in ARCHES:
        build, _ = st.TEST_STRUCTURES[name]
        poses = build(Pose())
        first = poses[0]
        up = _rounded(first.rotation().T @ np.array([0.0, 0.0, 1.0]), 3)
        places = [_snapped(place_of(first.inverse() @ p), old) for p in poses]
        toward = _rounded(np.mean([(first.inverse() @ p).position for p in poses], axis=0), 3) if name in TOP else ()
        depth = [0] * len(poses)
        for i, p in enumerate(poses):  # building order: supports come first
            below = [j for j in range(len(poses)) if j != i and lies_on(p, poses[j], HALF)]
            if p.position[2] - float(np.abs(p.rotation()[2]) @ HALF) > 1e-3 and not below:
                raise ValueError(f"{name}: block {i + 1} stands on nothing")
            depth[i] = 1 + max((depth[j] for j in below), default=-1)
            for j in below:
                above.setdefault(places[j], set()).add(places[i])
            kind = _kind(p)
            ways.setdefault(places[i], set()).add(Way("top" if kind == "end" and toward else kind, up, toward))
            if toward and kind == "end":
                room.setdefault(places[i], set()).update(places[j] for j in range(len(poses))
                                                         if j != i and in_top_hand_room(poses[j], p))
            level[places[i]] = max(level.get(places[i], 0), depth[i])
    new = tuple(sorted(set(ways) - set(old)))
    flat = {(r, False): k for r, k in FLAT_BASE.items()}
    # a base facing a ring from outside is parked for its places: its own relation, even where
    # another structure's base faces the same way (their boxes barely meet, their samplers not)
    keys = sorted({(r, bool(w.toward)) for p, ws in ways.items() for w in ws for r in headings(p, w)} - set(flat))
    bases = flat | {key: k for k, key in enumerate(keys, start=len(FLAT_BASE) + 1)}
    return EndModel(new, {p: tuple(sorted(ws)) for p, ws in sorted(ways.items())},
                    {p: tuple(sorted(a)) for p, a in sorted(above.items())}, level, bases,
                    {p: tuple(sorted(r - above.get(p, set()))) for p, r in sorted(room.items())})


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


ON_END_Z, FLAT_Z = (0.52, 0.56, 0.536), (0.44, 0.52, 0.475)
"""The marker's height in the base frame (classifier low, high; sample) on end and lying flat."""
TOP_REACH = (((0.50, -0.15), (0.98, 0.15)), ((0.72, -0.03), (0.88, 0.03)))
"""Where a place put from outside a structure lies ahead of the base (m ahead, m to the left:
classifier and sampler): Tiago reaches a standing block's top 0.55-0.88 m ahead, fingers ahead
(the torso lifted); a ring's places beside the table's corners are 0.80 m or more from any base
pose clear of the table."""


def in_reach_box(rotation: tuple[float, ...]) -> tuple[np.ndarray, ...]:
    """The marker anywhere in reach ahead of the base (classifier low, high; sampler low, high)."""
    z = ON_END_Z if on_end(rotation) else FLAT_Z
    return (np.array([0.30, -0.35, z[0]]), np.array([0.85, 0.35, z[1]]),
            np.array([0.35, -0.30, z[2]]), np.array([0.80, 0.30, z[2]]))


def base_region(k: int, rotation: tuple[float, ...], box, toward: bool = False) -> str:
    """A ``base_loc_k`` region beyond the flat model's two: the marker in reach ahead of the base
    (``box``: :meth:`EndModel.base_boxes`), the base heading along one of its axes (rows of
    ``rotation``: heading, left, up); ``toward``: parked outside a ring to put a block at its places."""
    lo, hi, slo, shi = box
    whence = " (outside the ring, facing its centre)" if toward else ""
    return (f"  base_loc_{k}:\n"
            f"    meaning: the goal marker in reach of the base, {'on end' if on_end(rotation) else 'lying flat'}, "
            f"the base heading {heading_text(rotation)}{whence}\n"
            f"    position: {_box(lo, hi)}\n"
            f"    sample: {_box(slo, shi)}\n"
            f"    orientation: [{_quat(rotation)}]\n"
            f"    tolerance: 0.15\n")
