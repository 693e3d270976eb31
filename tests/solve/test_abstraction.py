"""The task seen through a model: free-volume relations of object types a scene does not have."""
from dataclasses import replace

import numpy as np

from lamp_pddl.domains import get_domain
from lamp_pddl.expert import load_any_model
from lamp_pddl.registry import create_backend
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.abstraction import TaskView


def _view(scene, joints):
    b = create_backend()
    b.load(scene)
    model = load_any_model("expert:packing")
    return TaskView.create(model, scene, b.link_frames, b.grippers), b.forward_kinematics(np.array(joints))


def test_a_scene_without_cans_leaves_the_hand_room_for_a_can():
    task = get_domain("packing").test_task(1, 0)
    empty = replace(task.scene, movable=())
    view, links = _view(empty, task.initial.joints)
    atoms = view.abstract(WorldState({}, task.initial.joints, {"gripper": None}), links)
    assert {("free_gripper_can_1", ("gripper",)), ("free_gripper_can_2", ("gripper",))} <= atoms
    assert not [a for a in atoms if a[0].startswith("gripper_can_")]


def test_with_cans_the_free_relations_come_from_the_classifiers_only():
    task = get_domain("packing").test_task(1, 0)
    view, links = _view(task.scene, task.initial.joints)
    assert view.vacuous_free() == frozenset()
    assert ("free_gripper_can_2", ("gripper",)) in view.abstract(task.initial, links)


def test_many_states_in_one_pass_give_each_state_its_own_abstraction():
    # the refiner checks a thousand candidate placements at once; each must come out as alone
    from lamp_pddl.geometry import Pose

    task = get_domain("packing").test_task(3, 0)
    view, links = _view(task.scene, task.initial.joints)
    rng = np.random.default_rng(0)
    states = []
    for k in range(12):
        poses = dict(task.initial.poses)
        can = f"can{1 + k % 3}"
        p = poses[can]
        poses[can] = Pose(tuple(np.asarray(p.position) + rng.normal(0, 0.05, 3)), p.quaternion)
        held = {"gripper": can if k % 4 == 0 else None}
        states.append((WorldState(poses, task.initial.joints, held), links))
    many = view.abstract_many(states)
    assert many == [view.abstract(s, lk) for s, lk in states]
    assert len(set(many)) > 1 and view.abstract_many([]) == []
