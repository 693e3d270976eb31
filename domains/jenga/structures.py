"""Jenga structures from composable placement primitives (see ``keva.structures``).

A block's local x is its length 0.152, y its width 0.051, z its height 0.030. Slots are
block poses relative to the structure's anchor (origin on the table top, z up), in building
order. Primitives: :func:`flat` (lying on its 0.152 x 0.051 face, length along ``yaw``) and
:func:`on_end` (standing on its 0.051 x 0.030 end, wide face looking along ``yaw``).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from lamp_pddl.geometry import Pose

from lamp_pddl.domains.keva.structures import UP, _axes, _h, frame, place

BL, BW, BH = 0.152, 0.051, 0.030
"""Block length, width and height (m)."""
PITCH = BW + 0.001
"""Centre distance of blocks side by side in a tower layer (a layer is 3 blocks wide)."""
LEG_X = BL / 2 - BH / 2 - 0.004
"""Arch legs stand this far from the centre of the block across them."""


def flat(x: float, y: float, base: float, yaw: float = 0.0) -> Pose:
    return Pose((x, y, base + BH / 2), frame(yaw=yaw).quaternion)


def on_end(x: float, y: float, base: float, yaw: float = 0.0) -> Pose:
    z = _h(yaw)
    return Pose((x, y, base + BL / 2), _axes(UP, np.cross(z, UP), z))


ARCH_HEIGHT = BL + BH


def arch(f: Pose) -> list[Pose]:
    """Two blocks on end and one lying across them (a pi), along ``f``'s x."""
    return place(f, [on_end(-LEG_X, 0.0, 0.0, np.pi), on_end(LEG_X, 0.0, 0.0, 0.0), flat(0.0, 0.0, BL)])


def stacked_arches(f: Pose, n: int) -> list[Pose]:
    return [p for k in range(n) for p in arch(f @ frame(z=k * ARCH_HEIGHT))]


def layer(f: Pose, n: int = 3) -> list[Pose]:
    """``n`` flat blocks side by side along ``f``'s y, lengths along its x."""
    return [f @ flat(0.0, (k - (n - 1) / 2) * PITCH, 0.0) for k in range(n)]


def jenga_tower(f: Pose, layers: int) -> list[Pose]:
    """Layers of three blocks, each layer crosswise to the one below."""
    return [p for k in range(layers) for p in layer(f @ frame(z=k * BH, yaw=(k % 2) * np.pi / 2))]


def wall(f: Pose, long: int, courses: int | None = None, gap: float = 0.002) -> list[Pose]:
    """A stepped running-bond wall: courses of flat blocks end to end along ``f``'s x, each
    one block shorter than the one below, every block over a joint."""
    out = []
    for k in range(courses or long):
        n = long - k
        out += [f @ flat((i - (n - 1) / 2) * (BL + gap), 0.0, k * BH) for i in range(n)]
    return out


def stack_bond(f: Pose, courses: int, n: int, gap: float = 0.002) -> list[Pose]:
    """A stack-bond wall: ``courses`` identical courses of ``n`` blocks end to end."""
    return [f @ flat((i - (n - 1) / 2) * (BL + gap), 0.0, k * BH) for k in range(courses) for i in range(n)]


def pyramid(f: Pose, base: int = 3, gap: float = 0.004) -> list[Pose]:
    """Rows of parallel flat blocks, each row one block narrower, centred on the one below."""
    return [f @ flat(0.0, (i - (n - 1) / 2) * (BW + gap), k * BH)
            for k, n in enumerate(range(base, 0, -1)) for i in range(n)]


def ring_of_arches(f: Pose, n: int, apothem: float) -> list[Pose]:
    return [p for k in range(n) for a in [2 * np.pi * k / n]
            for p in arch(f @ frame(apothem * np.cos(a), apothem * np.sin(a), yaw=a + np.pi / 2))]


def flat_stack(f: Pose, n: int, turn: float = 0.0) -> list[Pose]:
    return [f @ flat(0.0, 0.0, k * BH, k * turn) for k in range(n)]


TEST_STRUCTURES: dict[str, tuple[Callable[[Pose], list[Pose]], str]] = {
    "arch_3": (arch, "an arch: two blocks on end and one across them"),
    "two_arches_6": (lambda f: arch(f @ frame(y=-0.07)) + arch(f @ frame(y=0.07)), "two arches side by side"),
    "stacked_arches_6": (lambda f: stacked_arches(f, 2), "two arches stacked"),
    "arch_row_9": (lambda f: [p for x in (-0.17, 0.0, 0.17) for p in arch(f @ frame(x, yaw=np.pi / 2))],
                   "three arches in a row"),
    "stonehenge_18": (lambda f: ring_of_arches(f, 6, 0.16), "six arches in a ring"),
    "jenga_tower_6": (lambda f: jenga_tower(f, 2), "a jenga tower of two layers of three"),
    "jenga_tower_12": (lambda f: jenga_tower(f, 4), "a jenga tower of four layers of three"),
    "jenga_tower_18": (lambda f: jenga_tower(f, 6), "a jenga tower of six layers of three"),
    "jenga_tower_24": (lambda f: jenga_tower(f, 8), "a jenga tower of eight layers of three"),
    "wall_6": (lambda f: wall(f, 3), "a stepped running-bond wall, 3-2-1"),
    "stack_bond_wall_9": (lambda f: stack_bond(f, 3, 3), "a wall of three courses of three blocks"),
    "pyramid_6": (pyramid, "a pyramid of parallel blocks, 3-2-1"),
    "flat_stack_4": (lambda f: flat_stack(f, 4), "four blocks stacked flat"),
    "cross_stack_6": (lambda f: flat_stack(f, 6, np.pi / 2), "six blocks stacked flat, alternately crossed"),
    "arch_on_tower_9": (lambda f: jenga_tower(f, 2) + arch(f @ frame(z=2 * BH, yaw=np.pi / 2)),
                        "an arch on a two-layer jenga tower"),
}
