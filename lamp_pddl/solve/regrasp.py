"""Regrasp reach: a fixed arm puts a body down where it can take it again.

A plan may put a body down only to take it again in another grasp: an expert Keva leg is stood
on end in the staging band, released, and grasped again from above to be carried to the
structure. Where it stands decides whether the second grasp can be reached at all, and none of
the placement's own checks (IK to place it, a motion, its predicted effects) sees that. On
expert Keva ``triple_pi_9`` a leg stood where the arm could place it but not reach over its top;
the top approach then failed IK on every sample (2811 failures, 29 s of the 120), and
backtracking to the placement has to pass the release and the retreat first.

So a placement whose body the plan lets go and grasps again (before anything else moves it)
looks ahead, as a drive looks ahead to the arm move after it (:mod:`~lamp_pddl.solve.reach`):
its targets from which arm IK reaches one of the later grasp's hand poses, collision-free with
the body where the target leaves it, go first; the others follow, in the sampler's order, only
after all of those (a short IK search may miss a solution, but a target put first that cannot
be taken again costs the whole backtrack: with only the first 24 targets checked, the others
came next, and a leg stood at the far edge again in expert Keva ``two_pi_6``). The grasp's
hand poses are samples of the holding regions the grasp step names (else of every holding
region of the pair, as :meth:`~lamp_pddl.solve.targets.TargetSampler._grasp_targets` does).

The look-ahead draws from its own random stream: where every candidate passes, the placement
tries exactly the samples it tried without it. Only for a fixed base: a mobile robot drives to
a body before it takes it, so where the body stands does not decide the reach.

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses its backend, cfg, view, gripper,
``_ahead_rng``, ``_body``, ``_region_atom``, ``_sample_relative``, ``_symmetries``, ``_links``
and ``_base_joints``).
"""
from __future__ import annotations

from typing import Iterable, Iterator

import numpy as np

from lamp_pddl.backend import IKConfig
from lamp_pddl.errors import BackendError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import WorldState


class RegraspReach:
    def _regrasp_after(self, plan: list, i: int, state: WorldState):
        """``(grasp step, holding regions)``: the first step after ``plan[i]`` that grasps the
        body held in ``state`` again, once a release let go of it (other bodies may be moved in
        between: this one stays where it was put); None when there is none, when the body is
        put elsewhere before it is let go, when nothing is held, or when the base can drive."""
        held = state.held.get(self.gripper)
        if held is None or self._base_joints():
            return None
        released = False
        for step in plan[i + 1:]:
            holding = [(self._body[a.objects[-1].name], kind) for kind, atoms in (("add", step.add_effects),
                                                                              ("del", step.delete_effects))
                       for a in atoms if a.predicate.name.startswith("holding_")]
            hand = []  # the hand's regions with the body this step adds
            for atom in sorted(step.add_effects, key=lambda a: a.pddl()):
                if len(atom.objects) != 2:
                    continue
                a, b = (self._body[o.name] for o in atom.objects)
                region = self._region_atom(atom.predicate.name, a, b)
                if region is None or held not in (a, b):
                    continue
                if a == self.gripper:
                    hand.append(region)
                elif not released and b == held:
                    return None  # carried on to another place before it is let go
            if not released:
                # let go: the holding relation goes, or (hand-written models) the hand's relation
                # to it becomes one of an open hand
                released = (held, "del") in holding or any(r.channel == 0 for r in hand)
                continue
            grips = [r for r in hand if r.channel == 1]
            if grips or (held, "add") in holding:
                if not grips:
                    types = tuple(self.view.objects[self.view.index(n)].type for n in (self.gripper, held))
                    grips = [r for r in self.view.model.regions.get(types, ()) if r.channel == 1]
                return (step, grips) if grips else None
        return None

    def _regrasp_first(self, poses: Iterable[Pose], state: WorldState, regrasp) -> Iterator[Pose]:
        """``poses`` (targets of the hand carrying the held body) with those from which the grasp
        of ``regrasp`` is reachable first; the others after all of them, in their order."""
        _, regions = regrasp
        held = state.held[self.gripper]
        grasp = self._links(state)[self.gripper].inverse() @ state.poses[held]
        rng = self._ahead_rng
        # hand poses relative to the body, in every equivalent turn of it (a plank's either end)
        turns = self._symmetries(held)
        ahead = [h @ rel.inverse() for r in regions
                 for rel in self._sample_relative(self.gripper, held, r, self.cfg.lookahead_targets, rng)
                 for h in turns]
        verdicts: dict[tuple, bool] = {}
        deferred: list[Pose] = []
        for pose in poses:
            put = pose @ grasp
            # spins of one sample leave the body at one place, the same reach: checked once
            key = tuple(int(v) for v in np.round(np.array(put.position) / self.cfg.regrasp_cell))
            if key not in verdicts:
                verdicts[key] = self._reaches_again(state, held, put, ahead, rng)
                self.backend.set_state(state)  # as the caller left it (not in a ``finally``: a
                # caller done with a pose leaves this generator suspended, then drops it)
            if verdicts[key]:
                yield pose
            else:
                deferred.append(pose)
        yield from deferred

    def _reaches_again(self, state: WorldState, held: str, put: Pose, ahead: list[Pose], rng) -> bool:
        """With ``held`` let go at ``put``, does arm IK reach one of the hand poses ``ahead``
        (relative to it) without the arm colliding?"""
        b = self.backend
        b.set_state(WorldState({**state.poses, held: put}, state.joints, {**state.held, self.gripper: None}))
        q0 = np.array(state.joints)
        for rel in ahead:
            try:
                q = b.inverse_kinematics(self.gripper, put @ rel, q_seed=q0,
                                         config=IKConfig(seed=int(rng.integers(0, 2**31 - 1)),
                                                         restarts=self.cfg.lookahead_restarts))
            except BackendError:
                continue
            if not b.config_collides(q):
                return True
        return False
