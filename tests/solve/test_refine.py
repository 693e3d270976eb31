"""Refiner bookkeeping on the packing expert model: what later steps need, and divergence detection."""
import numpy as np
import pytest

from lamp_pddl.domains import get_domain
from lamp_pddl.expert import load_any_model
from lamp_pddl.registry import create_backend
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.goals import transcribe
from lamp_pddl.solve.refine import Refiner


@pytest.fixture(scope="module")
def setup():
    model = load_any_model("expert:packing")
    task = get_domain("packing").test_task(2, 0)
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    links = b.forward_kinematics(np.array(task.initial.joints))
    domain, problem = view.problem("t", view.abstract(task.initial, links),
                                   transcribe(view, task, links, np.random.default_rng(0)))
    ops = {op.name: op for op in domain.operators}
    objs = {o.name: o for o in problem.all_objects}

    def step(name, *args):
        return ops[name].ground([objs[a] for a in args], domain.types)

    plan = [step("approach", "gripper1", "can1", "table1"), step("grasp", "gripper1", "can1", "table1"),
            step("lift", "gripper1", "can1", "table1"), step("place", "gripper1", "can1", "table1", "box1"),
            step("release", "gripper1", "can1", "box1"), step("retreat", "gripper1", "can1", "box1")]
    return Refiner(b, view), task, plan


def test_needed_later_excludes_what_an_intermediate_step_establishes(setup):
    refiner, _, plan = setup
    later = refiner._needed_later(plan)
    assert later[-1] == set()
    # the place needs the can off the table: the lift (step 2) establishes it, so the steps
    # before the lift need not keep it, while the grasp's "table_can_1" is needed by the lift
    assert ("table_can_0", ("table", "can1")) in later[2] and ("table_can_0", ("table", "can1")) not in later[1]
    assert ("table_can_1", ("table", "can1")) in later[1] and ("table_can_1", ("table", "can1")) not in later[2]


def test_the_rest_of_a_plan_is_applicable_from_the_start_and_not_once_a_step_is_skipped(setup):
    refiner, task, plan = setup
    assert refiner.rest_applicable(plan, task.initial)
    assert not refiner.rest_applicable(plan[1:], task.initial)  # grasp without the approach


def test_a_grasp_from_afar_first_moves_the_gripper_to_a_learned_holding_pose(setup):
    # a demonstrated grasp may start where no approach region covers the gripper (a plank
    # picked up in one of many ways); the plan then has no step reaching the grasp pose
    refiner, task, plan = setup
    state = task.initial
    refiner.backend.set_state(state)
    g0 = refiner._links(state)[refiner.gripper]
    seg = refiner._grasp(plan[1], state, "can1")
    assert seg is not None and len(seg.states) > 1
    end = seg.states[-1]
    assert end.held[refiner.gripper] == "can1"
    moved = np.linalg.norm(np.array(seg.links[-1][refiner.gripper].position) - np.array(g0.position))
    assert moved > 0.05
    # and the abstraction of the result says the gripper holds the can in a holding region
    atoms = refiner.view.abstract(end, refiner._links(end))
    assert any(p.startswith("gripper_can_") and args == (refiner.gripper, "can1") and not p.endswith("_0")
               for p, args in atoms)
    refiner.backend.set_state(task.initial)
