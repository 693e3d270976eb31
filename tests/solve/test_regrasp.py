"""Regrasp reach: a placement whose body the plan grasps again puts it where the arm reaches it."""
import numpy as np
import pytest

from lamp_pddl.geometry import Pose


@pytest.fixture(scope="module")
def staging():
    """The relational Keva model (a fixture) on a real Panda scene (single pi), plank1 held in a face grasp, and
    ``step(name, *objects)`` grounding the expert's operators."""
    from lamp_pddl.domains import get_domain
    from lamp_pddl.scene import WorldState

    from hand_models import keva_relational, task_scene

    b, view, task, _, _, step = task_scene(keva_relational(), get_domain("keva").test_task("single_pi_3"))
    links = b.forward_kinematics(np.array(task.initial.joints))
    hand = links[b.grippers[0]]
    grasp = Pose.normalized((0.03, 0.0, 0.021), (0.0, 0.0, 0.0, 1.0))  # the plank in the hand's frame
    held = WorldState({**task.initial.poses, "plank1": hand @ grasp}, task.initial.joints, {b.grippers[0]: "plank1"})
    return b, view, task, step, held, grasp


def _stage_then_take(step, g="gripper1", p="plank1"):
    return [step("stand_in_staging", g, p, "table1"), step("release_staged", g, p, "table1"),
            step("retreat_face", g, p), step("approach_top", g, p, "table1"), step("grasp_top", g, p, "table1")]


def test_the_approach_after_a_release_is_what_a_placement_looks_ahead_to(staging):
    from lamp_pddl.solve.refine import Refiner

    b, view, task, step, held, _ = staging
    refiner = Refiner(b, view)
    plan = _stage_then_take(step)
    grasp, regions = refiner._regrasp_after(plan, 0, held)
    assert grasp is plan[4] and regions == [refiner._region_atom("gripper_plank_4", refiner.gripper, "plank1")]
    assert regions[0].channel == 1 and "top grasp" in regions[0].meaning
    assert refiner._regrasp_after(plan, 0, task.initial) is None  # nothing held: nothing to take again
    assert refiner._regrasp_after(plan[:4], 0, held) is None  # never taken again
    # carried on to another place before it is let go: this placement is not where it will stand
    cross = step("cross_on_slots_12", "gripper1", "plank1", "table1", "goal1", "plank2", "plank3")
    carried = [plan[0], cross] + plan[1:]
    assert refiner._regrasp_after(carried, 0, held) is None
    # another plank taken in between: this one still stands where the placement put it
    other = plan[:3] + [step("approach_face", "gripper1", "plank2", "table1"),
                        step("grasp_face", "gripper1", "plank2", "table1")] + plan[3:]
    assert refiner._regrasp_after(other, 0, held)[0] is other[6]
    # taken again in the grasp it was put down from
    again = plan[:2] + [step("grasp_face", "gripper1", "plank1", "table1")]
    face = refiner._region_atom("gripper_plank_2", refiner.gripper, "plank1")
    assert refiner._regrasp_after(again, 0, held) == (again[2], [face])


def test_placements_from_which_the_arm_reaches_the_body_again_go_first(staging):
    # the same leg stood on end at the table's far edge (1 m from the Panda: placed from the
    # side, perhaps, but its top is out of reach) and near the arm; the far one comes first
    # from the sampler, the near one first from the regrasp ordering, and nothing is lost
    from domains.keva import structures as st
    from lamp_pddl.solve.refine import Refiner

    b, view, _, step, held, grasp = staging
    refiner = Refiner(b, view)
    regrasp = refiner._regrasp_after(_stage_then_take(step), 0, held)
    far, near = st.on_end(0.98, 0.0, 0.001), st.on_end(0.45, -0.15, 0.001)
    targets = [far @ grasp.inverse(), near @ grasp.inverse()]  # hand poses leaving the plank there
    b.set_state(held)
    rng = np.random.default_rng(0)
    ahead = [h @ rel.inverse() for rel in refiner._sample_relative(refiner.gripper, "plank1", regrasp[1][0], 3, rng)
             for h in refiner._symmetries("plank1")]
    assert not refiner._reaches_again(held, "plank1", far, ahead, rng)
    assert refiner._reaches_again(held, "plank1", near, ahead, rng)
    b.set_state(held)
    main = refiner.rng.bit_generator.state
    ordered = list(refiner._regrasp_first(iter(targets), held, regrasp))
    assert ordered == [targets[1], targets[0]]
    # its own random stream: the placement's samples are the ones it would draw without it
    assert refiner.rng.bit_generator.state == main
    after = b.get_state()  # the checks leave the backend as they found it: the plank in the hand
    assert after.held == held.held and after.poses["plank1"].is_close(held.poses["plank1"], 1e-9, 1e-9)
    # a spin of a target leaves the plank at the same place: one check for both
    spun = far @ Pose.normalized((0.0, 0.0, 0.0), (0.7071, 0.0, 0.0, 0.7071)) @ grasp.inverse()  # about its length
    checks = []
    plain = Refiner._reaches_again
    try:
        Refiner._reaches_again = lambda self, *a: checks.append(a[2]) or plain(self, *a)
        ordered = list(refiner._regrasp_first(iter([targets[0], spun, targets[1]]), held, regrasp))
    finally:
        Refiner._reaches_again = plain
    assert ordered == [targets[1], targets[0], spun] and len(checks) == 2
    b.set_state(held)
