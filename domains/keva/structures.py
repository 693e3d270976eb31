"""Keva structures from a few composable placement primitives.

A structure is a list of plank poses (slots) relative to its anchor, in building order (every
plank rests only on planks listed before it, or on the table). The anchor frame has its
origin on the table top, z up. Orientation primitives (a plank's local x is its length
0.117, y its width 0.023, z its thickness 0.0078):

* :func:`flat` -- lying on its 0.117 x 0.023 face, length along ``yaw``;
* :func:`on_end` -- standing on its 0.023 x 0.0078 end, wide face towards ``yaw``
  (local z = that horizontal direction, local x up);
* :func:`on_edge` -- standing on its long 0.117 x 0.0078 edge, length along ``yaw``
  (local y up).

Builders (:func:`pi`, :func:`stacked_pi`, :func:`flat_tower`, ...) take a frame (a
:class:`Pose` relative to the anchor) and return slot poses in the anchor frame, so larger
structures are compositions of smaller ones (a pi tower is two pis and a pi on top of them).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from lamp_pddl.geometry import Pose, matrix_to_quat

L, W, T = 0.117, 0.023, 0.0078
"""Plank length, width and thickness (m)."""
LEG_X = 0.05
"""Leg centres of a pi sit this far from the cross plank's centre (its ends are at L/2)."""
LAYER_GAP = 0.04
"""Half the distance between the two parallel planks of a flat-tower layer."""


def frame(x: float = 0.0, y: float = 0.0, z: float = 0.0, yaw: float = 0.0) -> Pose:
    return Pose((float(x), float(y), float(z)), (0.0, 0.0, float(np.sin(yaw / 2)), float(np.cos(yaw / 2))))


def _axes(x_axis, y_axis, z_axis) -> tuple[float, ...]:
    return tuple(matrix_to_quat(np.stack([x_axis, y_axis, z_axis], axis=1)).tolist())


def _h(yaw: float) -> np.ndarray:
    return np.array([np.cos(yaw), np.sin(yaw), 0.0])


UP = np.array([0.0, 0.0, 1.0])


def flat(x: float, y: float, base: float, yaw: float = 0.0) -> Pose:
    """A plank lying flat, its bottom at height ``base``."""
    return Pose((x, y, base + T / 2), frame(yaw=yaw).quaternion)


def on_end(x: float, y: float, base: float, yaw: float = 0.0) -> Pose:
    """A plank standing on its end, its wide face looking along ``yaw``."""
    z = _h(yaw)
    return Pose((x, y, base + L / 2), _axes(UP, np.cross(z, UP), z))


def on_edge(x: float, y: float, base: float, yaw: float = 0.0) -> Pose:
    """A plank standing on its long edge, its length along ``yaw``."""
    x_axis = _h(yaw)
    return Pose((x, y, base + W / 2), _axes(x_axis, UP, np.cross(x_axis, UP)))


def place(f: Pose, poses: list[Pose]) -> list[Pose]:
    return [f @ p for p in poses]


# ---------------------------------------------------------------------------- builders
def pi_height(legs: str = "end") -> float:
    return (L if legs == "end" else W) + T


def pi_legs(f: Pose, legs: str = "end") -> list[Pose]:
    """The two uprights of a pi whose cross plank runs along ``f``'s x."""
    if legs == "end":
        return place(f, [on_end(-LEG_X, 0.0, 0.0, np.pi), on_end(LEG_X, 0.0, 0.0, 0.0)])
    return place(f, [on_edge(-LEG_X, 0.0, 0.0, np.pi / 2), on_edge(LEG_X, 0.0, 0.0, np.pi / 2)])


def pi(f: Pose, legs: str = "end") -> list[Pose]:
    """Two uprights and a plank lying across them."""
    return pi_legs(f, legs) + place(f, [flat(0.0, 0.0, pi_height(legs) - T)])


def stacked_pi(f: Pose, n: int, legs: str = "end") -> list[Pose]:
    """``n`` pis, each standing on the cross plank of the one below."""
    return [p for k in range(n) for p in pi(f @ frame(z=k * pi_height(legs)), legs)]


def twin_stacked_pi(f: Pose, n: int, spacing: float = 0.1) -> list[Pose]:
    """Two stacks of ``n`` pis side by side, built layer by layer (a robot arm reaching one
    stack never has to reach over a finished other one)."""
    return [p for k in range(n) for y in (-spacing / 2, spacing / 2)
            for p in pi(f @ frame(y=y, z=k * pi_height()))]


def pi_tower(f: Pose) -> list[Pose]:
    """Two parallel pis, and a pi whose legs stand on their cross planks (9 planks)."""
    lower = pi(f @ frame(-LEG_X, yaw=np.pi / 2)) + pi(f @ frame(LEG_X, yaw=np.pi / 2))
    return lower + pi(f @ frame(z=pi_height()))


def flat_layer(f: Pose, gap: float = LAYER_GAP) -> list[Pose]:
    """Two parallel flat planks along ``f``'s x, ``2 * gap`` apart."""
    return place(f, [flat(0.0, -gap, 0.0), flat(0.0, gap, 0.0)])


def flat_tower(f: Pose, layers: int, first_yaw: float = 0.0) -> list[Pose]:
    """Layers of two parallel planks, each layer turned 90 degrees from the one below."""
    return [p for k in range(layers)
            for p in flat_layer(f @ frame(z=k * T, yaw=first_yaw + (k % 2) * np.pi / 2))]


