"""Goal poses as placement candidates: where the task wants a body is a sample worth trying first.

A structure or pose goal names a pose for each goal object (:func:`lamp_pddl.solve.goals.goal_configuration`).
The learned regions say only which relation a placement must make, and a relation is
often symmetric: a Keva pi's second leg "beside the first" is learned folded by the plank's
half-turn symmetry, so either side of the first leg is the same relation, and a refiner drawing
only from the region builds the pi's mirror image half the time; the goal check then finds two
of three slots empty. So a placement of a goal object is first offered at its goal pose, as
goal-directed TAMP samplers do (a goal pose is a sample of the goal stream): the candidate
still has to pass the same checks as every region sample (the step's predicted effects, IK,
collisions, a planned motion), so it is taken only where the learned model accepts it.

Two candidates per placement, both raised by ``lift`` (a slot's nominal pose touches the body
under it; the demonstrators released 1 mm above a support, which is what the learned regions
saw, and the goal check allows 1 cm):

* the goal pose itself (what the goal check measures), and
* the goal pose relative to the reference body where it stands now, if the reference is a goal
  object too (a leg placed 1 mm high carries the plank on it 1 mm up, rather than into it).

Each (step, state) is offered its goal candidates once (:meth:`GoalPoses._goal_offer`): when
the refiner backtracks to a step, the goal pose already led to a dead end from that state and
the region's samples get the retries. ``goal_poses`` and ``cfg`` come from the class this is
mixed into (:class:`~lamp_pddl.solve.refine.Refiner`).
"""
from __future__ import annotations

import numpy as np

from lamp_pddl.geometry import Pose, quat_angle
from lamp_pddl.scene import WorldState


class GoalPoses:
    def _goal_offer(self, step, state: WorldState) -> bool:
        """Should this try of ``step`` from ``state`` get the goal candidates? True once per pair."""
        if not self.goal_poses:
            return False
        key = (id(state), step.pddl())
        if key in self._goal_offered:
            return False
        self._goal_offered[key] = state  # kept alive, so that its id is not reused in this refinement
        return True

    def _goal_candidates(self, moved: str, reference: str, world: dict[str, Pose]) -> list[Pose]:
        """World poses of ``moved`` at its goal pose, absolute and relative to ``reference``
        where it stands now (module doc); none if ``moved`` has no goal pose."""
        goal = self.goal_poses.get(moved)
        if goal is None:
            return []
        out = [goal]
        ref_goal = self.goal_poses.get(reference)
        if ref_goal is not None and reference in world:
            # the reference stands in one of its equivalent frames (a plank laid half-turned looks
            # the same): the one nearest its goal orientation, or the relative pose is mirrored
            here = min((world[reference] @ h for h in self._symmetries(reference)),
                       key=lambda f: quat_angle(np.array(f.quaternion), np.array(ref_goal.quaternion)))
            relative = here @ (ref_goal.inverse() @ goal)
            if max(abs(x - y) for x, y in zip(relative.position, goal.position)) > 1e-4:
                out.append(relative)
        lift = self.cfg.goal_lift
        return [Pose((p.position[0], p.position[1], p.position[2] + lift), p.quaternion) for p in out]
