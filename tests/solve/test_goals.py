"""Goal transcription: which object takes which slot of a structure, and goals a model cannot say."""
from lamp_pddl.domains import get_domain
from lamp_pddl.solve.goals import goal_configuration, natural_key


def test_names_compare_their_numbers_as_numbers():
    names = ["block10", "block2", "block1", "plank_10", "plank_9", "b", "block"]
    assert sorted(names, key=natural_key) == ["b", "block", "block1", "block2", "block10", "plank_9", "plank_10"]


def test_a_structures_slots_go_to_its_objects_in_the_order_the_scene_lists_them():
    task = get_domain("jenga").test_task("jenga_tower_12")
    state, used = goal_configuration(task)
    slots = [task.goal.anchor @ p for _, p in task.goal.slots]
    # the first layer takes blocks 1-3 (the supply row at the table's edge), not 1, 10 and 11
    for k, name in enumerate(["block1", "block2", "block3", "block10", "block12"]):
        i = int(name[5:]) - 1
        assert max(abs(a - b) for a, b in zip(state.poses[name].position, slots[i].position)) < 1e-9, (k, name)
    assert used == {f"block{i}" for i in range(1, 13)}


def test_a_goal_object_no_relation_names_is_an_error_naming_it():
    import numpy as np
    import pytest

    from lamp_pddl.expert import load_any_model
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView
    from lamp_pddl.solve.goals import GoalTranscriptionError, transcribe

    # the Jenga expert model has no blocks on end: of an arch it can say where the first leg
    # goes (at the marker, which stands on end with it), not the other leg or the cross
    task = get_domain("jenga").test_task("arch_3")
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(load_any_model("expert:jenga"), task.scene, b.link_frames, b.grippers)
    with pytest.raises(GoalTranscriptionError, match="block2, block3"):
        transcribe(view, task, b.forward_kinematics(np.array(task.initial.joints)), np.random.default_rng(0))
