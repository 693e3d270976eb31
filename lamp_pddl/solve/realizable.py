"""Actions no robot motion can carry out, left out of the planning domain.

Refinement realises a step by moving the robot: a gripper or base relation it reaches, or a
relation of the object the gripper holds. A learned action whose every effect relates bodies the
robot neither is nor holds (two resting planks "become parallel": a settling plank, or a
classifier flicker between two steps of a demo, frequent enough to be clustered) has nothing to
sample, so every plan through it fails at that step; with the free relations relaxed, Fast
Downward takes such a shortcut in all of its top-k plans. Left out, the planner finds the plans
the robot can refine.

An action is realizable when an effect atom names a robot part, a holding relation changes, or
an effect names an object a holding precondition says the gripper holds. Holding relations are
the ``holding_*`` relations and those of holding regions (grasp channel 1: an expert model's
``grasp: holding`` relations).
Hand-written expert models are filtered the same way (none of their actions is unrealizable).
"""
from __future__ import annotations

from lamp_pddl.pddl.structs import Domain


def holding_relations(model) -> set[str]:
    """Names of the model's holding relations: ``holding_*`` and the holding regions'."""
    from lamp_pddl.learn.relations import relation_name

    return {relation_name(types, k) for types, regions in model.regions.items()
            for k, r in enumerate(regions, start=1) if r.channel == 1}


def realizable(op, robot_types: set[str], holding: set[str]) -> bool:
    def holds(name: str) -> bool:
        return name.startswith("holding_") or name in holding

    effects = op.add_effects | op.delete_effects
    if any(holds(a.predicate.name) for a in effects):
        return True
    held = {a.args[-1] for a in op.preconditions if holds(a.predicate.name)}
    for atom in effects:
        if any(a.type.name in robot_types for a in atom.args) or set(atom.args) & held:
            return True
    return False


def drop_unrealizable(domain: Domain, robot_types: set[str], holding: set[str]) -> tuple[Domain, tuple[str, ...]]:
    """``domain`` without its unrealizable operators, and their names (sorted)."""
    dropped = tuple(sorted(op.name for op in domain.operators if not realizable(op, robot_types, holding)))
    if not dropped:
        return domain, ()
    keep = tuple(op for op in domain.operators if op.name not in dropped)
    return Domain(domain.name, domain.types, domain.predicates, keep, domain.constants), dropped
