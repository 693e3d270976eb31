"""Refiner on hand-written models: grasps from afar, drives first, placements before releases, divergences."""
import tempfile
from pathlib import Path

import numpy as np
import pytest

from lamp_pddl.domains import get_domain
from lamp_pddl.domains.cafe.tiago import CARRY_ARM, Grasp
from lamp_pddl.expert import load_any_model
from lamp_pddl.geometry import Pose
from lamp_pddl.registry import create_backend
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.refine import RefineConfig, Refiner

from hand_models import (CAFE_EXPERT, REACH_EXPERT, cafe_two_cans, load_hand_model,  # noqa: E402
                         packing_one_can_refiner, packing_scene)


@pytest.fixture(scope="module")
def setup():
    return packing_one_can_refiner()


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


def test_a_grasp_that_must_keep_the_hand_in_no_grasp_region_grasps_off_the_learned_grasp_poses(setup):
    # a learned grasp that adds only "holding" keeps the hand's none relation to the body, and
    # later steps rely on it (a learned Keva leg placement needs the plank held in no grasp
    # region); every holding-region sample would end in the region, so the grasp slides off it
    refiner, task, plan = setup
    state = task.initial
    g = refiner.gripper
    keep = {("gripper_can_0", (g, "can1"))}
    assert keep <= refiner.view.abstract(state, refiner._links(state))  # the hand starts far off
    refiner.backend.set_state(state)
    seg = refiner._grasp(plan[1], state, "can1", keep | {("table_can_1", ("can1", "table1"))})
    assert seg is not None and seg.states[-1].held[g] == "can1"
    atoms = refiner.view.abstract(seg.states[-1], seg.links[-1])
    assert keep <= atoms and ("gripper_can_2", (g, "can1")) not in atoms
    # the tool point slid across the can's top, not off it
    tool = task.initial.poses["can1"].inverse() @ seg.links[-1][g]
    assert 0.002 < np.hypot(*tool.position[:2]) < 0.0325 and abs(tool.position[2] - 0.06) < 0.003
    # a kept relation the holding-region samples give needs no displaced grasp
    refiner.backend.set_state(state)
    samples = refiner._grasp_targets(plan[1], "can1", state)
    keeping, others = refiner._keeping_grasps(samples, state, "can1", {("gripper_can_2", (g, "can1"))})
    assert keeping == samples and others == []
    refiner.backend.set_state(task.initial)


