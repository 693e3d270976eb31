"""Side effects a refined step shows and the learned model does not: what the solver repairs.

A learned action states what its demos changed, and a plan relies on that; when a refined step
loses something the rest of the plan still needs, and no sample of it keeps that, the action
has a side effect the demos never showed, such as a drive that leaves a can out of reach, or
an approach that takes the hand away from a block it was at. These methods decide when such a
loss is the action's (it lifts to a reset of the action, :mod:`lamp_pddl.solve.repair`) rather
than an unlucky sample, and record it in the refiner's ``observed`` for the solver to repair
the action and replan.

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses its backend, view, gripper,
``observed``, ``_body``, ``_named``, ``_holds``, ``_links``, ``_ordered``, ``_plan_step``,
``_predicted_iter``, ``_predicted_worlds``, ``_drive`` and ``_out_of_time``).
"""
from __future__ import annotations

from lamp_pddl.geometry import Pose
from lamp_pddl.learn.objects import MOVABLE
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.motions import Segment
from lamp_pddl.solve.repair import liftable


class SideEffects:
    def _drive_losing(self, step, state: WorldState, targets: list[Pose], keep: set, after=None) -> Segment | None:
        """A drive realising the step's own effects (the paper's acceptance) but losing some of
        ``keep``: taken only when every lost atom lifts to a reset of the action
        (:mod:`lamp_pddl.solve.repair`), recorded in ``observed`` for the solver to repair and
        replan with; resampling cannot keep what no base pose keeps."""
        bodies = [self._body[o.name] for o in step.objects]
        if self._keep_reachable(step, state, keep):
            return None  # some base pose would do it: the model is not wrong, this try was unlucky
        held = state.held.get(self.gripper)
        poses = list(self._ordered(step, state, targets, "drive", set(), after=after))
        # a pose whose predicted loss (the base moved there, no motion) does not lift cannot be
        # taken whatever the motion: skip it before planning one (a Cafe drive tried all 86
        # candidates, 6 s, to learn that)
        predicted = self.view.abstract_many(self._predicted_worlds(state, poses, "drive"))
        for pose, guess in zip(poses, predicted):
            if liftable(bodies, set(keep) - guess, held) is None:
                continue
            if self._out_of_time():
                return None
            seg = self._drive(pose)
            atoms = self.view.abstract(seg.states[-1], seg.links[-1]) if seg is not None else None
            if atoms is not None and self._holds(step, atoms):
                items = liftable(bodies, set(keep) - atoms, held)
                if items is not None:
                    self.observed = (step, items)
                    return seg
            self.backend.set_state(state)
        return None

    def _hand_left(self, step, before: WorldState, seg: Segment, later: set):
        """``(step, items)`` for the solver to repair when the step moved the hand away from
        bodies the step does not name, and the rest of the plan needed the hand still there.

        The hand cannot be at two bodies at once, but a learned approach names only the body it
        goes to: in the demos no other body was at the hand. A plan then approaches one block,
        then another, and grasps the first, "still at the hand"; the divergence replans from
        where the hand really is, and the next plan does the same the other way round (a
        learned flat_stack_4 Jenga solve alternated between two blocks for its last 80 s).
        Only the hand's relations to movable bodies lift
        (:func:`~lamp_pddl.solve.repair.liftable` with the gripper as the step's body): a base
        relation lost in a placement may be the whole-body reach's doing, not the action's, and
        a region of the hand over a table is large and overlaps others, so leaving it depends on
        where the step went. Lifted in Cafe ("an approach to a can takes the hand off every
        other table"), it made the next plans put the arm back over a table first, and two 8-can
        tasks solved before ran out of time."""
        was = set(self.view.abstract(before, self._links(before)))
        now = set(self.view.abstract(seg.states[-1], seg.links[-1]))
        lost = (set(later) & was) - now - self._named(step.delete_effects)
        objs = self.view.objects
        if not lost or any(len(a[1]) != 2 or a[1][0] != self.gripper or objs[self.view.index(a[1][1])].role != MOVABLE
                           for a in lost):
            return None
        items = liftable([self._body[o.name] for o in step.objects], lost, before.held.get(self.gripper))
        return (step, items) if items is not None else None

    def _keep_reachable(self, step, state: WorldState, keep: set, rounds: int = 4) -> bool:
        """Does some base pose (collisions aside) give the step's effects and keep ``keep``?

        Fresh rounds of the drive's candidates (from the step's regions and the kept ones) are
        checked by the abstraction alone; a reset is lifted only when none passes, so that one
        unlucky round does not teach the solver a side effect the action does not have."""
        for _ in range(rounds):
            kind, targets = self._plan_step(step, state, keep)
            if kind == "drive" and next(self._predicted_iter(step, state, targets, "drive", keep), None) is not None:
                return True
        return False
