"""Per-solve repair: a drive that loses what later steps need is lifted to a reset of the action."""
import numpy as np
import pytest

from lamp_pddl.pddl.structs import Problem
from lamp_pddl.solve.planners import OneshotPlanner
from lamp_pddl.solve.refine import Refiner
from lamp_pddl.solve.repair import describe, liftable, resets_for, with_resets, without_learned_resets
from lamp_pddl.solve.targets import _interleave
from lamp_pddl.solve.relaxation import relax

from hand_models import REACH_EXPERT, cafe_two_cans  # noqa: E402


def test_liftable_needs_one_step_object_and_a_region_relation():
    bodies = ["base", "can2"]
    assert liftable(bodies, {("base_can_2", ("base", "can1"))}) == (("base_can_2", 0, 0),)
    assert liftable(bodies, {("table_can_1", ("table1", "can2"))}) == (("table_can_1", 1, 1),)
    assert liftable(bodies, {("base_can_2", ("base", "can2"))}) is None  # both are step objects
    assert liftable(bodies, {("base_can_0", ("base", "can1"))}) is None  # the none relation
    assert liftable(bodies, {("free_base_can_1", ("base",))}) is None
    assert liftable(bodies, {("holding_gripper_can", ("gripper", "can1"))}) is None
    assert liftable(bodies, set()) is None
    # the held can rode along: not a side effect on objects the drive does not name
    assert liftable(["base", "table2"], {("table_can_1", ("table2", "can1"))}, held="can1") is None


@pytest.fixture(scope="module")
def reach(tmp_path_factory):
    return cafe_two_cans(tmp_path_factory.mktemp("reach"), REACH_EXPERT)


def test_a_drive_that_loses_a_needed_can_is_taken_reported_and_lifted(reach):
    b, view, task, domain, problem = reach
    objs = {o.name: o for o in problem.all_objects}

    def step(name, *args):
        return domain.operator_named(name).ground([objs[a] for a in args], domain.types)

    plan = [step("drive", "base1", "can1"), step("drive", "base1", "can2"), step("compare", "base1", "can1", "can2")]
    refiner = Refiner(b, view)
    assert refiner.refine(plan, task.initial) is None
    # the second drive reached can2 (no base pose keeps can1, 2.7 m away, in reach too) and the
    # refiner stopped there, reporting what the model did not predict
    assert refiner.divergence is not None and len(refiner.divergence[1]) == 2
    assert refiner.observed == (plan[1], (("base_can_1", 0, 0),))
    end = refiner.divergence[2]
    atoms = view.abstract(end, b.forward_kinematics(np.array(end.joints)))
    assert ("base_can_1", ("base", "can2")) in atoms and ("base_can_0", ("base", "can1")) in atoms

    resets = resets_for(domain, "drive", refiner.observed[1])
    assert [describe("drive", r) for r in resets] == ["drive: base_can_1 -> base_can_0 for every other can"]
    repaired = with_resets(domain, {"drive": resets})
    # leaving a model's learned resets out keeps those a solve observed
    assert without_learned_resets(repaired, {"drive": resets}).operator_named("drive").resets == tuple(resets)
    assert without_learned_resets(repaired, {}) == domain
    assert relax(repaired, {"base_can_0"}).operator_named("drive").resets == repaired.operator_named("drive").resets
    # the learned model promised both cans in reach; the repaired one knows better (real FD)
    near = domain.predicate_named("base_can_1")
    both = frozenset({near(objs["base1"], objs["can1"]), near(objs["base1"], objs["can2"])})
    for d, solvable in ((domain, True), (repaired, False)):
        plans = list(OneshotPlanner().plans(d, Problem("t", d, problem.objects, problem.init, both), 1, 30))
        assert bool(plans) == solvable
    # the rest-of-plan check follows the resets too: after the repaired drive to can2, a drive
    # back to can1 is applicable (the model now knows can1 left reach); unrepaired, it is not
    for d, applicable in ((domain, False), (repaired, True)):
        back = d.operator_named("drive").ground([objs["base1"], objs["can1"]], d.types)
        assert refiner.rest_applicable([plan[1] if d is domain else
                                        d.operator_named("drive").ground(plan[1].objects, d.types), back],
                                       refiner.divergence[1][0].states[-1]) == applicable


