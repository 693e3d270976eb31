"""When is a refined step accepted, and does the rest of the plan still apply? Checked on the abstraction.

A refined step is accepted when the learned abstraction of the state it ends in has the step's add
effects and none of its delete effects (paper App. F), and still has what later steps rely on and
the step does not establish (``keep``). Whether the *rest* of a plan applies from a refined state is
the model's prediction, step after step, with the resets the learner and the solver's repairs gave
the actions (:func:`~lamp_pddl.solve.repair.reset_atoms`). Plan steps name PDDL objects and the
abstraction names bodies, so each step's atoms are renamed first (``_named``).

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses its view, ``_body``, ``_links`` and
``_stays``).
"""
from __future__ import annotations

from lamp_pddl.scene import WorldState
from lamp_pddl.solve.repair import reset_atoms


class StepAcceptance:
    def rest_applicable(self, steps: list, state: WorldState) -> bool:
        """Is the rest of the plan applicable, step after step, from the learned abstraction of
        ``state``? (Not only the next step: a drive that leaves a can out of reach breaks the
        pick three steps later, and refining the steps in between would be wasted.)"""
        return self.predicted(steps, set(self.view.abstract(state, self._links(state)))) is not None

    def predicted(self, steps: list, atoms: set, negatives: bool = False, memo: dict | None = None) -> frozenset | None:
        """The abstraction atoms after ``steps`` from ``atoms`` as the model predicts them; None
        where a step's preconditions fail (its negative ones too with ``negatives``). ``memo``
        keeps each step's atoms named across calls over the same steps."""
        memo = {} if memo is None else memo
        atoms = set(atoms)
        for step in steps:
            named = memo.get(id(step))
            if named is None:
                named = memo[id(step)] = (self._named(step.preconditions), self._named(step.negative_preconditions),
                                          self._named(step.delete_effects), self._named(step.add_effects),
                                          step)  # held, so that its id stays its own
            pre, neg, dele, add, _ = named
            if not pre <= atoms or (negatives and neg & atoms):
                return None
            gone, new = reset_atoms(step, atoms, self._body)
            atoms = (atoms - dele - gone) | new | add
        return frozenset(atoms)

    def _named(self, atoms) -> set:
        """Ground atoms of a plan step as abstraction atoms (over body names)."""
        return {(a.predicate.name, tuple(self._body[o.name] for o in a.objects)) for a in atoms}

    def _needed_later(self, plan: list) -> list[set]:
        """Per step, the atoms later steps rely on that no step in between establishes."""
        out: list[set] = [set() for _ in plan]
        need: set = set()
        for i in range(len(plan) - 1, -1, -1):
            out[i] = set(need)
            need = (need - self._named(plan[i].add_effects)) | self._named(plan[i].preconditions)
        return out

    def accepted(self, step, state: WorldState, keep: set = frozenset()) -> bool:
        """The step's add effects hold, none of its deletes, and ``keep`` (atoms later steps
        rely on, true before the step) still holds."""
        return self._holds(step, self.view.abstract(state, self._links(state)), keep)

    def _holds(self, step, atoms, keep: set = frozenset()) -> bool:
        return (self._named(step.add_effects) | set(keep)) <= atoms and not (self._named(step.delete_effects) & atoms)

    def _carried_aside(self, keep: set, held: str | None) -> set:
        """``keep`` without where the carried body is relative to bodies that stay put.

        It rides along, so no drive keeps "the can on the counter" for a later pick that the
        plan thinks it can repeat (the learned drive does not say the can left). Such a drive
        is taken, and the rest-of-plan check sends the solver to replan from where the can
        really is; kept, every sample of a 16-can Cafe drive failed and the refiner
        backtracked over the grasp before it for half a minute."""
        if held is None:
            return set(keep)
        return {a for a in keep if held not in a[1] or not any(self._stays(b, held) for b in a[1])}
