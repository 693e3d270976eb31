"""A drive whose every base pose stands in the scenery is blocked, not backtracked over
(lamp_pddl/solve/parking.py; Jenga expert model, real backend)."""
import pytest
from hand_models import task_scene

from lamp_pddl.domains import get_domain
from lamp_pddl.expert import load_any_model
from lamp_pddl.solve.parking import PARKED_OUT_TRIES
from lamp_pddl.solve.refine import Refiner


@pytest.fixture(scope="module")
def arch():
    return task_scene(load_any_model("expert:jenga"), get_domain("jenga").test_task("arch_3"))


def _carry(step, drive: str) -> list:
    """Pick block3 (at the supply's -y edge, in its column at the table's far end) in the palm
    grasp, then drive with it to the marker."""
    return [step("raise_arm", "base1", "gripper1"), step("drive_along_block", "base1", "gripper1", "block3", "table1"),
            step("approach_along", "base1", "gripper1", "block3", "table1", "goal1"), step("grasp", "gripper1", "block3"),
            step("pull_up_along", "base1", "gripper1", "block3", "table1"),
            step("lift", "base1", "gripper1", "block3", "table1", "goal1"),
            step(drive, "base1", "gripper1", "block3", "goal1")]


def test_a_drive_into_the_table_is_blocked_after_its_tries_and_a_possible_one_refines(arch):
    b, view, task, domain, problem, step = arch
    # base_loc_13: the arch's marker (on end at y = 0.22) ahead, the base facing +y: the base
    # would stand 0.35-0.80 m on the marker's -y side, inside the 0.92 m wide table
    plan = _carry(step, "drive_to_marker_13")
    b.set_state(task.initial)
    refiner = Refiner(b, view)
    assert refiner.refine(plan, task.initial) is None
    assert refiner.blocked == plan[6]
    assert refiner._parked_out == {plan[6].pddl(): PARKED_OUT_TRIES}
    _, done, state = refiner.divergence  # planning again from where the drive was to start
    assert len(done) == 6 and state.held[refiner.gripper] == "block3"
    assert refiner.stats.failures["base pose in collision"] >= 2 * 8
    # facing -y, from the table's +y side, the same marker is in reach
    b.set_state(task.initial)
    plan = _carry(step, "drive_to_marker_4")
    assert refiner.refine(plan, task.initial) is not None and refiner.blocked is None


def test_a_drive_about_a_body_that_moves_is_never_blocked(arch):
    _, view, _, _, _, step = arch
    refiner = Refiner.__new__(Refiner)
    refiner.view, refiner._body, refiner._parked_out = view, {v: k for k, v in view.pddl_names().items()}, {}
    drive = step("drive_to_block", "base1", "gripper1", "block3", "table1")  # block3 is movable
    assert not any(refiner._parked_out_now(drive, 32, 32) for _ in range(5))
    marker = step("drive_to_marker_13", "base1", "gripper1", "block3", "goal1")
    assert not refiner._parked_out_now(marker, 32, 31)  # one candidate did not collide
    assert not refiner._parked_out_now(marker, 4, 4)  # too few candidates to tell
    assert [refiner._parked_out_now(marker, 32, 32) for _ in range(PARKED_OUT_TRIES)][-1]


@pytest.fixture(scope="module")
def ring():
    return task_scene(load_any_model("expert:jenga"), get_domain("jenga").test_task("stonehenge_18"))


@pytest.mark.parametrize("block", ["block2", "block17"])
def test_a_drive_along_a_middle_column_block_parks_where_its_staging_grasp_is_in_reach(ring, block):
    # the supply's middle column (x = 1.0) lies 0.185 m in from either table end, its palm
    # grasp near one end between two neighbours' ends; base_block_2's sampler puts the block
    # 0.56-0.62 m ahead and a little to the base's left, where the elbow passes clear of the
    # other rows (0.58-0.72 m ahead and centred, the first row's block2 failed 60 tries of 108
    # IK failures each: 5 drives, 12 tries after each)
    b, view, task, _, _, step = ring
    plan = [step("raise_arm", "base1", "gripper1"), step("drive_along_block", "base1", "gripper1", block, "table1"),
            step("approach_stage", "base1", "gripper1", block, "table1", "goal1")]
    b.set_state(task.initial)
    refiner = Refiner(b, view)
    assert refiner.refine(plan, task.initial) is not None
    assert refiner.stats.failures.get("no sampled pose realised the step", 0) <= 2
