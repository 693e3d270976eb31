"""Tiny hand-written Tiago models for refiner tests (the expert-model format of lamp_pddl.expert)."""
from pathlib import Path

from lamp_pddl.expert import load_expert

KEVA_RELATIONAL = Path(__file__).parent / "keva_relational"
"""A hand-written Keva model whose placements relate planks to planks (a fixture: see its domain.pddl)."""


def keva_relational():
    """The relational Keva fixture model, loaded."""
    return load_expert(KEVA_RELATIONAL)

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


def cafe_two_cans(folder, files: dict):
    """The Cafe test scene with can1 and can2 on tables across the aisle, under the hand model
    ``files``: ``(backend at the initial state, view, task, domain, problem)``."""
    import numpy as np

    from lamp_pddl.domains import get_domain
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView

    model = load_hand_model(folder, files)
    task = get_domain("cafe").test_task(2, 2, 0)
    b = create_backend()
    b.load(task.scene)
    b.set_state(task.initial)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    links = b.forward_kinematics(np.array(task.initial.joints))
    domain, problem = view.problem("t", view.abstract(task.initial, links), frozenset())
    return b, view, task, domain, problem


def task_scene(model, task):
    """``task`` loaded on a real backend and seen through ``model``, its goal transcribed:
    ``(backend, view, task, domain, problem, step)``; ``step(name, *objects)`` grounds an operator."""
    import numpy as np

    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView
    from lamp_pddl.solve.goals import transcribe

    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    links = b.forward_kinematics(np.array(task.initial.joints))
    domain, problem = view.problem("t", view.abstract(task.initial, links),
                                   transcribe(view, task, links, np.random.default_rng(0)))
    objs = {o.name: o for o in problem.all_objects}

    def step(name, *args):
        return domain.operator_named(name).ground([objs[a] for a in args], domain.types)

    return b, view, task, domain, problem, step


def packing_scene(model, cans: int):
    """Packing test task ``cans`` (layout 0) seen through ``model`` with a region goal (:func:`task_scene`)."""
    from lamp_pddl.domains import get_domain

    return task_scene(model, get_domain("packing").test_task(cans, 0))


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


LOOKAHEAD_EXPERT = {
    "domain.pddl": """(define (domain cafe_lookahead)
 (:requirements :strips :typing)
 (:types base gripper table can)
 (:predicates (base_table_0 ?b - base ?t - table) (base_table_1 ?b - base ?t - table)
  (gripper_can_0 ?g - gripper ?c - can) (gripper_can_1 ?g - gripper ?c - can))
 ; drive to any side of a table (the region says nothing of the can on it)
 (:action drive
  :parameters (?b - base ?t - table)
  :precondition (and (base_table_0 ?b ?t))
  :effect (and (base_table_1 ?b ?t) (not (base_table_0 ?b ?t))))
 ; the open hand around a can
 (:action approach
  :parameters (?g - gripper ?c - can)
  :precondition (and (gripper_can_0 ?g ?c))
  :effect (and (gripper_can_1 ?g ?c) (not (gripper_can_0 ?g ?c)))))
""",
    "expert.yaml": EXPERT_HEADER + """  base_table_1:
    meaning: the base faces a side of the table, 0.8-1.3 m from its centre, anywhere along it
    position: {low: [0.80, -0.45, 0.30], high: [1.30, 0.45, 0.33]}
    tolerance: 0.3
  gripper_can_1:
    meaning: the open hand around the can at a side grasp
    grasp: none
    position: {low: [0.025, 0.058, 0.025], high: [0.035, 0.068, 0.035]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    tolerance: 0.15
""",
}


def packing_one_can_refiner():
    """``(Refiner, task, plan)``: the packing expert on its two-can task with the six-step plan
    that puts can1 into the box (approach, grasp, lift, place, release, retreat)."""
    from lamp_pddl.expert import load_any_model
    from lamp_pddl.solve.refine import Refiner

    b, view, task, _, _, step = packing_scene(load_any_model("expert:packing"), 2)
    plan = [step("approach", "gripper1", "can1", "table1"), step("grasp", "gripper1", "can1", "table1"),
            step("lift", "gripper1", "can1", "table1"), step("place", "gripper1", "can1", "table1", "box1"),
            step("release", "gripper1", "can1", "box1"), step("retreat", "gripper1", "can1", "box1")]
    return Refiner(b, view), task, plan


def askew_arch():
    """The Jenga arch with its cross block turned 45 degrees on the legs: a structure the Jenga
    expert model has no place for (its places are the test structures' block poses)."""
    from dataclasses import replace

    import numpy as np

    from lamp_pddl.domains import get_domain
    from lamp_pddl.domains.jenga import structures as st

    task = get_domain("jenga").test_task("arch_3")
    *legs, (kind, _) = task.goal.slots
    cross = (kind, st.flat(0.0, 0.0, st.BL, np.pi / 4))
    return replace(task, name="askew_arch_3", goal=replace(task.goal, slots=tuple(legs) + (cross,)))
