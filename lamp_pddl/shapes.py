"""Collision shapes of bodies, in their local frame (the body's pose is the shape's centre).

Boxes and cylinders are exact primitives; meshes are accepted for fixed scenery only (their
static-support geometry is their axis-aligned bounding box, which is what a mesh table top
needs). All sizes are full extents in metres.

A :class:`Marker` is an invisible reference point (a goal location) carried as a movable body,
so that its pose is recorded in every trajectory like any object's and a learner reading only
trajectories can relate objects to it. It has no extent: no collision geometry, it needs no
support and supports nothing, and it cannot be grasped (so it never moves). Code that picks,
places or checks physical objects skips it with :func:`is_marker`.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Union

import numpy as np

from lamp_pddl.errors import InputError
from lamp_pddl.geometry import finite_vector


def _positive(values, n: int, field: str) -> tuple[float, ...]:
    sizes = finite_vector(values, n, field, "use finite sizes in metres")
    if min(sizes) <= 0:
        raise InputError(field, f"sizes must be positive, got {list(sizes)}", "use positive sizes in metres")
    return sizes


@dataclass(frozen=True)
class Box:
    """Axis-aligned box centred on the body frame; ``size`` = full extents (x, y, z)."""

    size: tuple[float, float, float]

    def __post_init__(self):
        object.__setattr__(self, "size", _positive(self.size, 3, "size"))

    @property
    def half_extents(self) -> np.ndarray:
        return 0.5 * np.array(self.size)

    def surface_points(self, spacing: float = 0.01) -> np.ndarray:
        """Points covering the box surface at most ``spacing`` apart (local frame)."""
        h = self.half_extents
        axes = [np.linspace(-h[i], h[i], max(2, int(np.ceil(2 * h[i] / spacing)) + 1)) for i in range(3)]
        pts = []
        for i in range(3):
            j, k = [a for a in range(3) if a != i]
            gj, gk = np.meshgrid(axes[j], axes[k], indexing="ij")
            for sign in (-1.0, 1.0):
                p = np.zeros((gj.size, 3))
                p[:, i] = sign * h[i]
                p[:, j] = gj.ravel()
                p[:, k] = gk.ravel()
                pts.append(p)
        return np.unique(np.round(np.concatenate(pts), 12), axis=0)

    def contains(self, pts: np.ndarray, margin: float = 0.0) -> np.ndarray:
        return np.all(np.abs(pts) <= self.half_extents + margin, axis=-1)

    @property
    def bounding_radius(self) -> float:
        return float(np.linalg.norm(self.half_extents))

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "box", "size": list(self.size)}


@dataclass(frozen=True)
class Cylinder:
    """Cylinder along the local z axis, centred on the body frame."""

    radius: float
    height: float

    def __post_init__(self):
        (r,) = _positive([self.radius], 1, "radius")
        (h,) = _positive([self.height], 1, "height")
        object.__setattr__(self, "radius", r)
        object.__setattr__(self, "height", h)

    @property
    def half_extents(self) -> np.ndarray:
        return np.array([self.radius, self.radius, 0.5 * self.height])

    def surface_points(self, spacing: float = 0.01) -> np.ndarray:
        n_ang = max(12, int(np.ceil(2 * np.pi * self.radius / spacing)))
        ang = np.linspace(0, 2 * np.pi, n_ang, endpoint=False)
        zs = np.linspace(-self.height / 2, self.height / 2, max(2, int(np.ceil(self.height / spacing)) + 1))
        rs = np.linspace(0, self.radius, max(2, int(np.ceil(self.radius / spacing)) + 1))
        side = np.stack([np.repeat(self.radius * np.cos(ang)[None], zs.size, 0).ravel(),
                         np.repeat(self.radius * np.sin(ang)[None], zs.size, 0).ravel(),
                         np.repeat(zs[:, None], ang.size, 1).ravel()], axis=1)
        rr, aa = np.meshgrid(rs, ang, indexing="ij")
        disc = np.stack([(rr * np.cos(aa)).ravel(), (rr * np.sin(aa)).ravel()], axis=1)
        caps = [np.column_stack([disc, np.full(len(disc), s * self.height / 2)]) for s in (-1, 1)]
        return np.unique(np.round(np.concatenate([side] + caps), 12), axis=0)

    def contains(self, pts: np.ndarray, margin: float = 0.0) -> np.ndarray:
        radial = np.hypot(pts[..., 0], pts[..., 1]) <= self.radius + margin
        return radial & (np.abs(pts[..., 2]) <= 0.5 * self.height + margin)

    @property
    def bounding_radius(self) -> float:
        return float(np.hypot(self.radius, 0.5 * self.height))

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "cylinder", "radius": self.radius, "height": self.height}


@dataclass(frozen=True)
class Mesh:
    """A mesh file (STL/OBJ/DAE, anything assimp reads) for fixed scenery.

    ``extents`` is the mesh's axis-aligned bounding box (full size, local frame, centred on the
    body frame), used for support reasoning; the backend collides against the mesh itself.
    """

    path: str
    extents: tuple[float, float, float]
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)

    def __post_init__(self):
        if not isinstance(self.path, str) or not self.path:
            raise InputError("path", "mesh path must be a non-empty string", "give the mesh file path")
        object.__setattr__(self, "extents", _positive(self.extents, 3, "extents"))
        object.__setattr__(self, "scale", _positive(self.scale, 3, "scale"))

    @property
    def half_extents(self) -> np.ndarray:
        return 0.5 * np.array(self.extents)

    def surface_points(self, spacing: float = 0.01) -> np.ndarray:
        return Box(self.extents).surface_points(spacing)

    def contains(self, pts: np.ndarray, margin: float = 0.0) -> np.ndarray:
        return Box(self.extents).contains(pts, margin)

    @property
    def bounding_radius(self) -> float:
        return float(np.linalg.norm(self.half_extents))

    def resolved(self, base: Path | None) -> Path:
        p = Path(self.path)
        return p if p.is_absolute() or base is None else base / p

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "mesh", "path": self.path, "extents": list(self.extents), "scale": list(self.scale)}


@dataclass(frozen=True)
class Tray:
    """An open-top box (the packing box): a floor and four walls of thickness ``wall``.

    ``size`` is the *outer* extent (x, y, z), centred on the body frame like a Box; the
    cavity is ``size - 2 * wall`` wide and open at the top. Fixed scenery only.
    """

    size: tuple[float, float, float]
    wall: float = 0.01

    def __post_init__(self):
        object.__setattr__(self, "size", _positive(self.size, 3, "size"))
        (w,) = _positive([self.wall], 1, "wall")
        if 2 * w >= min(self.size[:2]) or w >= self.size[2]:
            raise InputError("wall", f"wall {w} leaves no cavity in {self.size}", "use a thinner wall")
        object.__setattr__(self, "wall", w)

    def parts(self) -> list[tuple[tuple[float, float, float], Box]]:
        """(centre offset, box) of the floor and the four walls, in the tray frame."""
        sx, sy, sz = self.size
        w = self.wall
        return [((0.0, 0.0, -sz / 2 + w / 2), Box((sx, sy, w))),
                ((sx / 2 - w / 2, 0.0, 0.0), Box((w, sy, sz))), ((-sx / 2 + w / 2, 0.0, 0.0), Box((w, sy, sz))),
                ((0.0, sy / 2 - w / 2, 0.0), Box((sx - 2 * w, w, sz))),
                ((0.0, -sy / 2 + w / 2, 0.0), Box((sx - 2 * w, w, sz)))]

    @property
    def half_extents(self) -> np.ndarray:
        return 0.5 * np.array(self.size)

    def surface_points(self, spacing: float = 0.01) -> np.ndarray:
        return np.concatenate([b.surface_points(spacing) + np.array(c) for c, b in self.parts()])

    def contains(self, pts: np.ndarray, margin: float = 0.0) -> np.ndarray:
        pts = np.asarray(pts, float)
        inside = np.zeros(pts.shape[:-1], dtype=bool)
        for c, b in self.parts():
            inside |= b.contains(pts - np.array(c), margin)
        return inside

    @property
    def bounding_radius(self) -> float:
        return float(np.linalg.norm(self.half_extents))

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "tray", "size": list(self.size), "wall": self.wall}


@dataclass(frozen=True)
class Marker:
    """An invisible reference point (e.g. a goal location): a pose without a body.

    The geometric queries answer as for a point that occupies nothing, so generic code
    (support, bounds) treats it consistently: zero extents, no surface, contains no point.
    """

    @property
    def half_extents(self) -> np.ndarray:
        return np.zeros(3)

    def surface_points(self, spacing: float = 0.01) -> np.ndarray:
        return np.zeros((0, 3))

    def contains(self, pts: np.ndarray, margin: float = 0.0) -> np.ndarray:
        return np.zeros(np.shape(pts)[:-1], dtype=bool)

    @property
    def bounding_radius(self) -> float:
        return 0.0

    def to_dict(self) -> dict[str, Any]:
        return {"kind": "marker"}


Shape = Union[Box, Cylinder, Mesh, Tray, Marker]
SHAPE_KINDS = ("box", "cylinder", "mesh", "tray", "marker")


def is_marker(body: Any) -> bool:
    """Is ``body`` (a shape, or anything with a ``shape``, e.g. an ObjectSpec) a Marker?"""
    return isinstance(getattr(body, "shape", body), Marker)


def shape_from_dict(data: Any, field: str = "shape") -> Shape:
    """Parse ``{"kind": "box", "size": [...]}`` etc.; errors name ``field``."""
    if not isinstance(data, dict):
        raise InputError(field, f"expected a mapping, got {type(data).__name__}",
                         "write e.g. {kind: box, size: [0.1, 0.1, 0.1]}")
    kind = data.get("kind")
    try:
        if kind == "box":
            return Box(_require(data, "size"))
        if kind == "cylinder":
            return Cylinder(_require(data, "radius"), _require(data, "height"))
        if kind == "tray":
            return Tray(_require(data, "size"), _require(data, "wall"))
        if kind == "marker":
            extra = sorted(set(data) - {"kind"})
            if extra:
                raise InputError(extra[0], "a marker has no parameters", f"remove {extra} (write {{kind: marker}})")
            return Marker()
        if kind == "mesh":
            return Mesh(_require(data, "path"), _require(data, "extents"), data.get("scale", (1.0, 1.0, 1.0)))
    except InputError as err:
        raise err.within(field) from None
    except TypeError as exc:
        raise InputError(field, f"bad shape values: {exc}", "check the shape's numbers") from None
    raise InputError(f"{field}.kind", f"unknown shape kind {kind!r}", f"use one of {', '.join(SHAPE_KINDS)}")


def _require(data: dict, key: str):
    # the field is relative to the shape: shape_from_dict nests it under its own ``field``
    if key not in data:
        raise InputError(key, "missing", f"add '{key}'")
    return data[key]