def test_an_arm_move_out_of_reach_drives_the_base_first(tmp_path, object_in_hand):
    # a learned placement need not say where the base must stand (no demo-supported region of
    # the base at every surface); the refiner then drives the base to where whole-body IK puts
    # it, with the arm as it is, and moves the arm from there
    model = load_hand_model(tmp_path, CAFE_EXPERT)
    cafe = get_domain("cafe")
    task = cafe.training_task(np.random.default_rng(0))
    b = create_backend()
    b.load(task.scene)
    b.set_state(task.initial)
    q = object_in_hand(b, "can1", Grasp.for_cylinder(task.scene.body("can1").shape, "side"), task.initial.joints)
    b.grasp("gripper", "can1")
    carry = np.array(q)
    carry[3:] = CARRY_ARM["side"]
    b.move_to(carry)
    held = b.get_state()
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    domain, problem = view.problem("t", view.abstract(held, b.forward_kinematics(carry)), frozenset())
    objs = {o.name: o for o in problem.all_objects}
    base_xy = np.array(held.joints[:2])
    far = max((f for f in task.scene.fixed if f.spec.type == "table"),
              key=lambda f: np.linalg.norm(np.array(f.pose.position[:2]) - base_xy))
    step = domain.operator_named("place").ground([objs["base1"], objs["can1"], objs[far.name + "1"]
                                                  if far.name + "1" in objs else objs[far.name]], domain.types)
    refiner = Refiner(b, view)
    seg = refiner._attempt(step, held)
    assert seg is not None, refiner.stats.failures
    end = seg.states[-1]
    assert np.linalg.norm(np.array(end.joints[:2]) - base_xy) > 1.0  # the base drove
    assert refiner.accepted(step, end) and end.held["gripper"] == "can1"
    # every recorded state is collision-free (the drive carried the can, the arm then reached)
    for s in seg.states[:: max(1, len(seg.states) // 20)]:
        b.set_state(s)
        assert not b.in_collision(), b.colliding_pairs()


def test_a_placement_followed_by_a_release_must_leave_the_hand_where_the_release_adds_hold(setup):
    # the release moves nothing, so its effects (the open hand at the can) are checked on the
    # placement's candidate poses, with the hand emptied
    refiner, task, plan = setup
    s = task.initial
    holding = WorldState(s.poses, s.joints, {**s.held, refiner.gripper: "can1"})
    assert refiner._release_adds(plan[4], holding) == refiner._named(plan[4].add_effects)
    assert refiner._release_adds(plan[3], holding) is None  # the place is no release
    assert refiner._release_adds(plan[4], s) is None  # nothing held


def test_a_placement_followed_by_a_release_must_leave_the_held_body_resting(setup):
    # a region's mixture reaches past a surface's edge and above it; the classifier accepts
    # such a placement, the release after it would fail (every backend applies check_support)
    refiner, task, plan = setup
    segments = refiner.refine(plan[:3], task.initial)  # approach, grasp, lift
    assert segments is not None
    holding = segments[-1].states[-1]
    assert holding.held[refiner.gripper] == "can1"
    kind, targets = refiner._plan_step(plan[3], holding)
    assert kind == "move" and targets
    then = refiner._release_adds(plan[4], holding)
    plain = refiner._predicted_grades(plan[3], holding, targets, "move")
    checked = refiner._predicted_grades(plan[3], holding, targets, "move", then=then)
    worlds = refiner._predicted_worlds(holding, targets, "move")
    assert any(checked)
    for ok, world in zip(checked, worlds):
        if ok:
            assert refiner._rests("can1", world[0])
    # the same placements 3 cm higher: the can would hang above the box's floor
    best = targets[checked.index(max(checked))]
    up = [Pose((best.position[0], best.position[1], best.position[2] + dz), best.quaternion) for dz in (0.03, 0.05)]
    assert not any(refiner._rests("can1", w[0]) for w in refiner._predicted_worlds(holding, up, "move"))
    assert refiner._predicted_grades(plan[3], holding, up, "move", then=then) == [0, 0]
    assert len(plain) == len(checked) and all(p >= c for p, c in zip(plain, checked))


def test_a_step_whose_result_breaks_the_rest_of_the_plan_is_sampled_again_before_it_is_reported():
    # "compare" needs both cans in reach at once (2.7 m apart, no base pose does it): every
    # drive to can1 diverges, so the drive is tried 1 + divergence_retries times, then reported
    b, view, task, domain, problem = cafe_two_cans(Path(tempfile.mkdtemp()), REACH_EXPERT)
    objs = {o.name: o for o in problem.all_objects}
    plan = [domain.operator_named("drive").ground([objs["base1"], objs["can1"]], domain.types),
            domain.operator_named("compare").ground([objs["base1"], objs["can1"], objs["can2"]], domain.types)]
    why = "next step's preconditions false in the refined state"
    for retries in (0, 2):
        refiner = Refiner(b, view, RefineConfig(divergence_retries=retries))
        assert refiner.refine(plan, task.initial) is None
        assert refiner.stats.failures[why] == 1 + retries
        assert refiner.divergence is not None and len(refiner.divergence[1]) == 1 and refiner.observed is None


def test_a_hand_that_left_a_body_the_plan_still_needs_at_it_is_reported_as_a_side_effect_to_repair():
    # the plan approaches can1, then can2, then grasps can1 "still at the hand" (the approach
    # names only the can it goes to). Refining the second approach takes the hand away from
    # can1, so the grasp's precondition is false: the refiner reports the divergence and, as
    # the hand relation it lost lifts, the side effect, which the solver turns into a reset
    from lamp_pddl.solve.relaxation import relax
    from lamp_pddl.solve.repair import resets_for

    b, view, task, domain, problem, _ = packing_scene(load_any_model("expert:packing"), 2)
    loose = relax(domain, {p.name for p in domain.predicates if p.name.startswith("free_")})
    objs = {o.name: o for o in problem.all_objects}

    def step(name, *args):
        return loose.operator_named(name).ground([objs[a] for a in args], loose.types)

    plan = [step("approach", "gripper1", "can1", "table1"), step("approach", "gripper1", "can2", "table1"),
            step("grasp", "gripper1", "can1", "table1")]
    refiner = Refiner(b, view, RefineConfig(divergence_retries=1))
    assert refiner.rest_applicable(plan, task.initial)
    assert refiner.refine(plan, task.initial) is None
    assert refiner.stats.failures["next step's preconditions false in the refined state"] == 2
    assert refiner.divergence is not None and len(refiner.divergence[1]) == 2
    step_, items = refiner.observed
    assert step_ is plan[1]
    g = [v.type.name for v in loose.operator_named("approach").parameters].index("gripper")
    assert items == (("gripper_can_1", 0, g),)
    resets = resets_for(loose, "approach", items)
    (reset,) = resets
    assert (reset.predicate.name, reset.none.name, reset.position) == ("gripper_can_1", "gripper_can_0", 0)
    # not needed later, or lost by a body other than the hand: nothing to report
    before, seg = refiner.divergence[1][0].states[-1], refiner.divergence[1][1]
    assert refiner._hand_left(plan[1], before, seg, set()) is None
    assert refiner._hand_left(plan[1], before, seg, {("table_can_1", ("table", "can2"))}) is None
    # the hand's relation to a static body the step does not name (a region over the box)
    # does not lift either: one the hand had before the step (seen through a wrapped
    # abstraction) and lost
    atom = ("gripper_box_1", (refiner.gripper, "box1"))
    lost_can = ("gripper_can_1", (refiner.gripper, "can1"))
    view_type, plain = type(refiner.view), type(refiner.view).abstract
    try:
        view_type.abstract = lambda self, state, links: plain(self, state, links) | ({atom} if state is before else set())
        assert refiner._hand_left(plan[1], before, seg, {lost_can}) == (plan[1], items)
        assert refiner._hand_left(plan[1], before, seg, {atom}) is None
        assert refiner._hand_left(plan[1], before, seg, {atom, lost_can}) is None
        # nor does "region 1 of the hand has room" (one body: not a relation to another body)
        room = ("free_gripper_box_1", (refiner.gripper,))
        view_type.abstract = lambda self, state, links: plain(self, state, links) | ({room} if state is before else set())
        assert refiner._hand_left(plan[1], before, seg, {room, lost_can}) is None
    finally:
        view_type.abstract = plain
    b.set_state(task.initial)


def _at(**xs):
    return WorldState({n: Pose((x, 0.0, 0.0)) for n, x in xs.items()}, (), {})


def test_the_search_backs_up_to_the_step_that_last_moved_a_body_the_goal_gap_names():
    from lamp_pddl.solve.refine import backjump_step
    from lamp_pddl.task import GoalGap

    # states before steps 0..4 and the end: a moves in step 1, b in steps 0 and 3, c never
    states = [_at(a=0, b=0, c=0), _at(a=0, b=1, c=0), _at(a=1, b=1, c=0), _at(a=1, b=1, c=0),
              _at(a=1, b=2, c=0), _at(a=1, b=2, c=0)]
    assert backjump_step([GoalGap("a off", ("a",))], states) == 1
    assert backjump_step([GoalGap("b off", ("b",))], states) == 3
    # either of a and b could fill the one empty slot: back to the later; both needed: the earlier
    assert backjump_step([GoalGap("1 empty", ("a", "b"), 1)], states) == 3
    assert backjump_step([GoalGap("2 empty", ("a", "b"), 2)], states) == 1
    assert backjump_step([GoalGap("a off", ("a",)), GoalGap("b off", ("b",))], states) == 1
    # this plan never moves c: no sample of its steps mends that gap
    assert backjump_step([GoalGap("c off", ("c",))], states) is None
    assert backjump_step([GoalGap("2 empty", ("a", "c"), 2)], states) is None


def test_a_refined_end_that_misses_the_goal_geometrically_is_sampled_again_from_the_placement(setup):
    # the first refined end has can1 "off its goal": the search goes back to the placement
    # (the step that last moved can1), not to the retreat, and the next end is accepted
    from lamp_pddl.task import GoalGap

    _, task, plan = setup
    b, view = setup[0].backend, setup[0].view
    ends = []

    def end_check(state):
        ends.append(state)
        return [GoalGap("can1 off its goal", ("can1",))] if len(ends) == 1 else []

    refiner = Refiner(b, view)
    segments = refiner.refine(plan, task.initial, end_check=end_check)
    assert segments is not None and len(segments) == len(plan) and len(ends) == 2
    assert refiner.stats.failures["goal missed geometrically in the refined final state"] == 1
    assert refiner.stats.backtracks == 1
    first, second = (np.array(e.poses["can1"].position) for e in ends)
    assert np.linalg.norm(first - second) > 1e-4  # placed elsewhere
    assert segments[-1].states[-1] is ends[1]
    # one more sample each for the placement, the release and the retreat than a plain refinement
    plain = Refiner(b, view)
    assert plain.refine(plan, task.initial) is not None
    assert refiner.stats.samples == plain.stats.samples + 3

    # a gap naming a body the plan never moves ends the refinement at once
    stuck = Refiner(b, view)
    assert stuck.refine(plan, task.initial, end_check=lambda s: [GoalGap("can2 off", ("can2",))]) is None
    assert stuck.stats.samples == plain.stats.samples
    # a replan from a state the model deems done has no steps: its end is the start
    assert stuck.refine([], task.initial, end_check=lambda s: [GoalGap("can1 off", ("can1",))]) is None
    assert stuck.refine([], task.initial, end_check=lambda s: []) == []
    b.set_state(task.initial)
