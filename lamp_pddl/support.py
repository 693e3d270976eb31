"""Static support: would an object stay where it is if let go?

Used by every backend's ``release`` and by the trajectory validator, so it is plain geometry
with no simulator. An object is *statically supported* when

1. its lowest surface points rest on other bodies: a point counts as a contact when the point
   ``tolerance`` metres below it lies inside some other body (so gaps up to ``tolerance`` and
   slight interpenetration are both "resting") and the point ``tolerance`` above it does not
   (a point against the side of a wall or a neighbour is beside it, not on it), and
2. the vertical projection of its centre of mass (the shape centre: uniform density) lies in
   the convex hull of those contacts, at least ``com_margin`` inside.

Only the bottom layer of points (within ``flat_band`` of the lowest point) can be contacts:
an object touching a wall with its side is not held up by it.

A :class:`~lamp_pddl.shapes.Marker` (an invisible reference point) occupies nothing: it is
always supported (it never falls, whatever is under it) and it supports nothing.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable

import numpy as np

from lamp_pddl.geometry import Pose, quat_conjugate, quat_rotate
from lamp_pddl.scene import ObjectSpec
from lamp_pddl.shapes import is_marker


@dataclass(frozen=True)
class SupportConfig:
    tolerance: float = 0.004
    """Largest gap (m) between an object's bottom and its support that still counts as resting."""
    flat_band: float = 0.002
    """Points within this height (m) of the lowest point form the bottom contact layer."""
    com_margin: float = 0.001
    """The centre of mass must lie this far (m) inside the support polygon."""
    spacing: float = 0.005
    """Sampling distance (m) of surface points."""


@dataclass(frozen=True)
class SupportResult:
    supported: bool
    reason: str
    supporters: tuple[str, ...] = ()

    def __bool__(self) -> bool:
        return self.supported


def _hull(pts: np.ndarray) -> np.ndarray:
    """2-D convex hull, counter-clockwise, no repeated end point.

    OpenCV's (a dependency already) picks the vertices: an object's bottom layer has a
    thousand contact points, and a refiner checks hundreds of placements per step; the
    vertices are then taken from the float64 points and put counter-clockwise."""
    import cv2

    pts = np.unique(np.round(pts, 9), axis=0)
    if len(pts) <= 2:
        return pts
    idx = cv2.convexHull(pts.astype(np.float32), returnPoints=False).reshape(-1)
    hull = pts[idx]
    x, y = hull[:, 0], hull[:, 1]
    if float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y)) < 0:
        hull = hull[::-1]
    return hull


def _inside_margin(hull: np.ndarray, p: np.ndarray) -> float:
    """Signed distance of ``p`` inside the polygon ``hull`` (negative outside)."""
    if len(hull) == 1:
        return -float(np.linalg.norm(p - hull[0]))
    if len(hull) == 2:
        a, b = hull
        t = np.clip(np.dot(p - a, b - a) / max(np.dot(b - a, b - a), 1e-18), 0.0, 1.0)
        # a line contact (a plank on an edge) supports only a centre exactly over the line
        return -float(np.linalg.norm(p - (a + t * (b - a))))
    edges = np.roll(hull, -1, axis=0) - hull
    normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    # counter-clockwise: interior is on the left, i.e. -normal side
    return float(np.min(-np.sum((p - hull) * normals, axis=1)))


@lru_cache(maxsize=256)
def _surface(shape, spacing: float) -> np.ndarray:
    """A shape's surface points, in its own frame (the same for every pose; read-only)."""
    pts = shape.surface_points(spacing)
    pts.setflags(write=False)
    return pts


def check_support(
    spec: ObjectSpec,
    pose: Pose,
    others: Iterable[tuple[ObjectSpec, Pose]],
    config: SupportConfig = SupportConfig(),
) -> SupportResult:
    """Is ``spec`` at ``pose`` statically supported by the bodies in ``others``?"""
    if is_marker(spec):
        return SupportResult(True, f"{spec.name} is a marker: a reference point needs no support")
    local = _surface(spec.shape, min(config.spacing, 0.5 * float(np.min(spec.shape.half_extents)) + 1e-9))
    world = pose.transform_points(local)
    zmin = float(world[:, 2].min())
    bottom = world[world[:, 2] <= zmin + config.flat_band]
    probe = bottom - np.array([0.0, 0.0, config.tolerance])
    raised = bottom + np.array([0.0, 0.0, config.tolerance])
    contact = np.zeros(len(bottom), dtype=bool)
    supporters: list[str] = []
    for other, opose in others:
        if other.name == spec.name or is_marker(other):
            continue  # a marker occupies nothing, so it holds nothing up
        if opose.position[2] - other.shape.bounding_radius > zmin + config.tolerance:
            continue  # entirely above the object's bottom
        if np.hypot(*(np.array(opose.position[:2]) - pose.position[:2])) > \
                other.shape.bounding_radius + spec.shape.bounding_radius:
            continue  # entirely beside it (a refiner checks hundreds of placements among many bodies)
        qi = quat_conjugate(np.array(opose.quaternion))
        # a probe counts if it is inside the other body, or the point itself slightly penetrates it
        inside = other.shape.contains(quat_rotate(qi, probe - np.array(opose.position)), 1e-6)
        inside |= other.shape.contains(quat_rotate(qi, bottom - np.array(opose.position)), 1e-6)
        # ... but not if the body also extends above the point: then the point is beside it
        # (against a wall's side), not on top of it
        inside &= ~other.shape.contains(quat_rotate(qi, raised - np.array(opose.position)), 0.0)
        if np.any(inside):
            supporters.append(other.name)
            contact |= inside
    if not np.any(contact):
        gap = "nothing within %.1f mm below its bottom (z=%.4f)" % (1000 * config.tolerance, zmin)
        return SupportResult(False, f"{spec.name} would fall: {gap}")
    hull = _hull(bottom[contact, :2])
    com = np.array(pose.position[:2])
    margin = _inside_margin(hull, com)
    if margin < config.com_margin:
        return SupportResult(
            False,
            f"{spec.name} would tip: its centre of mass is {1000 * -margin:+.1f} mm outside the support "
            f"polygon of {sorted(supporters)}" if margin < 0 else
            f"{spec.name} would tip: its centre of mass is only {1000 * margin:.1f} mm inside the support polygon",
            tuple(sorted(supporters)))
    return SupportResult(True, f"{spec.name} rests on {', '.join(sorted(supporters))}", tuple(sorted(supporters)))
