"""Candidate targets: merging the candidate lists of a step's regions, ordering equivalent turns."""
import numpy as np
import pytest

from lamp_pddl.geometry import Pose, quat_from_axis_angle
from lamp_pddl.solve.targets import TargetSampler, _interleave, _upright


def test_interleave_takes_each_list_in_turn():
    assert _interleave([[1, 2, 3], ["a"], [], ["b", "c"]]) == [1, "a", "b", 2, "c", 3]
    assert _interleave([]) == []


def _turned(angle: float, axis=(1.0, 0.0, 0.0), x: float = 0.0) -> Pose:
    return Pose.normalized((x, 0.0, 0.0), quat_from_axis_angle(np.array(axis), angle))


def test_equivalent_turns_least_wrist_turn_first_and_every_samples_best_before_any_second():
    hand = Pose()
    a = [_turned(np.pi, x=1), _turned(0.2, x=1)]  # sample 1: upside down, nearly as the hand is
    b = [_turned(0.5, x=2), _turned(2.5, x=2)]
    out = TargetSampler._nearest_turn_first([a, b], hand)
    assert [p.position[0] for p in out] == [1, 2, 2, 1]
    assert out[0] is a[1] and out[1] is b[0] and out[2] is b[1] and out[3] is a[0]


def test_samples_without_equivalent_turns_keep_their_order():
    hand = Pose()
    groups = [[_turned(2.0, x=1)], [_turned(0.1, x=2)], [_turned(1.0, x=3)]]
    assert [p.position[0] for p in TargetSampler._nearest_turn_first(groups, hand)] == [1, 2, 3]


def test_upright_accepts_a_yawed_or_slightly_tilted_base_but_not_a_turned_over_one():
    assert _upright(_turned(1.3, axis=(0, 0, 1)))
    assert _upright(_turned(0.1))
    assert not _upright(_turned(np.pi))
    assert not _upright(_turned(np.pi / 2, axis=(0, 1, 0)))


def test_a_held_body_placed_relative_to_a_symmetric_one_is_tried_on_every_side_of_it():
    # "a leg on the middle of a cross plank" (relational Keva fixture): the cross plank looks the same
    # turned over, so a sample's cross frame is one of four; each puts the leg on another side
    # of the plank. The candidates must include the leg standing on top, not only hanging under it.
    from lamp_pddl.domains import get_domain
    from hand_models import keva_relational
    from lamp_pddl.registry import create_backend
    from lamp_pddl.scene import WorldState
    from lamp_pddl.solve.abstraction import TaskView
    from lamp_pddl.solve.goals import goal_configuration
    from lamp_pddl.solve.refine import Refiner

    model = keva_relational()
    task = get_domain("keva").test_task("pi_tower_9")
    built, _ = goal_configuration(task)
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    gripper = b.forward_kinematics(np.array(task.initial.joints))[b.grippers[0]]
    top_grasp = Pose.normalized((0.0, 0.0, 0.0756), (-0.5, 0.5, 0.5, 0.5))  # plank in the hand's frame
    poses = dict(task.initial.poses)
    poses.update({n: built.poses[n] for n in ("plank4", "plank5", "plank6")})  # one pi with its cross
    poses["plank8"] = gripper @ top_grasp
    state = WorldState(poses, task.initial.joints, {b.grippers[0]: "plank8"})
    b.set_state(state)
    refiner = Refiner(b, view)
    across = model.regions[("plank", "plank")][1]
    targets = refiner._region_targets("plank8", "plank6", across, state, "plank8")
    cross_z = poses["plank6"].position[2]
    legs = [(t @ top_grasp).position[2] - cross_z for t in targets]
    assert len(targets) >= 4 * refiner.cfg.candidates
    assert max(legs) > 0.06 and min(legs) < -0.06  # on top of the cross and under it

    # a plank standing where the leg would hang under the cross: the turns that put the held
    # plank inside it are left out (IK would only find poses in collision), the others stay
    under = min(targets, key=lambda t: (t @ top_grasp).position[2]) @ top_grasp
    state = WorldState({**poses, "plank7": under}, task.initial.joints, {b.grippers[0]: "plank8"})
    b.set_state(state)
    refiner = Refiner(b, view)
    targets = refiner._region_targets("plank8", "plank6", across, state, "plank8")
    held = [(t @ top_grasp).position for t in targets]
    inside = [p for p in held if np.hypot(*(np.subtract(p, under.position)[:2])) < 0.02
              and abs(p[2] - under.position[2]) < 0.01]
    assert inside == [] and max(p[2] for p in held) - cross_z > 0.06
    b.set_state(task.initial)


