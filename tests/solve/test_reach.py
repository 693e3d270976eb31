"""Mobile-base reach: a drive looks ahead to the arm move after it (real Tiago, IK, OMPL)."""
import numpy as np
import pytest

from lamp_pddl.solve.refine import RefineConfig, Refiner

from hand_models import LOOKAHEAD_EXPERT, cafe_two_cans  # noqa: E402


@pytest.fixture(scope="module")
def table_then_can(tmp_path_factory):
    # can1 near the far edge of table2
    b, view, task, domain, problem = cafe_two_cans(tmp_path_factory.mktemp("lookahead"), LOOKAHEAD_EXPERT)
    objs = {o.name: o for o in problem.all_objects}

    def step(name, *args):
        return domain.operator_named(name).ground([objs[a] for a in args], domain.types)

    return b, view, task, step("drive", "base1", "table2"), step("approach", "gripper1", "can1")


def test_a_drive_tries_first_the_base_poses_from_which_the_arm_reaches_the_next_target(table_then_can):
    b, view, task, drive, approach = table_then_can
    refiner = Refiner(b, view, RefineConfig(seed=3))
    state = task.initial
    kind, targets = refiner._plan_step(drive, state)
    assert kind == "drive"
    ahead = refiner._next_targets(approach, state)
    assert ahead, "the approach has targets around can1"
    predicted = [p for p in targets if refiner._predicted(drive, state, p, "drive")][:24]
    verdicts = [refiner._reaches_next(approach, state, p, ahead) for p in predicted]
    # any side of the table is "at the table"; only from near can1's edge does the arm reach it
    assert any(verdicts) and not all(verdicts)
    can = np.array(state.poses["can1"].position[:2])
    near = [np.linalg.norm(np.array(p.position[:2]) - can) for p, v in zip(predicted, verdicts) if v]
    far = [np.linalg.norm(np.array(p.position[:2]) - can) for p, v in zip(predicted, verdicts) if not v]
    assert np.median(near) < np.median(far)
    # the order: reaching poses first, then the ones past the checked few, then the others
    verdict = {id(p): v for p, v in zip(predicted, verdicts)}
    refiner._reaches_next = lambda after, st, pose, ah: verdict.get(id(pose), False)
    ordered = list(refiner._ordered(drive, state, targets, "drive", set(), after=approach))
    assert [id(p) for p in ordered] == ([id(p) for p, v in zip(predicted, verdicts) if v]
                                        + [id(p) for p in targets if refiner._predicted(drive, state, p, "drive")][24:]
                                        + [id(p) for p, v in zip(predicted, verdicts) if not v])


def test_drive_then_approach_refines_with_the_arm_alone_after_the_drive(table_then_can):
    b, view, task, drive, approach = table_then_can
    # (seed 4: without the look-ahead, this drive parks where the approach must move the base)
    refiner = Refiner(b, view, RefineConfig(seed=4))
    segments = refiner.refine([drive, approach], task.initial)
    assert segments is not None, refiner.stats.failures
    parked, end = segments[0].states[-1], segments[1].states[-1]
    assert np.allclose(parked.joints[:3], end.joints[:3])  # the approach did not move the base
    atoms = view.abstract(end, b.forward_kinematics(np.array(end.joints)))
    assert ("gripper_can_1", ("gripper", "can1")) in atoms and ("base_table_1", ("base", "table2")) in atoms


def test_a_whole_body_pose_is_judged_on_the_abstraction_before_any_motion(table_then_can):
    # arm-only IK at a base pose that reaches can1 gives a configuration with the approach's
    # effect; it keeps "at table2" (where it stands) and not "at table1" (4.4 m away)
    from lamp_pddl.backend import IKConfig
    from lamp_pddl.errors import BackendError

    b, view, task, drive, approach = table_then_can
    refiner = Refiner(b, view, RefineConfig(seed=1))
    state = task.initial
    ahead = refiner._next_targets(approach, state)
    _, targets = refiner._plan_step(drive, state)
    for pose in (p for p in targets if refiner._predicted(drive, state, p, "drive")):
        there = refiner._state_with_base(state, pose)
        if b.config_collides(np.array(there.joints)):
            continue
        q = None
        for target in (t for t in ahead if refiner._predicted(approach, there, t, "move")):
            try:
                q = b.inverse_kinematics(refiner.gripper, target, q_seed=np.array(there.joints),
                                         config=IKConfig(restarts=10, active_joints=tuple(b.arm_joints)))
                break
            except BackendError:
                continue
        if q is not None:
            break
    assert q is not None
    assert refiner._whole_body_holds(approach, state, q, {("base_table_1", ("base", "table2"))})
    assert not refiner._whole_body_holds(approach, state, q, {("base_table_1", ("base", "table1"))})
    assert not refiner._whole_body_holds(approach, state, np.array(state.joints), set())  # hand not at the can


def test_an_arm_move_tries_first_the_targets_that_would_keep_what_later_steps_need():
    # ordering only: which targets "keep" is the predictor's business (a stand-in grading here);
    # an approach to a can that leaves the hand "at the table" spares the grasp after it a replan
    from types import SimpleNamespace

    from lamp_pddl.solve.reach import MobileReach

    a, b, c, d, e = (SimpleNamespace(name=n) for n in "abcde")
    grades = [(a, 1), (b, 2), (c, 1), (d, 1), (e, 2)]  # 2: the step's effects and what is preferred

    def graded_iter(step, state, targets, kind, keep, then=(), prefer=frozenset()):
        assert kind == "move" and prefer
        return iter(grades)

    def predicted_iter(step, state, targets, kind, keep, then=()):
        return (t for t, _ in grades)

    def ordered(window, prefer):
        fake = SimpleNamespace(_graded_iter=graded_iter, _predicted_iter=predicted_iter, _base_joints=lambda: True,
                               cfg=SimpleNamespace(lookahead_candidates=window))
        return "".join(p.name for p in MobileReach._ordered(fake, None, None, [a, b, c, d, e], "move", set(),
                                                            prefer=prefer))

    at_table = {("gripper_table_1", ("gripper", "table3"))}
    assert ordered(24, at_table) == "beacd"
    # only within a window of the first targets: looking through all would cost a pass over all
    assert ordered(2, at_table) == "bacde"
    assert ordered(24, set()) == "abcde"
