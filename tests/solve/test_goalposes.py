"""Goal poses as first placement candidates: offered once per step and state, never mirrored."""
import numpy as np
import pytest

from lamp_pddl.geometry import Pose


@pytest.fixture(scope="module")
def pi_tower():
    """A real backend with the Keva pi tower loaded, the expert's view of it, and its goal poses."""
    from lamp_pddl.domains import get_domain
    from hand_models import keva_relational
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView
    from lamp_pddl.solve.goals import goal_poses

    model = keva_relational()
    task = get_domain("keva").test_task("pi_tower_9")
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    return model, task, b, view, goal_poses(task)


def test_goal_poses_are_the_goal_configuration_and_a_region_goal_has_none(pi_tower):
    from lamp_pddl.domains import get_domain
    from lamp_pddl.solve.goals import goal_configuration, goal_poses

    _, task, _, _, poses = pi_tower
    built, used = goal_configuration(task)
    assert list(poses) == [f"plank{i}" for i in range(1, 10)] and set(poses) == used
    assert all(poses[n] == built.poses[n] for n in poses)
    assert goal_poses(get_domain("packing").test_task(2, 0)) == {}


def _placing_plank2(pi_tower, goal_first: bool, plank1: Pose):
    from lamp_pddl.scene import WorldState
    from lamp_pddl.solve.refine import Refiner

    model, task, b, view, poses = pi_tower
    gripper = b.forward_kinematics(np.array(task.initial.joints))[b.grippers[0]]
    top_grasp = Pose.normalized((0.0, 0.0, 0.0756), (-0.5, 0.5, 0.5, 0.5))  # plank in the hand's frame
    state = WorldState({**task.initial.poses, "plank1": plank1, "plank2": gripper @ top_grasp},
                       task.initial.joints, {b.grippers[0]: "plank2"})
    b.set_state(state)
    refiner = Refiner(b, view, goal_poses=poses)
    region = model.regions[("plank", "plank")][0]
    targets = refiner._region_targets("plank1", "plank2", region, state, "plank2", goal_first)
    b.set_state(task.initial)
    return [np.array((t @ top_grasp).position) for t in targets], refiner


def test_the_goal_pose_comes_first_and_the_relative_one_follows_the_reference_unmirrored(pi_tower):
    # plank1 stands 1 mm above its slot, laid half-turned (a plank looks the same): the goal
    # pose relative to it must use its frame nearest the goal's, or plank2 would go to the
    # mirror side of plank1 (the learned Keva pi's failure: "only 1 of 3 plank slots")
    from lamp_pddl.solve.refine import Refiner

    _, _, b, view, poses = pi_tower
    slot = poses["plank1"]
    # the equivalent turn of plank1 that would put plank2 farthest from its slot, were the relative
    # pose composed with plank1's frame as it is
    turn = max(Refiner(b, view)._symmetries("plank1"), key=lambda h: float(np.linalg.norm(
        np.subtract((slot @ h @ slot.inverse() @ poses["plank2"]).position, poses["plank2"].position))))
    assert np.linalg.norm(np.subtract((slot @ turn @ slot.inverse() @ poses["plank2"]).position,
                                      poses["plank2"].position)) > 0.05
    raised = Pose((slot.position[0], slot.position[1], slot.position[2] + 0.001), slot.quaternion) @ turn
    held, refiner = _placing_plank2(pi_tower, True, raised)
    goal = np.array(poses["plank2"].position)
    absolute = goal + [0.0, 0.0, refiner.cfg.goal_lift]
    relative = absolute + [0.0, 0.0, 0.001]  # on plank1 as it stands, 1 mm up
    is_goal = [np.allclose(p, absolute, atol=1e-6) or np.allclose(p, relative, atol=1e-6) for p in held]
    lead = is_goal.index(False)  # the goal candidates (in each equivalent turn, least wrist turn first) come first
    assert any(np.allclose(p, absolute, atol=1e-9) for p in held[:lead])
    assert any(np.allclose(p, relative, atol=1e-6) for p in held[:lead])
    assert not any(is_goal[lead:])  # and only there: nothing on plank1's mirror side

    plain, _ = _placing_plank2(pi_tower, False, raised)
    assert not any(np.allclose(p, absolute, atol=1e-3) or np.allclose(p, relative, atol=1e-3) for p in plain[:lead])  # the region's samples first


def test_each_step_and_state_is_offered_its_goal_poses_once(pi_tower):
    from lamp_pddl.solve.refine import Refiner

    _, task, b, view, poses = pi_tower

    class Step:
        def pddl(self):
            return "(a1 gripper1 plank2 plank1)"

    refiner = Refiner(b, view, goal_poses=poses)
    state, other = task.initial, type(task.initial)(dict(task.initial.poses), task.initial.joints, task.initial.held)
    assert refiner._goal_offer(Step(), state) and not refiner._goal_offer(Step(), state)
    assert refiner._goal_offer(Step(), other)  # another state (a backtrack from elsewhere) gets it again
    assert not Refiner(b, view)._goal_offer(Step(), state)  # no goal poses, nothing to offer