@pytest.fixture(scope="module")
def keva_hand():
    """A real backend and the relational Keva fixture's view on the pi tower, and the hand's pose
    there: what the leave-target tests sample from."""
    from lamp_pddl.domains import get_domain
    from hand_models import keva_relational
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView

    task = get_domain("keva").test_task("pi_tower_9")
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(keva_relational(), task.scene, b.link_frames, b.grippers)
    return task, b, view, b.forward_kinematics(np.array(task.initial.joints))[b.grippers[0]]


def test_a_held_body_is_lifted_highest_first_and_an_empty_hand_keeps_the_samplers_order(keva_hand):
    # the drive after a lift must clear the furniture it approaches (a Dinner glass lifted 5 cm
    # off the side table hit the dining table's edge at every base pose the drive sampled)
    from lamp_pddl.scene import WorldState
    from lamp_pddl.solve.refine import Refiner

    task, b, view, hand = keva_hand
    held = WorldState(dict(task.initial.poses), task.initial.joints, {b.grippers[0]: "plank1"})
    n = Refiner(b, view).cfg.candidates

    def lifts(state):
        refiner = Refiner(b, view)  # the same seed: the same random draws
        return [t.position[2] - hand.position[2] for t in refiner._leave_targets(state)][:n]

    free, carried = lifts(task.initial), lifts(held)
    assert len(free) == n and min(free) >= 0.03 - 1e-9 and max(free) <= 0.15 + 1e-9
    assert free != sorted(free, reverse=True)  # an empty hand: the sampler's order
    assert carried == sorted(free, reverse=True)  # holding: the same lifts, highest first


def test_after_the_lifts_the_hand_may_leave_any_way(keva_hand):
    # from a carrying pose close to the body the arm reaches no higher (the Dinner bowl), and a
    # whole-body reach, the only other way out, moved the base off the table the placement needed
    from lamp_pddl.solve.refine import Refiner

    task, b, view, hand = keva_hand
    refiner = Refiner(b, view)
    n = refiner.cfg.candidates
    ways = np.array([t.position for t in refiner._leave_targets(task.initial)][n:]) - np.array(hand.position)
    assert len(ways) == n
    lengths = np.linalg.norm(ways, axis=1)
    assert lengths.min() >= 0.03 - 1e-9 and lengths.max() <= 0.15 + 1e-9
    assert (ways[:, 2] < 0).any() and (np.abs(ways[:, :2]).max(axis=1) > 0.08).any()  # down, and further aside


STRETCH_EXPERT = {
    "domain.pddl": """(define (domain cafe_stretch)
 (:requirements :strips :typing)
 (:types base gripper table can)
 (:predicates (base_gripper_0 ?b - base ?g - gripper) (base_gripper_1 ?b - base ?g - gripper))
 ; stretch the arm ahead of the base (a learned Cafe placement ends so)
 (:action stretch
  :parameters (?b - base ?g - gripper)
  :precondition (and (base_gripper_0 ?b ?g))
  :effect (and (base_gripper_1 ?b ?g) (not (base_gripper_0 ?b ?g)))))
""",
    "expert.yaml": """schema: lamp_pddl.expert/1
domain: cafe
relations:
  base_gripper_1:
    meaning: the hand 80-86 cm ahead of the base, 74-78 cm up
    position: {low: [0.80, -0.03, 0.74], high: [0.86, 0.03, 0.78]}
""",
}


