"""Where a mobile base should stand: drives that look ahead to the next arm move, and
whole-body reaches that keep what later steps need from the base.

A learned drive ("the base at the dining table") says nothing about *where* along the table the
base stops; the demos drove to where the next placement was in reach, but that is the next
action's business, and a base parked at the table's other end makes every following placement
fail (or need a whole-body reach that loses "at the table", which a later release relies on).
So a drive followed by an arm move tries first the base poses from which arm-only IK reaches one
of the move's own sampled targets that would give the move its effects with the base there. The
check is a few short IK solves per candidate, with no motion planning; a drive with no reaching
candidate falls back to the others, in their order. The move looked ahead to is the first one
that places something relative to a body that stays put (:meth:`MobileReach._look_ahead`): the
Dinner demos lower the carried bowl (a move relative to the base alone, reached from anywhere)
between the drive and the placement at the goal, and a lookahead to the lowering parked the base
where the goal was out of reach.

An arm move the arm cannot reach from where the base stands is a whole-body reach; where IK puts
the base is checked on the abstraction before any motion is planned. Drives away from where the
base stands (to leave a table, or to make room in front of it) sample their poses here too.

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses its backend, cfg, rng, stats, gripper,
``_plan_step``, ``_predicted_iter``, ``_with_base``, ``_base_seed``, ``_kept_base_seed``, ``_move``,
``_drive_joints``, ``accepted``, ``_holds``, ``_links`` and ``_base_joints``).
"""
from __future__ import annotations

from typing import Iterator

import numpy as np

from lamp_pddl.backend import IKConfig
from lamp_pddl.errors import BackendError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.motions import Segment