def test_a_step_that_only_leaves_a_base_region_drives_the_base_away(reach):
    from dataclasses import replace

    b, view, task, domain, problem = reach
    objs = {o.name: o for o in problem.all_objects}
    near, far = domain.predicate_named("base_can_1"), domain.predicate_named("base_can_0")
    drive = domain.operator_named("drive")
    (bv, cv) = drive.parameters
    leave = replace(drive, name="leave", preconditions=frozenset({near(bv, cv)}), add_effects=frozenset({far(bv, cv)}),
                    delete_effects=frozenset({near(bv, cv)}))
    refiner = Refiner(b, view)
    there = refiner.refine([drive.ground([objs["base1"], objs["can1"]], domain.types)], task.initial)
    assert there is not None
    at_can = there[-1].states[-1]
    step = leave.ground([objs["base1"], objs["can1"]], domain.types)
    kind, targets = refiner._plan_step(step, at_can)
    assert kind == "drive" and len(targets) == refiner.cfg.candidates
    here = np.array(at_can.joints[:2])
    assert all(0.39 <= np.linalg.norm(np.array(t.position[:2]) - here) <= 1.21 for t in targets)
    seg = refiner._attempt(step, at_can)
    assert seg is not None, refiner.stats.failures
    end = seg.states[-1]
    assert ("base_can_0", ("base", "can1")) in view.abstract(end, b.forward_kinematics(np.array(end.joints)))


def test_a_whole_body_reach_can_start_where_the_base_keeps_what_later_steps_need(reach):
    # the base seed of a reach that must keep "can1 in reach": a free base pose of that region,
    # the one nearest where the demos would stand
    b, view, task, domain, problem = reach
    refiner = Refiner(b, view)
    keep = {("base_can_1", ("base", "can1"))}
    here = np.array(task.initial.joints, float)
    refiner.rng = np.random.default_rng(7)
    q = refiner._kept_base_seed(task.initial, keep, here)
    assert q is not None and not b.config_collides(q)
    assert np.allclose(q[3:], here[3:])  # only the base joints move
    assert keep <= view.abstract(task.initial, b.forward_kinematics(q))
    far = here.copy()
    far[:2] = task.initial.poses["can1"].position[:2]
    far[0] += 3.0
    refiner.rng = np.random.default_rng(7)  # the same candidates: the nearest one to far is chosen
    q_far = refiner._kept_base_seed(task.initial, keep, far)
    assert np.hypot(*(q_far[:2] - far[:2])) <= np.hypot(*(q[:2] - far[:2])) + 1e-9
    assert refiner._kept_base_seed(task.initial, set(), here) is None
    # the same choice as checking the candidates one by one in their order, keeping a nearer one
    seen = []
    sample = refiner._base_targets
    refiner._base_targets = lambda *a: seen.append(sample(*a)) or seen[-1]
    links = b.forward_kinematics(here)
    for near in (here, far):
        seen.clear()
        q = refiner._kept_base_seed(task.initial, keep, near)
        best, best_d = None, np.inf
        for pose in _interleave(seen)[: 4 * refiner.cfg.candidates]:
            cand = refiner._with_base(task.initial.joints, pose)
            d = float(np.hypot(*(cand[:2] - near[:2])))
            if d < best_d and keep <= view.abstract(task.initial, refiner._base_moved(links, pose)) \
                    and not b.config_collides(cand):
                best, best_d = cand, d
        assert best is not None and np.array_equal(q, best)


def test_a_drive_whose_predicted_loss_cannot_lift_plans_no_motion(reach, monkeypatch):
    b, view, task, domain, problem = reach
    objs = {o.name: o for o in problem.all_objects}
    to_can2 = domain.operator_named("drive").ground([objs["base1"], objs["can2"]], domain.types)
    refiner = Refiner(b, view)
    kind, targets = refiner._plan_step(to_can2, task.initial, set())
    assert kind == "drive" and targets
    drives = []
    real = refiner._drive
    monkeypatch.setattr(refiner, "_drive", lambda pose: drives.append(pose) or real(pose))
    # "can2 out of reach" is what the drive's own effect deletes: no pose keeps it, and a
    # relation between two of the step's objects never lifts, so no drive is worth planning
    keep = {("base_can_0", ("base", "can2"))}
    assert refiner._drive_losing(to_can2, task.initial, targets, keep) is None
    assert drives == []
    # losing can1 (not a step object) lifts: a drive is planned and taken
    seg = refiner._drive_losing(to_can2, task.initial, targets, {("base_can_1", ("base", "can1"))})
    assert seg is not None and drives and refiner.observed == (to_can2, (("base_can_1", 0, 0),))


def test_a_drive_need_not_keep_where_the_carried_body_is_relative_to_what_stays_put(reach):
    b, view, task, domain, problem = reach
    refiner = Refiner(b, view)
    table = next(o.name for o in view.objects if o.type == "table")
    keep = {("table_can_1", (table, "can1")), ("base_can_1", ("base", "can1")), ("base_can_1", ("base", "can2")),
            ("gripper_can_1", ("gripper", "can1")), ("free_can_1", ("can1",)), ("table_can_1", (table, "can2"))}
    # carrying can1: its place on the table goes (the can rides along); its relations to the
    # robot's links, its own and the other can's stay
    assert refiner._carried_aside(keep, "can1") == keep - {("table_can_1", (table, "can1"))}
    assert refiner._carried_aside(keep, None) == keep
