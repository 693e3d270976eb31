"""Plan prefixes refinement could not get past: further top-k plans starting with one are skipped.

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
