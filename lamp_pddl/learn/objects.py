"""What the learner sees: typed bodies with a pose at every step of a demonstration.

A demonstration records three kinds of bodies, all treated alike by LAMP: the robot's recorded
link frames (``gripper``, ``base``; their type is their link name), fixed scenery (tables, the
box; a constant pose) and movable objects (cans, planks, invisible goal markers). This module
turns a dataset manifest into one ordered list of :class:`LearnerObject` and a trajectory into a
``(steps, objects, 7)`` pose array in that order, so every later stage works on plain arrays.

The **type order** decides which body of a pair is the reference frame ("primary"): robot parts
first, then bodies that never move (fixed scenery and markers), then movable objects; ties by
type name. It is documented in the README and fixed, so relation names never depend on data order.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lamp_pddl.errors import InputError
from lamp_pddl.scene import Scene

ROBOT, STATIC, MOVABLE = "robot", "static", "movable"
_RANK = {ROBOT: 0, STATIC: 1, MOVABLE: 2}


@dataclass(frozen=True)
class LearnerObject:
    """One body as the learner knows it (no task knowledge: only name, type, geometry)."""

    name: str
    type: str
    role: str
    """``robot`` (a recorded link frame), ``static`` (fixed scenery or a marker) or ``movable``."""
    half_extents: tuple[float, float, float]
    symmetry_axis: str | None = None
    symmetry_order: int = 0
    marker: bool = False
    """An invisible reference point (a goal location): static, but supports nothing."""
    flip: bool = False
    """Also the same after a half turn about an axis across the symmetry axis (a box: upside
    down it is the same box). Needs a discrete ``symmetry_order``."""

    @property
    def radius(self) -> float:
        """Horizontal clearance radius: half the smaller horizontal extent (a can's radius)."""
        return float(min(self.half_extents[0], self.half_extents[1]))


def shape_flips(spec) -> bool:
    """A plain box (not a tray, not with a declared symmetry) is the same box upside down.

    A demonstrator reaching a plank's target may lay it in any of its equivalent orientations;
    without this, "on top of" and "on top of, the plank turned over" are two relations and a
    test structure built the other way round matches neither. Only movable bodies get it: a
    table never turns over, and folding its frame would merge "on the table" with "under it".
    """
    return spec.symmetry_axis is None and type(spec.shape).__name__ == "Box"


def _is_marker(shape) -> bool:
    return type(shape).__name__ == "Marker"


def shape_symmetry(spec) -> tuple[str | None, int]:
    """The body's declared symmetry, else the one its shape has about its z axis.

    A cylinder looks the same turned by any angle about z; a box by a half turn (a quarter
    turn when square). The learner reads this off the geometry in the manifest, so one
    physical relation is one region however an object was turned.
    """
    if spec.symmetry_axis is not None:
        return spec.symmetry_axis, spec.symmetry_order
    kind = type(spec.shape).__name__
    if kind == "Cylinder":
        return "z", 0
    if kind in ("Box", "Tray"):
        sx, sy = spec.shape.size[:2]
        return "z", 4 if abs(sx - sy) <= 1e-9 else 2
    return None, 0


def learner_objects(scene: Scene, link_frames: tuple[str, ...], source: str = "manifest.json"
                    ) -> tuple[LearnerObject, ...]:
    """Every body of a dataset, in canonical order (robot links, fixed, movable; each by name)."""
    out: list[LearnerObject] = []
    names = set(scene.body_names())
    for link in sorted(link_frames):
        if link in scene.types or link in names:
            raise InputError("link_frames", f"link frame {link!r} clashes with a scene type or body name",
                             "rename the recorded link frame or the scene type", source)
        out.append(LearnerObject(link, link, ROBOT, (0.0, 0.0, 0.0)))
    for f in sorted(scene.fixed, key=lambda f: f.name):
        out.append(LearnerObject(f.name, f.spec.type, STATIC, tuple(float(v) for v in f.spec.shape.half_extents),
                                 *shape_symmetry(f.spec)))
    for m in sorted(scene.movable, key=lambda m: m.name):
        role = STATIC if _is_marker(m.shape) else MOVABLE
        out.append(LearnerObject(m.name, m.type, role, tuple(float(v) for v in m.shape.half_extents),
                                 *shape_symmetry(m), _is_marker(m.shape), flip=role == MOVABLE and shape_flips(m)))
    return tuple(out)


def type_order(objects: tuple[LearnerObject, ...]) -> tuple[str, ...]:
    """Types in primary-first order: robot parts, static bodies, movable objects; ties by name."""
    rank: dict[str, int] = {}
    for o in objects:
        rank[o.type] = min(rank.get(o.type, 9), _RANK[o.role])
    return tuple(sorted(rank, key=lambda t: (rank[t], t)))


def trajectory_poses(objects: tuple[LearnerObject, ...], scene: Scene, traj) -> np.ndarray:
    """``(steps, len(objects), 7)`` poses of every learner object along a trajectory."""
    T = traj.n_steps
    out = np.empty((T, len(objects), 7))
    links = {n: i for i, n in enumerate(traj.links)}
    bodies = {n: i for i, n in enumerate(traj.bodies)}
    for j, o in enumerate(objects):
        if o.role == ROBOT:
            out[:, j] = traj.link_poses[:, links[o.name]]
        elif o.name in bodies:
            out[:, j] = traj.poses[:, bodies[o.name]]
        else:
            out[:, j] = scene.fixed_pose(o.name).to_array()
    return out


def held_matrix(objects: tuple[LearnerObject, ...], traj) -> np.ndarray:
    """``(steps, len(objects))`` index (into ``objects``) of the body each object holds, or -1.

    Only grippers hold anything; a recorded gripper link and the gripper of the same name are
    the same body.
    """
    T = traj.n_steps
    held = np.full((T, len(objects)), -1, dtype=np.int64)
    index = {o.name: j for j, o in enumerate(objects)}
    for g, gname in enumerate(traj.grippers):
        if gname not in index:
            continue
        col = traj.held[:, g]
        mapped = np.array([index[traj.bodies[k]] for k in range(len(traj.bodies))] + [-1], dtype=np.int64)
        held[:, index[gname]] = mapped[col]  # col == -1 picks the trailing -1
    return held
