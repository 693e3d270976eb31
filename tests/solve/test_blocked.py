"""A release no placement can be followed by: the refiner blames the release, not its samples,
and planning again without that ground step picks another (packing expert model, real backend
and Fast Downward)."""
from pathlib import Path

import pytest
from hand_models import packing_scene

from lamp_pddl.expert import load_expert
from lamp_pddl.solve.blocked import block_steps, unblocked
from lamp_pddl.solve.planners import OneshotPlanner
from lamp_pddl.solve.refine import Refiner

EXPERT = Path(__file__).resolve().parents[2] / "domains" / "packing" / "expert"
# a second release: its open hand 20 cm above the can, where no placement in the box leaves it
RELEASE_HIGH = """
 (:action release_high
  :parameters (?g - gripper ?c - can ?b - box)
  :precondition (and (gripper_can_2 ?g ?c) (box_can_1 ?b ?c))
  :effect (and (gripper_can_3 ?g ?c) (free_gripper_can_2 ?g)
               (not (gripper_can_2 ?g ?c)) (not (free_gripper_can_1 ?g))))
)"""
HIGH_REGION = """  gripper_can_3:
    meaning: the open hand 20 cm above its top grasp of the can
    grasp: none
    position: {low: [-0.002, -0.002, 0.258], high: [0.002, 0.002, 0.262]}
    orientation: [1.0, 0.0, 0.0, 0.0]
    tolerance: 0.05
"""


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    folder = tmp_path_factory.mktemp("expert")
    domain = (EXPERT / "domain.pddl").read_text()
    domain = domain.replace("(gripper_can_2 ?g - gripper ?c - can)",
                            "(gripper_can_2 ?g - gripper ?c - can) (gripper_can_3 ?g - gripper ?c - can)")
    (folder / "domain.pddl").write_text(domain.rstrip()[:-1].rstrip() + RELEASE_HIGH + "\n")
    (folder / "expert.yaml").write_text((EXPERT / "expert.yaml").read_text().replace(
        "  table_can_1:", HIGH_REGION + "  table_can_1:"))
    return packing_scene(load_expert(folder), 1)


def test_a_placement_whose_release_cannot_follow_reports_the_release_as_blocked(setup):
    b, view, task, domain, problem, step = setup
    plan = [step("approach", "gripper1", "can1", "table1"), step("grasp", "gripper1", "can1", "table1"),
            step("lift", "gripper1", "can1", "table1"), step("place", "gripper1", "can1", "table1", "box1"),
            step("release_high", "gripper1", "can1", "box1")]
    b.set_state(task.initial)
    refiner = Refiner(b, view)
    assert refiner.refine(plan, task.initial) is None
    assert refiner.blocked == plan[4]
    # the solver replans from where the placement started: the can lifted, in the hand
    _, done, state = refiner.divergence
    assert len(done) == 3 and state.held[refiner.gripper] == "can1"
    # with the usual release the same placement refines
    b.set_state(task.initial)
    plan[4] = step("release", "gripper1", "can1", "box1")
    assert refiner.refine(plan, task.initial) is not None and refiner.blocked is None


def test_planning_without_a_blocked_step_takes_another_and_maps_back_to_the_model(setup):
    _, _, _, domain, problem, step = setup
    blocked = step("release_high", "gripper1", "can1", "box1")
    d2, p2 = block_steps(domain, problem, [blocked])
    assert "(not (blocked_release_high ?g ?c ?b))" in d2.operator_named("release_high").pddl()
    plans = list(OneshotPlanner().plans(d2, p2, 3, 60))
    assert plans and all(s.operator.name != "release_high" for p in plans for s in p)
    back = unblocked(plans[0], domain)
    assert all(s.operator == domain.operator_named(s.operator.name) for s in back)
    state = problem.init
    for s in back:
        assert s.applicable(state)
        state = s.apply(state)
    assert problem.goal <= state
    assert block_steps(domain, problem, []) == (domain, problem)