class MobileReach:
    def _ordered(self, step, state: WorldState, targets: list[Pose], kind: str, keep: set, then=None,
                 after=None, prefer: set = frozenset()) -> Iterator[Pose]:
        """``targets`` whose predicted effects hold, reaching drive poses first (see module doc);
        for an arm move, those that would also keep ``prefer`` first."""
        if kind != "drive" or after is None or not self._base_joints():
            then = then if kind == "move" else None
            if not prefer:
                yield from self._predicted_iter(step, state, targets, kind, keep, then=then)
                return
            # within the first lookahead_candidates predicted targets, those keeping ``prefer``
            # go first; further on, the order is the sampler's (looking through every target
            # would cost a classifier pass over all of them, and most steps take an early one)
            deferred: list[Pose] | None = []
            for pose, grade in self._graded_iter(step, state, targets, kind, keep, then=then, prefer=prefer):
                if deferred is not None and grade == 1 and len(deferred) < self.cfg.lookahead_candidates:
                    deferred.append(pose)
                    continue
                if deferred is not None and grade == 1:  # the window is full: the sampler's order from here
                    yield from deferred
                    deferred = None
                yield pose
            yield from deferred or ()
            return
        deferred: list[Pose] = []
        checked = 0
        ahead = self._next_targets(after, state)
        for pose in self._predicted_iter(step, state, targets, kind, keep):
            if checked >= self.cfg.lookahead_candidates:
                yield pose
                continue
            checked += 1
            if self._reaches_next(after, state, pose, ahead):
                yield pose
            else:
                deferred.append(pose)
        yield from deferred

    def _look_ahead(self, plan: list, i: int, state: WorldState):
        """The step a drive at ``plan[i]`` should look ahead to: the first later arm move that
        puts a body in a region of one that stays put, skipping moves relative to the robot or
        the held body alone; ``plan[i + 1]`` when a grasp, release or drive comes first."""
        held = state.held.get(self.gripper)
        for step in plan[i + 1:]:
            if any(a.predicate.name.startswith("holding_") for a in (*step.add_effects, *step.delete_effects)):
                break
            stays = False
            for atom in sorted(step.add_effects, key=lambda a: a.pddl()):
                if len(atom.objects) != 2:
                    continue
                a, b = (self._body[o.name] for o in atom.objects)
                if self._region_atom(atom.predicate.name, a, b) is None:
                    continue
                if self._is_base(a) and b not in (self.gripper, held):
                    return plan[i + 1]  # another drive
                stays = stays or self._stays(a, held) or self._stays(b, held)
            if stays:
                return step
        return plan[i + 1] if i + 1 < len(plan) else None

    def _base_leave_targets(self, state: WorldState, distance: tuple[float, float] = (0.4, 1.2),
                            turn: float = np.pi) -> list[Pose]:
        """Base poses 0.4-1.2 m (``distance``) from where it stands, backing away from what it
        faces, turned by up to ``turn`` (the demos drive off to anywhere; what must hold there is
        checked on each candidate)."""
        links = self._links(state)
        here = next(links[n] for n in links if n != self.gripper and n in self.view.vocabulary.index
                    and self._is_base(n))
        (x, y, _), q = here.position, here.quaternion
        yaw = float(np.arctan2(2 * (q[3] * q[2] + q[0] * q[1]), 1 - 2 * (q[1] ** 2 + q[2] ** 2)))
        out = []
        for _ in range(self.cfg.candidates):
            heading = yaw + np.pi + self.rng.uniform(-np.pi / 2, np.pi / 2)
            d = self.rng.uniform(*distance)
            facing = yaw + self.rng.uniform(-turn, turn)
            out.append(Pose((x + d * np.cos(heading), y + d * np.sin(heading), 0.0),
                            (0.0, 0.0, float(np.sin(facing / 2)), float(np.cos(facing / 2)))))
        return out

    def _next_targets(self, after, state: WorldState) -> list[Pose] | None:
        """``after``'s targets worth reaching: of up to ``lookahead_scan`` of them, spread over
        its candidate list (one sample's spins come together), those whose predicted effects
        hold but for the base's relations; None when ``after`` is no arm move. Placements
        relative to bodies that stay put do not depend on where the base stands."""
        kind, targets = self._plan_step(after, state, goal_first=bool(self.goal_poses))
        if kind != "move":
            return None
        spread = targets[:: max(1, len(targets) // self.cfg.lookahead_scan)][: self.cfg.lookahead_scan]
        # those giving the move its effects wherever the base stands (checked once; the
        # relations of the base are checked per drive pose, on these few)
        return list(self._predicted_iter(after, state, spread, "move", base_free=True))

    def _state_with_base(self, state: WorldState, pose: Pose) -> WorldState:
        """``state`` with the base at ``pose``, the arm as it is and the held object carried."""
        return self._at_joints(state, self._with_base(state.joints, pose))[0]

    def _at_joints(self, state: WorldState, q: np.ndarray) -> tuple[WorldState, dict[str, Pose]]:
        """``state`` with the robot at ``q`` and the held object carried (keeping its grasp), and
        the robot's links there."""
        links = self.backend.forward_kinematics(np.asarray(q, float))
        held = state.held.get(self.gripper)
        poses = dict(state.poses)
        if held:
            poses[held] = links[self.gripper] @ (self._links(state)[self.gripper].inverse() @ poses[held])
        return WorldState(poses, tuple(float(v) for v in q), state.held), links

    def _reaches_next(self, after, state: WorldState, pose: Pose, ahead: list[Pose] | None) -> bool:
        """Does arm-only IK from the base at ``pose`` reach one of ``ahead`` (``after``'s targets)
        that would give ``after`` its effects? True when there is nothing to look ahead to."""
        if not ahead:
            return True
        there = self._state_with_base(state, pose)
        b = self.backend
        arm = tuple(b.arm_joints)
        q0 = np.array(there.joints)
        if b.config_collides(q0):
            return False  # the drive itself would fail there
        # only targets that would give the move its effects with the base here: a target
        # relative to the base (the held can carried in front of it) is reached from anywhere
        reachable = list(self._predicted_iter(after, there, ahead, "move"))
        for target in reachable[: self.cfg.lookahead_targets]:
            try:
                b.inverse_kinematics(self.gripper, target, q_seed=q0,
                                     config=IKConfig(seed=int(self.rng.integers(0, 2**31 - 1)),
                                                     restarts=self.cfg.lookahead_restarts, active_joints=arm))
                return True
            except BackendError:
                continue
        return False

    def _reach_with_base(self, step, state: WorldState, targets: list[Pose], keep: set,
                         then: set | None = None, limit: int | None = None) -> Segment | None:
        """An arm move the arm cannot reach from where the base stands: whole-body IK chooses a
        base pose, the base drives there (the arm as it is, as in the demos), then the arm moves.

        A learned placement need not say where the base must be (the demos park at a counter
        in too many ways for a base-counter region), so the plan may have no drive before it;
        the rest-of-plan check after the step catches a drive that breaks a later step. With
        ``keep`` (base relations a later step needs), the base is first tried in those regions.
        """
        b = self.backend
        names = list(b.joint_names)
        arm_only = tuple(n for n in names if n not in self._base_joints())
        tried = 0
        for pose in self._predicted_iter(step, state, targets, "move", keep, base_free=True, then=then):
            if tried >= (limit or self.cfg.base_reach_candidates) or self._out_of_time():
                break
            tried += 1
            b.set_state(state)
            q = None
            # first the arm alone with the base where it keeps what later steps need (if they
            # need something of it) or where the demos stood, then the whole body from there
            stand = self._base_seed(state, pose, step)
            kept = self._kept_base_seed(state, keep, stand) if keep else None
            tries = ([(kept, arm_only)] if kept is not None else []) + [(stand, arm_only)]
            tries.append((tries[0][0], None))
            for seed, active in tries:
                if active is arm_only and not self._in_arm_reach(seed, pose):
                    self.stats.fail("beyond the arm's reach from the base")
                    continue  # from that base pose the arm alone cannot (the whole body may)
                try:
                    q = b.inverse_kinematics(self.gripper, pose, q_seed=seed,
                                             config=IKConfig(seed=int(self.rng.integers(0, 2**31 - 1)),
                                                             restarts=self.cfg.ik_restarts, active_joints=active))
                    break
                except BackendError as exc:
                    self.stats.fail(type(exc).__name__)
            if q is None:
                continue
            if not self._whole_body_holds(step, state, q, keep):
                self.stats.fail("whole-body pose loses what later steps need")
                continue
            drive = self._drive_joints(np.array([q[names.index(n)] for n in self._base_joints()]))
            arm = self._move(pose) if drive is not None else None
            if arm is not None and self.accepted(step, arm.states[-1], keep):
                return Segment(drive.states + arm.states, drive.links + arm.links)
            b.set_state(state)
        return None

    def _whole_body_holds(self, step, state: WorldState, q: np.ndarray, keep: set) -> bool:
        """Would the step's effects and ``keep`` hold with the robot at ``q`` (the held object
        carried along)? Checked on the abstraction alone, before any motion is planned: where
        whole-body IK puts the base decides base relations the placement itself cannot."""
        there, links = self._at_joints(state, q)
        return self._holds(step, self.view.abstract(there, links), keep)