def three_towers(f: Pose, base_layers: int = 4, top_layers: int = 3, spread: float = 0.07) -> list[Pose]:
    """Two flat towers, a layer bridging them, and a third tower on the bridge."""
    first = 0.0 if base_layers % 2 == 0 else np.pi / 2  # top layer of each base tower runs along y
    towers = [flat_tower(f @ frame(x, yaw=first), base_layers) for x in (-spread, spread)]
    out = [p for k in range(base_layers) for tower in towers for p in tower[2 * k:2 * k + 2]]  # layer by layer
    out += flat_layer(f @ frame(z=base_layers * T))
    return out + flat_tower(f @ frame(z=(base_layers + 1) * T), top_layers, np.pi / 2)


def flat_stack(f: Pose, n: int, turn: float = 0.0) -> list[Pose]:
    """``n`` planks lying flat on each other, each turned ``turn`` from the one below."""
    return [f @ flat(0.0, 0.0, k * T, k * turn) for k in range(n)]


def row(f: Pose, n: int, gap: float = 0.002) -> list[Pose]:
    """``n`` flat planks side by side (along ``f``'s y)."""
    pitch = W + gap
    return [f @ flat(0.0, (k - (n - 1) / 2) * pitch, 0.0) for k in range(n)]


def ring_of_pis(f: Pose, n: int, apothem: float) -> list[Pose]:
    """``n`` pis on a regular polygon, cross planks tangent (a stonehenge)."""
    return [p for k in range(n) for a in [2 * np.pi * k / n]
            for p in pi(f @ frame(apothem * np.cos(a), apothem * np.sin(a), yaw=a + np.pi / 2))]


def house_2d(f: Pose, gap: float = 0.003) -> list[Pose]:
    """A house outline lying on the table: floor, two walls, ceiling and a pitched roof."""
    s = L / 2 + W / 2 + gap  # wall and floor centres from the house centre
    out = place(f, [flat(0.0, -s, 0.0), flat(-s, 0.0, 0.0, np.pi / 2), flat(s, 0.0, 0.0, np.pi / 2),
                    flat(0.0, s, 0.0)])
    # roof planks at 45 degrees, meeting (with a gap) over the house centre; each one's lower
    # edge clears the ceiling's outer top corner by ``gap``
    c45 = np.cos(np.pi / 4)
    cx = -((L / 2 + W / 2) * c45 + gap / 2)
    corner = np.array([-L / 2, s + W / 2])
    cy = corner[1] - (corner[0] - cx) + (W / 2 + gap) / c45
    out += place(f, [flat(float(cx), float(cy), 0.0, np.pi / 4), flat(float(-cx), float(cy), 0.0, -np.pi / 4)])
    return out


def fort(f: Pose) -> list[Pose]:
    """Four planks flat on the table in two parallel pairs, and one plank across each pair."""
    pairs = [frame(0.0, -0.07), frame(0.0, 0.07)]
    base = [p for g in pairs for p in flat_layer(f @ g @ frame(yaw=np.pi / 2), 0.035)]
    return base + [f @ g @ flat(0.0, 0.0, T) for g in pairs]


# ---------------------------------------------------------------------------- test structures
TEST_STRUCTURES: dict[str, tuple[Callable[[Pose], list[Pose]], str]] = {
    "single_pi_3": (lambda f: pi(f), "a pi: two planks on end and one across them"),
    "edge_pi_3": (lambda f: pi(f, "edge"), "a pi on edge: two planks on their long edge and one across"),
    "two_pi_6": (lambda f: pi(f @ frame(y=-0.05)) + pi(f @ frame(y=0.05)), "two pis side by side"),
    "two_edge_pi_6": (lambda f: [p for x in (-0.075, 0.075) for p in pi(f @ frame(x, yaw=np.pi / 2), "edge")],
                    "two pis on edge side by side"),
    "triple_pi_6": (lambda f: stacked_pi(f, 2), "two pis stacked"),
    "triple_pi_9": (lambda f: stacked_pi(f, 3), "three pis stacked"),
    "pi_tower_9": (pi_tower, "two pis with a pi standing on their cross planks"),
    "twin_stacked_pi_30": (lambda f: twin_stacked_pi(f, 5), "two towers of five stacked pis"),
    "stonehenge_18": (lambda f: ring_of_pis(f, 6, 0.15), "six pis in a ring"),
    "flat_tower_6": (lambda f: flat_tower(f, 3), "three crosswise layers of two flat planks"),
    "flat_tower_24": (lambda f: flat_tower(f, 12), "twelve crosswise layers of two flat planks"),
    "three_towers_24": (lambda f: three_towers(f, 4, 3), "two flat towers bridged, a third tower on the bridge"),
    "flat_three_towers_12": (lambda f: [p for x in (-0.135, 0.0, 0.135) for p in flat_tower(f @ frame(x), 2)],
                             "three flat towers of two layers in a row"),
    "house_2d_6": (house_2d, "a house outline lying on the table"),
    "flat_stack_5": (lambda f: flat_stack(f, 5), "five planks stacked flat"),
    "cross_stack_6": (lambda f: flat_stack(f, 6, np.pi / 2), "six planks stacked flat, alternately crossed"),
    "row_4": (lambda f: row(f, 4), "four planks side by side"),
    "fort_6": (fort, "two pairs of planks with a plank across each pair"),
}
