"""What one solve returns: status, plan, trajectory and its metrics as data (``result.json``).

The planner never raises for a task it cannot solve (:mod:`lamp_pddl.solve.solver`); this record
says how far it got and where the time went, so callers (the CLI, ``lamp-pddl evaluate``, the
benchmarks) read one shape whatever the outcome.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from lamp_pddl.dataset import Trajectory
from lamp_pddl.solve.repair import describe

__all__ = ["SolveResult"]


@dataclass
class SolveResult:
    status: str
    n_objects: int
    plan: list = field(default_factory=list)
    plans_tried: int = 0
    plans_skipped: int = 0
    """Top-k plans not refined: they began with a prefix refinement had failed on twice (:mod:`lamp_pddl.solve.prefixes`)."""
    replans: int = 0
    reorders: int = 0
    """Plans refined on in another order after a step failed crowded (:mod:`lamp_pddl.solve.crowding`)."""
    samples: int = 0
    relaxed: tuple[str, ...] = ()
    times: dict[str, float] = field(default_factory=dict)
    """Seconds: ``abstraction`` (scene to problem), ``task_planning`` (every search, first plans
    and replans, with plan reduction), ``refinement`` (the rest of refining, without the replans
    inside it), ``validation`` (of a refined plan, after the deadline too) and ``total``."""
    trajectory: Trajectory | None = None
    problem: Any = None
    domain: Any = None
    validation: dict[str, Any] | None = None
    detail: str = ""
    dropped_goals: tuple[str, ...] = ()
    """Goal relations no learned action can add (and not true initially): left to the geometric check."""
    unrealizable: tuple[str, ...] = ()
    """Operators no robot motion can carry out, left out of planning (:mod:`lamp_pddl.solve.realizable`)."""
    unplaceable: tuple[str, ...] = ()
    """Operator and static bodies no sample of the learned regions satisfies together, left out
    of planning (``"a22 goal_bowl1 dining_table"``; :mod:`lamp_pddl.solve.placeable`)."""
    repairs: dict[str, frozenset] = field(default_factory=dict)
    """Operator name -> the resets refinement showed it has (:mod:`lamp_pddl.solve.repair`)."""
    learned_resets_dropped: bool = False
    """The learner's resets were left out of planning: no plan with them came within a share of the time."""

    @property
    def n_repairs(self) -> int:
        return sum(map(len, self.repairs.values()))

    def to_json(self) -> dict[str, Any]:
        return {"status": self.status, "n_objects": self.n_objects, "plan_length": len(self.plan),
                "primitive_steps": self.trajectory.n_steps if self.trajectory is not None else 0,
                "plans_tried": self.plans_tried, "plans_skipped": self.plans_skipped, "replans": self.replans,
                "reorders": self.reorders, "samples": self.samples,
                "relaxed_predicates": list(self.relaxed),
                "dropped_goals": list(self.dropped_goals),
                "unrealizable_actions": list(self.unrealizable),
                "unplaceable": list(self.unplaceable),
                "repairs": sorted(describe(op, r) for op, rs in self.repairs.items() for r in rs),
                "learned_resets_dropped": self.learned_resets_dropped,
                "times": {k: round(v, 3) for k, v in self.times.items()}, "validation": self.validation,
                "detail": self.detail}
