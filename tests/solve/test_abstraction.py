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
