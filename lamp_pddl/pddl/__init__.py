"""The typed PDDL model (:mod:`.structs`) and its bridge to unified-planning (:mod:`.up_bridge`).

Only the structs are imported here: they are pure data, so learning code can use them without
loading unified-planning. Import :mod:`lamp_pddl.pddl.up_bridge` to plan or read/write files.
"""
from lamp_pddl.pddl.structs import (Domain, GroundAtom, GroundOperator, LiftedAtom, LiftedOperator, Object,
                                    Predicate, Problem, Reset, Type, Variable, is_subtype)

__all__ = ["Domain", "GroundAtom", "GroundOperator", "LiftedAtom", "LiftedOperator", "Object", "Predicate",
           "Problem", "Reset", "Type", "Variable", "is_subtype"]
