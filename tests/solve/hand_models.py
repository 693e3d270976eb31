"""Tiny hand-written Tiago models for refiner tests (the expert-model format of lamp_pddl.expert)."""
from lamp_pddl.expert import load_expert

EXPERT_HEADER = """schema: lamp_pddl.expert/1
domain: cafe
relations:
"""
BASE_CAN_IN_REACH = """  base_can_1:
    meaning: the can in front of the base at table height
    position: {low: [0.55, -0.25, 0.70], high: [0.95, 0.25, 0.76]}
"""


def load_hand_model(folder, files: dict):
    """Write ``files`` (name -> text) into ``folder`` and load them as an expert model."""
    for name, text in files.items():
        (folder / name).write_text(text)
    return load_expert(folder)


CAFE_EXPERT = {
    "domain.pddl": """(define (domain cafe_place)
 (:requirements :strips :typing)
 (:types base gripper table can)
 (:predicates (base_can_0 ?b - base ?c - can) (base_can_1 ?b - base ?c - can)
  (table_can_0 ?t - table ?c - can) (table_can_1 ?t - table ?c - can))
 ; put the carried can on a table, the can ending in reach in front of the base
 (:action place
  :parameters (?b - base ?c - can ?t - table)
  :precondition (and (table_can_0 ?t ?c))
  :effect (and (table_can_1 ?t ?c) (base_can_1 ?b ?c) (not (table_can_0 ?t ?c)) (not (base_can_0 ?b ?c)))))
""",
    "expert.yaml": EXPERT_HEADER + BASE_CAN_IN_REACH + """  table_can_1:
    meaning: the can upright on the table top, away from its edges
    position: {low: [-0.3, -0.3, 0.414], high: [0.3, 0.3, 0.418]}
""",
}


REACH_EXPERT = {
    "domain.pddl": """(define (domain cafe_reach)
 (:requirements :strips :typing)
 (:types base gripper table can)
 (:predicates (base_can_0 ?b - base ?c - can) (base_can_1 ?b - base ?c - can) (free_base_can_1 ?b - base))
 ; drive the base until the can is in reach in front of it
 (:action drive
  :parameters (?b - base ?c - can)
  :precondition (and (base_can_0 ?b ?c))
  :effect (and (base_can_1 ?b ?c) (not (base_can_0 ?b ?c))))
 ; needs both cans in reach at once
 (:action compare
  :parameters (?b - base ?c - can ?d - can)
  :precondition (and (base_can_1 ?b ?c) (base_can_1 ?b ?d) (not (= ?c ?d)))
  :effect (and (not (free_base_can_1 ?b)))))
""",
    "expert.yaml": EXPERT_HEADER + BASE_CAN_IN_REACH,
}