def test_a_reach_whose_step_says_where_the_hand_ends_relative_to_the_base_starts_the_base_there(tmp_path):
    # a whole-body reach's base seed: where the step's arm pose relative to the base holds for
    # the hand's target, not where the base stands now (a learned Cafe placement seeded
    # without it failed 118 of 135 tries in one solve, docs/results/structures.md)
    from hand_models import cafe_two_cans

    from lamp_pddl.solve.refine import Refiner

    b, view, task, domain, problem = cafe_two_cans(tmp_path, STRETCH_EXPERT)
    objs = {o.name: o for o in problem.all_objects}
    step = domain.operator_named("stretch").ground([objs["base1"], objs["gripper1"]], domain.types)
    refiner = Refiner(b, view)
    here = np.array(task.initial.joints, float)
    target = Pose((3.0, -1.5, 0.76))
    for seed in range(5):
        refiner.rng = np.random.default_rng(seed)
        q = refiner._base_seed(task.initial, target, step)
        assert np.allclose(q[3:], here[3:])  # only the base joints move
        base = b.forward_kinematics(q)["base"]
        rel = base.inverse() @ target
        assert 0.80 - 1e-6 <= rel.position[0] <= 0.86 + 1e-6 and abs(rel.position[1]) <= 0.03 + 1e-6, rel.position
    # without the step, the seed of before: no base-body region in this model, so the base
    # where it stands
    assert np.allclose(refiner._base_seed(task.initial, target, None), here)


def test_hand_poses_with_the_tool_point_inside_the_table_are_left_out_and_the_palm_on_top_stays():
    # a block lying flat looks the same turned over, so a grasp region sampled about it comes
    # with the hand under the block too: inside the table. Those turns are no candidates (the
    # learned Jenga arch_3 tried only them in every whole-body reach, docs/results/structures.md)
    from types import SimpleNamespace

    from lamp_pddl.domains import get_domain
    from lamp_pddl.expert import load_any_model
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView
    from lamp_pddl.solve.refine import Refiner

    task = get_domain("jenga").test_task("arch_3")
    b = create_backend()
    b.load(task.scene)
    b.set_state(task.initial)
    view = TaskView.create(load_any_model("expert:jenga"), task.scene, b.link_frames, b.grippers)
    refiner = Refiner(b, view)
    top = 0.46  # the table's top
    block = task.initial.poses["block2"]
    approach = refiner._region_atom("gripper_block_1", refiner.gripper, "block2")
    targets = refiner._region_targets(refiner.gripper, "block2", approach, task.initial, None)
    names = view.pddl_names()  # the grasp of the palm on the top face (the model has others: the top grasp's
    # hand is beside a lying block's end face)
    held = SimpleNamespace(predicate=SimpleNamespace(name="gripper_block_2"), pddl=lambda: "(gripper_block_2)",
                           objects=(SimpleNamespace(name=names[refiner.gripper]), SimpleNamespace(name=names["block2"])))
    grasps = refiner._grasp_targets(SimpleNamespace(add_effects=(held,)), "block2", task.initial)
    for poses in (targets, grasps):
        z = np.array([p.position[2] for p in poses])
        assert len(poses) >= refiner.cfg.candidates and z.min() > top - 0.002, z.min()
        assert np.allclose(z, block.position[2] + 0.0245, atol=0.002)  # the palm on the top face
        assert all(p.rotation()[2, 1] < -0.99 for p in poses)  # palm down (the model's tool y)
    fingers = {tuple(np.round(p.rotation()[:2, 2], 1) + 0.0) for p in targets}
    assert fingers == {(0.0, 1.0), (0.0, -1.0)}  # across the block, either way: both turns kept
    b.set_state(task.initial)
