"""Mobile-base reach: a drive looks ahead to the arm move after it (real Tiago, IK, OMPL)."""
from types import SimpleNamespace
from typing import NamedTuple

import numpy as np
import pytest

from lamp_pddl.solve.reach import MobileReach
from lamp_pddl.solve.refine import RefineConfig, Refiner
from lamp_pddl.solve.targets import TargetSampler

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


class _Named(NamedTuple):
    name: str


class _Atom(NamedTuple):
    predicate: _Named
    objects: tuple

    def pddl(self) -> str:
        return "(%s %s)" % (self.predicate.name, " ".join(o.name for o in self.objects))


def _atom(name: str, *args: str) -> _Atom:
    return _Atom(_Named(name), tuple(_Named(a) for a in args))


def _step(name: str, adds=(), deletes=()):
    return SimpleNamespace(name=name, add_effects=frozenset(adds), delete_effects=frozenset(deletes))


class _Looker(MobileReach, TargetSampler):
    """The parts of a refiner that decide what a drive looks ahead to, over a Dinner-like
    vocabulary: base, gripper, bowl, dining table, goal location."""
    gripper = "gripper"
    _body = {n: n for n in ("base", "gripper", "bowl", "table", "goal", "cup")}

    def _region_atom(self, name, a, b):
        return None if name.startswith(("free_", "holding_")) or name.endswith("_0") else name

    def _is_base(self, name):
        return name == "base"

    def _stays(self, name, held):
        return name not in ("base", "gripper") and name != held

    def _base_leave_targets(self, state, distance=(0.4, 1.2), turn=np.pi):
        return [("leave", distance, turn)]

    def _leave_targets(self, state):
        return [("hand",)]


def test_a_drive_looks_ahead_past_moves_relative_to_the_robot_to_the_placement():
    # Dinner: drive to the table, lower the carried bowl (relative to the base only), place it at
    # the goal. Looking ahead to the lowering parked the base where the goal was out of reach.
    state = SimpleNamespace(held={"gripper": "bowl"})
    drive = _step("drive", [_atom("base_table_2", "base", "table")])
    lower = _step("lower", [_atom("base_bowl_0", "base", "bowl"), _atom("base_gripper_0", "base", "gripper"),
                            _atom("free_base_bowl_1", "base")])
    place = _step("place", [_atom("loc_bowl_1", "goal", "bowl"), _atom("table_bowl_1", "table", "bowl"),
                            _atom("base_bowl_2", "base", "bowl")])
    looker = _Looker()
    assert looker._look_ahead([drive, lower, place], 0, state) is place
    assert looker._look_ahead([drive, place, lower], 0, state) is place
    # a release, a grasp or another drive first: the next step, as before
    release = _step("release", deletes=[_atom("holding_gripper_bowl", "gripper", "bowl")])
    assert looker._look_ahead([drive, lower, release, place], 0, state) is lower
    again = _step("drive2", [_atom("base_table_1", "base", "table")])
    assert looker._look_ahead([drive, lower, again, place], 0, state) is lower
    assert looker._look_ahead([drive, lower], 0, state) is lower
    assert looker._look_ahead([drive], 0, state) is None


def test_a_step_that_only_makes_room_in_front_of_the_base_is_a_short_drive():
    # the demos' first bit of driving off: the bowl just placed slides to the region's edge; an
    # arm move cannot make that room, and a whole-body one lost the tucked arm
    state = SimpleNamespace(held={})
    room = _step("room", [_atom("free_base_bowl_2", "base")])
    assert _Looker()._plan_step(room, state) == ("drive", [("leave", (0.05, 0.4), np.pi / 6)])
    hand_room = _step("hand_room", [_atom("free_gripper_bowl_1", "gripper")])
    assert _Looker()._plan_step(hand_room, state) == ("move", [("hand",)])
