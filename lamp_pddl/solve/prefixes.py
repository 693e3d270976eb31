"""Refinements already failed: further top-k plans with a failed prefix, and repeated replans, are skipped.

Top-k plans from one state often differ only after a step that refinement cannot realise. A
learned Dinner model (seed 1, 200 demos) planned ``dinner_b1g1_l0`` with six plans that began
with the same ten ground steps; each stalled on the tenth (the glass put down by the bowl's goal
location), for 28.7, 21.3, 16.7, 11.9, 8.6 and 6.1 s: 85 s of the 120. The next plan, which
differed from its first step, was refined in 2.1 s, after the time had nearly run out.

Refining the same prefix again is the same search from the same start with fresh samples, so
one more try is worth it (samples are luck), and after ``limit`` failed tries the plans
starting with that prefix are skipped. Only refinements that failed on their own are recorded:
not one that diverged (the solver replanned from what the world became) or whose next step was
blocked (:mod:`lamp_pddl.solve.blocked`), and not one cut off by the deadline.

Replans repeat too (:class:`RepeatedReplans`): a step that diverges replans from the abstraction
of what the world became, and when the replan diverges again into an abstractly equal state, the
loop goes on until ``max_replans``. Learned Keva ``pi_tower_9`` (seed 0, 200 demos) replanned 14
times within one top-level plan, 12 of them from one abstract state, each plan diverging at its
second or third step; refusing only the same plan again saved nothing (the planner returned
near-equal plans, 35 or 36 steps, 8-13 s each). So a top-level refinement replans from one
abstract state at most ``limit`` times: twice, for the luck of fresh samples.
"""
from __future__ import annotations


class FailedPrefixes:
    def __init__(self, limit: int = 2):
        self.limit = limit
        self._failures: dict[tuple[str, ...], int] = {}

    def record(self, steps: tuple[str, ...], reached: int) -> None:
        """A refinement of ``steps`` (ground actions as PDDL) failed without passing step ``reached``."""
        key = tuple(steps[:reached + 1])
        self._failures[key] = self._failures.get(key, 0) + 1

    def exhausted(self, steps: tuple[str, ...]) -> bool:
        """Does ``steps`` begin with a prefix that failed ``limit`` times?"""
        return any(n >= self.limit and tuple(steps[:len(key)]) == key for key, n in self._failures.items())


class RepeatedReplans:
    """How often a top-level refinement replanned from each abstract state; at most ``limit`` times."""

    def __init__(self, limit: int = 2):
        self.limit = limit
        self._counts: dict = {}

    def admit(self, start) -> bool:
        """Replan from ``start`` again? Counts the replan. ``start`` is any hashable naming the
        abstract state (the solver adds how many repairs the model has: a repaired action
        predicts more, so the same state plans differently)."""
        n = self._counts.get(start, 0)
        if n >= self.limit:
            return False
        self._counts[start] = n + 1
        return True
