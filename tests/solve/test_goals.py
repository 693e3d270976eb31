"""Goal transcription: which object takes which slot of a structure, goals a model cannot say, and
relations that hold within the goal's tolerance."""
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

    from hand_models import askew_arch

    # the Jenga expert model has no place for an arch's cross block turned 45 degrees: of the
    # legs it can say where they stand, of the cross block nothing
    task = askew_arch()
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(load_any_model("expert:jenga"), task.scene, b.link_frames, b.grippers)
    with pytest.raises(GoalTranscriptionError, match=r"holds for block\d+ in the goal configuration \(the model cannot say"):
        transcribe(view, task, b.forward_kinematics(np.array(task.initial.joints)), np.random.default_rng(0))


STACK_DOMAIN = """(define (domain keva)
  (:requirements :strips :typing)
  (:types plank loc)
  (:predicates (loc_plank_0 ?a - loc ?b - plank) (loc_plank_1 ?a - loc ?b - plank)
               (plank_plank_0 ?a - plank ?b - plank) (plank_plank_1 ?a - plank ?b - plank))
  (:action stack
    :parameters (?a - plank ?b - plank)
    :precondition (and (plank_plank_0 ?a ?b))
    :effect (and (plank_plank_1 ?a ?b) (not (plank_plank_0 ?a ?b)))))
"""
STACK_RELATIONS = """schema: lamp_pddl.expert/1
domain: keva
relations:
  loc_plank_1:
    meaning: the plank lies at the marker
    position: {low: [-0.001, -0.001, -0.001], high: [0.001, 0.001, 0.001]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
  plank_plank_1:
    meaning: the plank lies on the other, released 1 mm above it (as a demonstrator places it)
    position: {low: [-0.001, -0.001, 0.0083], high: [0.001, 0.001, 0.0093]}
    orientation: [0.0, 0.0, 0.0, 1.0]
    tolerance: 0.05
"""


def _stack_goal(tmp_path, tolerance=None):
    import dataclasses

    import numpy as np

    from hand_models import load_hand_model
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView
    from lamp_pddl.solve.goals import transcribe
    from lamp_pddl.task import GoalTolerance

    task = get_domain("keva").test_task("flat_stack_5")  # slots 7.8 mm apart: no plank_plank_1 holds
    if tolerance is not None:
        task = dataclasses.replace(task, goal=dataclasses.replace(task.goal, tolerance=GoalTolerance(*tolerance)))
    model = load_hand_model(tmp_path, {"domain.pddl": STACK_DOMAIN, "expert.yaml": STACK_RELATIONS})
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    return transcribe(view, task, b.forward_kinematics(np.array(task.initial.joints)), np.random.default_rng(0))


def test_a_relation_within_half_the_goals_tolerance_of_a_slot_describes_it(tmp_path):
    goal = _stack_goal(tmp_path)
    on = sorted(args for p, args in goal if p == "plank_plank_1")
    # each plank on the one below (1 mm off its slot): the upper one relative to the lower one
    # only (the fold keeps the world vertical: the lower one is under the upper, no region);
    # not on the plank two below (8.8 mm where the slot is 15.6 mm: more than half the 1 cm tolerance)
    assert on == [(f"plank{i}", f"plank{i + 1}") for i in range(1, 5)]
    assert ("loc_plank_1", ("goal1", "plank1")) in goal


def test_a_tighter_goal_tolerance_leaves_the_stack_unsaid(tmp_path):
    import pytest

    from lamp_pddl.solve.goals import GoalTranscriptionError

    with pytest.raises(GoalTranscriptionError, match="plank2, plank3, plank4, plank5"):
        _stack_goal(tmp_path, tolerance=(0.0015, 0.1))
