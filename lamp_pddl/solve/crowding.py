"""Crowded picks: a step that fails beside bodies the plan moved there first is tried earlier.

A plan fixes the order in which bodies are handled, and the task planner knows nothing of
where things stand. Building the Keva stonehenge, Fast Downward stood the ring's legs nearest the
supply before taking the supply plank between them: once they stood 0.117 and 0.125 m from it,
no face grasp of it had room (4,964 IK failures), and chronological backtracking resampled the
legs' placements, which are fixed slots, for a whole plan's time share. No sample of any step
fixes that; another order of the same steps does.

So when every try of a step fails, and bodies that earlier steps moved stand within
``RefineConfig.crowd_radius`` of a body the step handles, the refiner looks for the same steps in
another order before it backtracks (:meth:`CrowdedPicks._reorder`): the step's run (it and the
steps just before it that handle the same bodies) goes right before the first step that handled
one of the crowding bodies. The new order is kept only when the model predicts it applicable
from the real state there and ending in the same abstract state as the plan. The solver then
refines it from that state, keeping the refined steps before it (:mod:`lamp_pddl.solve.replan`).
Each order is offered once per solve. Nothing is assumed about the domain: which bodies crowd
is measured, and whether the order works is the model's and then the refinement's call.

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses ``view``, ``cfg``, ``_body``, ``_links``
and ``predicted``).
"""
from __future__ import annotations

import numpy as np



class CrowdedPicks:
    def _physical(self) -> set[str]:
        """The scene's movable bodies that are not markers (a goal marker crowds nothing)."""
        from lamp_pddl.task import physical_objects

        if getattr(self, "_physical_bodies", None) is None:
            self._physical_bodies = {m.name for m in physical_objects(self.view.scene)}
        return self._physical_bodies

    def _handles(self, step) -> set[str]:
        """The physical bodies among ``step``'s objects."""
        return {self._body[o.name] for o in step.objects if self._body.get(o.name) in self._physical()}

    def _crowding(self, step, state, start) -> set[str]:
        """Bodies moved since ``start`` standing within ``crowd_radius`` of a body ``step`` handles."""
        mine = sorted(self._handles(step))
        if not mine:
            return set()
        moved = [b for b, p in state.poses.items() if b not in mine and b in start.poses and b in self._physical()
                 and np.linalg.norm(np.asarray(p.position) - np.asarray(start.poses[b].position)) > 0.01]
        if not moved:
            return set()
        at = np.array([state.poses[b].position for b in mine])
        others = np.array([state.poses[b].position for b in moved])
        close = np.linalg.norm(others[:, None, :] - at[None, :, :], axis=2).min(axis=1) < self.cfg.crowd_radius
        return {b for b, c in zip(moved, close) if c}

    def _reorder(self, plan: list, i: int, states: list) -> tuple[int, list] | None:
        """``(p, steps)``: ``plan[p:]`` in an order that handles step ``i``'s bodies before the
        bodies crowding them (see the module docstring), or None."""
        if len(self._reordered) >= self.cfg.max_reorders:
            return None
        crowd = self._crowding(plan[i], states[i], states[0])
        if not crowd:
            return None
        def handled(step, bodies) -> bool:
            return any(self._body.get(o.name) in bodies for o in step.objects)

        p = next((j for j in range(i) if handled(plan[j], crowd)), None)
        if p is None:
            return None
        mine = self._handles(plan[i])
        s = i
        while s > p and handled(plan[s - 1], mine) and not handled(plan[s - 1], crowd):
            s -= 1
        atoms = set(self.view.abstract(states[p], self._links(states[p])))
        memo: dict = {}  # the plan's steps, each named once for every order tried
        want = self.predicted(plan[p:], atoms, True, memo)
        if want is None:
            return None
        for e in range(i + 1, len(plan) + 1):
            steps = plan[s:e] + plan[p:s] + plan[e:]
            if self.predicted(steps, atoms, True, memo) != want:
                continue
            key = tuple(op.pddl() for op in plan[:p] + steps)
            if key not in self._reordered:
                self._reordered.add(key)
                return p, steps
        return None
