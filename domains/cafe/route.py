"""Base routes around axis-aligned furniture: shortest paths on a visibility graph.

A drive is cheapest as a few straight legs: each leg is then a straight line in (x, y, yaw),
which the backend checks state by state without sampling. The graph's nodes are the corners of
every footprint grown by ``clearance`` (plus a small margin); two nodes are joined when the
segment between them crosses no grown footprint. A footprint that contains the start or the
goal (a base parked close to a table) is ignored for the legs leaving or reaching that point.
The backend still plans every leg, so a leg that does collide (an arm sticking out) falls
back to its sampling planner.
"""
from __future__ import annotations

import heapq

import numpy as np

MARGIN = 0.05


def _crosses(a: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    """Does segment a-b pass through the open box (lo, hi)? (Liang-Barsky clipping)"""
    d = b - a
    t0, t1 = 0.0, 1.0
    for k in range(2):
        if abs(d[k]) < 1e-12:
            if not lo[k] < a[k] < hi[k]:
                return False
            continue
        ta, tb = (lo[k] - a[k]) / d[k], (hi[k] - a[k]) / d[k]
        t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
        if t0 >= t1:
            return False
    return True


def _inside(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    return bool(np.all(p > lo) and np.all(p < hi))


def route(start, goal, footprints: list[tuple[np.ndarray, np.ndarray]], clearance: float,
          bounds: tuple[np.ndarray, np.ndarray]) -> list[np.ndarray]:
    """(x, y) waypoints from ``start`` to ``goal`` (both included) around ``footprints``.

    ``footprints`` are (centre, half size) rectangles; ``bounds`` the (lo, hi) corners the base
    may use. Returns just ``[start, goal]`` when no route is found (the planner then samples).
    """
    s, g = np.asarray(start, float)[:2], np.asarray(goal, float)[:2]
    boxes = [(np.asarray(c) - np.asarray(h) - clearance, np.asarray(c) + np.asarray(h) + clearance)
             for c, h in footprints]
    nodes = [s, g]
    for lo, hi in boxes:
        for cx in (lo[0] - MARGIN, hi[0] + MARGIN):
            for cy in (lo[1] - MARGIN, hi[1] + MARGIN):
                p = np.array([cx, cy])
                if np.all(p >= bounds[0]) and np.all(p <= bounds[1]) and not any(_inside(p, *b) for b in boxes):
                    nodes.append(p)
    near = {i: {k for k, b in enumerate(boxes) if _inside(p, *b)} for i, p in ((0, s), (1, g))}

    def free(i: int, j: int) -> bool:
        skip = near.get(i, set()) | near.get(j, set())
        return not any(_crosses(nodes[i], nodes[j], *b) for k, b in enumerate(boxes) if k not in skip)

    dist = {0: 0.0}
    prev: dict[int, int] = {}
    heap = [(0.0, 0)]
    done: set[int] = set()
    while heap:
        d, i = heapq.heappop(heap)
        if i in done:
            continue
        done.add(i)
        if i == 1:
            break
        for j in range(len(nodes)):
            if j in done or j == i:
                continue
            nd = d + float(np.linalg.norm(nodes[j] - nodes[i]))
            if nd < dist.get(j, np.inf) and free(i, j):
                dist[j] = nd
                prev[j] = i
                heapq.heappush(heap, (nd, j))
    if 1 not in done:
        return [s, g]
    path, k = [1], 1
    while k != 0:
        k = prev[k]
        path.append(k)
    return [nodes[k] for k in reversed(path)]
