"""Step acceptance on the packing expert model: what later steps need, and whether the rest of a plan applies."""
import pytest


from hand_models import packing_one_can_refiner  # noqa: E402


@pytest.fixture(scope="module")
def setup():
    return packing_one_can_refiner()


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
