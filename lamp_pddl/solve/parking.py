"""Drives no base pose can realise: a region about a body that never moves, every sample of
which puts the base into the scenery.

The hand-written Jenga model has base relations "the marker ahead, the base facing along one of
its axes", from both sides of a structure (:mod:`lamp_pddl.domains.jenga.end_slots`). Where the
marker stands near a table's edge, one of them asks the base to stand inside the table: every
sample collides, whatever earlier steps did, because the reference never moves and what a base
meets on the floor is scenery (movable bodies lie on it). Backtracking over earlier samples
cannot help, yet the refiner tried one such drive 248 times in an arch solve (23 s of its 105)
and another 643 times (86 s) on the arch on a tower. After :data:`PARKED_OUT_TRIES` tries of a
ground drive whose every candidate (at least :data:`MIN_CANDIDATES`) collided, the refiner
reports the step as blocked (:mod:`lamp_pddl.solve.blocked`): the solver plans again from where
the drive was to start, and leaves that ground step out for the rest of the solve.

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses its ``view``, ``_body``, ``_is_base`` and
``_region_atom``).
"""
from __future__ import annotations

from lamp_pddl.learn.objects import STATIC

PARKED_OUT_TRIES = 2
"""Tries of one ground drive, every candidate colliding, before it is blocked."""
MIN_CANDIDATES = 8
"""A try with fewer candidates says too little to block a step."""
COLLIDED = "base pose in collision"
"""The failure :meth:`~lamp_pddl.solve.motions.Motions._drive_joints` records."""


class ParkingCheck:
    _parked_out: dict[str, int]
    """Ground drive (PDDL) -> tries whose every candidate collided."""

    def _about_fixed_bodies(self, step) -> bool:
        """Does every base relation the drive reaches relate the base to a body that never moves?"""
        refs = [self._body[a.objects[1].name] for a in step.add_effects if len(a.objects) == 2
                and not a.predicate.name.startswith(("free_", "holding_")) and not a.predicate.name.endswith("_0")]
        objects = self.view.objects
        return bool(refs) and all(objects[self.view.index(b)].role == STATIC for b in refs)

    def _keeps_base_region(self, keep: set, held: str | None) -> bool:
        """Must the drive keep the base in a region of another body (its candidates then include
        poses for that, as :meth:`~lamp_pddl.solve.targets.TargetSampler._plan_step` makes them)?"""
        return any(len(args) == 2 and self._is_base(args[0]) and args[1] not in (self.gripper, held)
                   and self._region_atom(name, *args) is not None for name, args in keep)

    def _parked_out_now(self, step, n_candidates: int, collided: int) -> bool:
        """Record one try of a drive: True when the step is now known to be unrealisable."""
        if n_candidates < MIN_CANDIDATES or collided < n_candidates or not self._about_fixed_bodies(step):
            return False
        key = step.pddl()
        self._parked_out[key] = self._parked_out.get(key, 0) + 1
        return self._parked_out[key] >= PARKED_OUT_TRIES
