"""The Jenga expert's arch structures (domains/jenga/end_slots.py): places, ways, headings, goals."""
import numpy as np
import pytest

from lamp_pddl.domains import get_domain
from lamp_pddl.domains.jenga import end_slots as es
from lamp_pddl.domains.jenga import expert_model as em
from lamp_pddl.domains.jenga import structures as st
from lamp_pddl.domains.keva.slots import lies_on, z_range
from lamp_pddl.expert import expert_dir, load_any_model
from lamp_pddl.geometry import Pose
from lamp_pddl.registry import create_backend
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.goals import GoalTranscriptionError, transcribe


def _places(name: str) -> tuple[list[Pose], list[es.Place]]:
    build, _ = st.TEST_STRUCTURES[name]
    poses = build(Pose())
    old = sorted(es.flat_place(s) for s in em.model_slots()[0])
    return poses, [es._snapped(es.place_of(poses[0].inverse() @ p), old) for p in poses]


def test_every_arch_block_has_a_numbered_place_and_building_by_height_keeps_every_rule():
    model = es.end_model()
    number = model.number()
    assert len(set(number.values())) == len(number) == len(em.model_slots()[0]) + len(model.new)
    assert list(model.new) == sorted(model.new) and min(number[p] for p in model.new) == len(em.model_slots()[0]) + 1
    for name in es.ARCHES:
        poses, places = _places(name)
        assert all(p in number for p in places), name
        for i, p in enumerate(poses):  # a block above the table lies on one of its structure, which knows it
            if z_range(p, es.HALF)[0] > 1e-3:
                below = [j for j in range(len(poses)) if lies_on(p, poses[j], es.HALF)]
                assert below and all(places[i] in model.above[places[j]] for j in below), (name, i)
        placed = set()
        for i in sorted(range(len(poses)), key=lambda i: z_range(poses[i], es.HALF)[1]):
            assert not set(model.above.get(places[i], ())) & placed, (name, i)
            placed.add(places[i])
    # the marker's own place is the flat model's slot at the marker, stood on end or laid flat
    at_marker = es.place_of(Pose())
    assert {w.kind for w in model.ways[at_marker]} == {"end", "flat"}
    assert number[at_marker] == em.model_slots()[0].index(em.Slot(0.0, 0.0, 0.0, False)) + 1


def test_a_block_on_end_is_stood_facing_a_wide_face_and_a_flat_one_laid_facing_across_it():
    model = es.end_model()
    rotation = {k: np.array(r).reshape(3, 3) for r, k in model.bases.items()}
    kinds = set()
    for place, way, base in model.actions():
        heading, up = rotation[base][0], rotation[base][2]
        np.testing.assert_allclose(up, way.up, atol=1e-9)
        axis = place.matrix()[:, 2 if way.kind == "end" else 1]  # a wide face's normal / across the block
        assert abs(abs(float(heading @ axis)) - 1.0) < 1e-6, (place, way, base)
        kinds.add(way.kind)
    assert kinds == {"end", "flat"}
    pddl = (expert_dir("jenga") / "domain.pddl").read_text()
    number = model.number()
    for place, way, base in model.actions():
        name = f"(:action {'stand' if way.kind == 'end' else 'place'}_at_slot_{number[place]}_{base}\n"
        text = pddl[pddl.index(name):]
        pre = text[:text.index(":effect")]
        assert f"(base_loc_{base} ?b ?m)" in pre
        assert ("(gripper_block_4 ?g ?p)" if way.kind == "end" else "(gripper_block_2 ?g ?p)") in pre


def test_places_that_look_alike_have_boxes_apart():
    """Two places of near orientation whose classifier boxes met would make the abstraction ambiguous."""
    model = es.end_model()
    slots, _ = em.model_slots()
    level = {es.flat_place(s): round(s.z / st.BH) for s in slots} | model.level
    ways = {es.flat_place(s): (es.Way("flat", es.UP_FLAT),) for s in slots} | model.ways
    places = sorted(ways)
    boxes = [es.place_boxes(p, ways[p], level[p])[0] for p in places]
    for i, a in enumerate(places):
        for j in range(i + 1, len(places)):
            b = places[j]
            cos = [(np.trace(a.matrix().T @ b.matrix() @ g) - 1) / 2 for g in es.SYMMETRIES]
            turn = float(np.arccos(np.clip(max(cos), -1, 1)))
            (alo, ahi), (blo, bhi) = boxes[i], boxes[j]
            assert turn > 0.1 or np.any(np.minimum(ahi, bhi) - np.maximum(alo, blo) < 0), (a, b)


def _goal(task):
    model = load_any_model("expert:jenga")
    backend = create_backend()
    backend.load(task.scene)
    view = TaskView.create(model, task.scene, backend.link_frames, backend.grippers)
    links = backend.forward_kinematics(np.array(task.initial.joints))
    return transcribe(view, task, links, np.random.default_rng(0))


@pytest.mark.parametrize("name", es.ARCHES)
def test_an_arch_goal_puts_each_block_at_its_place_and_legs_on_the_table_on_end(name):
    goal = _goal(get_domain("jenga").test_task(name))
    number = es.end_model().number()
    poses, places = _places(name)
    at = {args[1]: p for p, args in goal if p.startswith("loc_block_")}
    assert len(at) == len(places) and "loc_block_0" not in at.values()
    assert sorted(int(p.rsplit("_", 1)[1]) for p in at.values()) == sorted(number[p] for p in places)
    on_end = {args[1] for p, args in goal if p == "table_block_2"}
    legs = [p for p in poses if abs(p.rotation()[2, 0]) > 0.5 and z_range(p, es.HALF)[0] < 1e-3]
    assert len(on_end) == len(legs) and on_end <= set(at)


def test_the_stonehenge_is_not_modelled_and_its_goal_says_so():
    with pytest.raises(GoalTranscriptionError, match="cannot say"):
        _goal(get_domain("jenga").test_task("stonehenge_18"))


def test_the_expert_builds_an_arch_standing_its_legs_on_end_and_the_trajectory_validates(tmp_path):
    import json

    from lamp_pddl.cli.main import main

    task_file = get_domain("jenga").test_task("arch_3").save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:jenga", str(task_file), "-o", str(out), "--timeout", "120", "--quiet"]) == 0
    assert json.loads((out / "result.json").read_text())["status"] == "solved"
    steps = (out / "plan.txt").read_text().splitlines()
    assert sum(s.startswith("(stand_at_slot_") for s in steps) == 2  # the legs, by the side grasp
    assert sum(s.startswith("(place_at_slot_") for s in steps) == 1  # the cross block, laid flat
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0
