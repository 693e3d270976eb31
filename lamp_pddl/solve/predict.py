"""Would a candidate target give a plan step its effects? Checked on the abstraction, no motion.

The paper's interpreter for an action is the intersection of its effect relations' regions; the
refiner samples one region and keeps the candidates whose predicted world (the gripper or base
moved there, the held body carried along) shows every effect on the moved bodies. A refiner
checks hundreds of candidates per step (a Keva cross plank's 1152 spins and placements), and the
learned classifiers are vectorised over steps, so candidates are checked in batches, one
classifier pass each (:meth:`~lamp_pddl.solve.abstraction.TaskView.abstract_many`): a plank
across two legs went from 12 s of checks per try to 0.5 s.

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses its view, gripper, ``_links``,
``_named``, ``_base_moved`` and ``_then``).
"""
from __future__ import annotations

from typing import Iterator

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import WorldState
from lamp_pddl.support import check_support


class EffectPredictor:
    def _predicted(self, step, state: WorldState, pose: Pose, kind: str, keep: set = frozenset(),
                   base_free: bool = False, then=None) -> bool:
        """Would the step's effects on the moved bodies hold with the gripper (or base) at ``pose``?
        (:meth:`_predicted_many` of one pose.)"""
        return self._predicted_many(step, state, [pose], kind, keep, base_free, then)[0]

    def _predicted_many(self, step, state: WorldState, targets: list[Pose], kind: str, keep: set = frozenset(),
                        base_free: bool = False, then=None) -> list[bool]:
        """Per target: would the step's effects on the moved bodies hold with the gripper (or
        base) there? (:meth:`_predicted_grades` > 0.)"""
        return [g > 0 for g in self._predicted_grades(step, state, targets, kind, keep, base_free, then)]

    def _predicted_grades(self, step, state: WorldState, targets: list[Pose], kind: str, keep: set = frozenset(),
                          base_free: bool = False, then=None, prefer: set = frozenset()) -> list[int]:
        """Per target: 0 if the step's effects on the moved bodies would not hold with the
        gripper (or base) there, 1 if they would, 2 if ``prefer`` would hold as well (from the
        same classifier pass).

        The paper's interpreter for an action is the intersection of its effect relations'
        regions; sampling one region and checking the others on the predicted poses (no IK, no
        motion) keeps only candidates in that intersection. ``base_free``: the base may still
        move (whole-body reach), so relations of the base are not predicted. ``then``: the add
        effects of a release right after this step (None: no release follows), checked with the
        hand emptied (the release moves nothing, so where the placement leaves the hand is where
        its effects must hold: the open hand "at the table" as well as "at the can"); the held
        body must also rest there (:func:`~lamp_pddl.support.check_support`, the criterion
        every backend's release applies). A learned region's mixture reaches past a surface's
        edge: a Cafe can placed "on the counter" beyond it was accepted by the classifier, and
        its release failed, then the placement was resampled, for a quarter of the solve.
        """
        base_links = dict(self._links(state))
        held = state.held.get(self.gripper)
        worlds = self._predicted_worlds(state, targets, kind, base_links)
        moved = {n for n in base_links if n in self.view.vocabulary.index} | ({held} if held else set())
        skip = {n for n in base_links if n != self.gripper} if base_free else set()

        def checked(xs):
            return {a for a in xs if set(a[1]) & moved and not set(a[1]) & skip}

        add, dele = checked(self._named(step.add_effects)), checked(self._named(step.delete_effects))
        need, extra = add | checked(keep), checked(prefer)
        predicted = self.view.abstract_many(worlds)
        out = [need <= atoms and not (dele & atoms) for atoms in predicted]
        if then is not None and held:
            after = checked(then)
            ask = [k for k, ok in enumerate(out) if ok]
            if after:
                released = self.view.abstract_many(
                    [(WorldState(worlds[k][0].poses, state.joints, {**state.held, self.gripper: None}), worlds[k][1])
                     for k in ask])
            else:
                released = [after] * len(ask)
            spec, others = self._support_of(held, state)  # only the held body moves between candidates
            for k, atoms in zip(ask, released):
                out[k] = after <= atoms and check_support(spec, worlds[k][0].poses[held], others).supported
            self._then[0] += len(ask)
            self._then[1] += sum(out[k] for k in ask)
        return [(2 if extra and extra <= atoms else 1) if ok else 0 for ok, atoms in zip(out, predicted)]

    def _support_of(self, held: str, state: WorldState) -> tuple:
        """``(held's spec, the bodies it may rest on in state)`` for :func:`check_support`."""
        scene = self.view.scene
        others = [(f.spec, f.pose) for f in scene.fixed]
        others += [(scene.body(n), p) for n, p in state.poses.items() if n != held and n not in state.held.values()]
        return scene.body(held), others

    def _rests(self, held: str, world: WorldState) -> bool:
        """Would ``held``, let go where ``world`` has it, rest on the other bodies there?"""
        spec, others = self._support_of(held, world)
        return check_support(spec, world.poses[held], others).supported

    def _predicted_worlds(self, state: WorldState, targets: list[Pose], kind: str,
                          base_links: dict[str, Pose] | None = None) -> list[tuple[WorldState, dict[str, Pose]]]:
        """Per target, the world with the gripper (or, for a drive, the base with the arm as it
        is) moved there and the held body carried along: what the step would leave, no motion."""
        base_links = dict(base_links or self._links(state))
        held = state.held.get(self.gripper)
        grasp = base_links[self.gripper].inverse() @ state.poses[held] if held else None
        worlds = []
        for pose in targets:
            links = dict(base_links)
            if kind == "drive":
                links = self._base_moved(links, pose)
            else:
                links[self.gripper] = pose
            poses = dict(state.poses)
            if held:
                poses[held] = links[self.gripper] @ grasp
            worlds.append((WorldState(poses, state.joints, state.held), links))
        return worlds

    def _predicted_iter(self, step, state: WorldState, targets: list[Pose], kind: str, keep: set = frozenset(),
                        base_free: bool = False, then=None) -> Iterator[Pose]:
        """The ``targets`` whose predicted effects hold, lazily, checked in batches (one
        classifier pass per batch; the first batch is small, as its first target often does)."""
        for pose, _ in self._graded_iter(step, state, targets, kind, keep, base_free, then):
            yield pose

    def _graded_iter(self, step, state: WorldState, targets: list[Pose], kind: str, keep: set = frozenset(),
                     base_free: bool = False, then=None, prefer: set = frozenset()) -> Iterator[tuple[Pose, int]]:
        """``(target, grade)`` of the targets whose predicted effects hold, as
        :meth:`_predicted_iter`; grade 2 when ``prefer`` would hold too (:meth:`_predicted_grades`)."""
        start, size = 0, 8
        while start < len(targets):
            chunk = targets[start:start + size]
            for pose, g in zip(chunk, self._predicted_grades(step, state, chunk, kind, keep, base_free, then, prefer)):
                if g:
                    yield pose, g
            start, size = start + size, min(4 * size, 128)
