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
from lamp_pddl.solve.goals import transcribe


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
    assert {w.kind for w in model.ways[at_marker]} == {"end", "flat", "top"}  # the stonehenge's first leg too
    assert number[at_marker] == em.model_slots()[0].index(em.Slot(0.0, 0.0, 0.0, False)) + 1


def test_a_block_on_end_is_stood_facing_a_wide_face_and_a_flat_one_laid_facing_across_it():
    model = es.end_model()
    rotation = {k: np.array(r).reshape(3, 3) for (r, _), k in model.bases.items()}
    kinds = set()
    for place, way, base in model.actions():
        heading, up = rotation[base][0], rotation[base][2]
        np.testing.assert_allclose(up, way.up, atol=1e-9)
        axis = place.matrix()[:, 2 if way.kind == "end" else 1]  # a wide face's normal / across the block
        assert abs(abs(float(heading @ axis)) - 1.0) < 1e-4, (place, way, base)  # rounded to 3 digits
        if way.toward:  # a ring's block is put from outside it, facing its centre
            assert float(heading @ (np.array(way.toward) - np.array(place.position))) > 0.1, (place, way)
        kinds.add(way.kind)
    assert kinds == {"end", "flat", "top"}
    pddl = (expert_dir("jenga") / "domain.pddl").read_text()
    number = model.number()
    for place, way, base in model.actions():
        verb = {"end": "stand", "flat": "place", "top": "stand_top"}[way.kind]
        text = pddl[pddl.index(f"(:action {verb}_at_slot_{number[place]}_{base}\n"):]
        pre = text[:text.index(":effect")]
        assert f"(base_loc_{base} ?b ?m)" in pre
        held = {"end": 4, "flat": 2, "top": 6}[way.kind]  # the side grasp, the palm grasp, the top grasp
        assert f"(gripper_block_{held} ?g ?p)" in pre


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


def test_a_ring_leg_waits_for_no_cross_block_but_goes_up_before_those_beside_it():
    model = es.end_model()
    number = model.number()
    poses, places = _places("stonehenge_18")
    legs = [i for i, p in enumerate(poses) if abs(p.rotation()[2, 0]) > 0.5]
    crosses = [i for i in range(len(poses)) if i not in legs]
    assert len(legs) == 12 and len(crosses) == 6
    for i in legs:  # the cross block of the next arch, at the ring's corner 3.5 cm off: one each
        room = model.in_the_way[places[i]]
        assert len(room) == 1 and places.index(room[0]) in crosses and room[0] not in model.above[places[i]]
    pddl = (expert_dir("jenga") / "domain.pddl").read_text()
    for i in legs:
        for p, w, base in model.actions():
            if p == places[i] and w.kind == "top":
                text = pddl[pddl.index(f"(:action stand_top_at_slot_{number[p]}_{base}\n"):]
                pre = text[:text.index(":effect")]
                assert f"(free_loc_block_{number[model.in_the_way[p][0]]} ?m)" in pre
    # a base facing the ring from outside is sampled so that each of its places is in reach
    rotation = {k: np.array(r).reshape(3, 3) for (r, _), k in model.bases.items()}
    boxes = model.base_boxes()
    for p, w, k in model.actions():
        if w.toward:
            _, _, slo, shi = boxes[k]
            for corner in (slo, shi):
                ahead, left = (corner + rotation[k] @ np.array(p.position))[:2]
                assert 0.6 < ahead < 0.95 and abs(left) < 0.12, (p, k, ahead, left)


def _abstract(task, poses, base):
    from lamp_pddl.scene import WorldState

    backend = create_backend()
    backend.load(task.scene)
    view = TaskView.create(load_any_model("expert:jenga"), task.scene, backend.link_frames, backend.grippers)
    q = np.array(task.initial.joints)
    q[:3] = base
    return view.abstract(WorldState(poses, tuple(q), task.initial.held), backend.forward_kinematics(q))


def test_the_staging_spot_at_either_end_of_the_table_is_a_relation_of_its_own():
    from lamp_pddl.domains.jenga import TABLE_H

    task = get_domain("jenga").test_task("stonehenge_18")
    for x, heading in ((0.765, 0.0), (1.235, np.pi)):  # either end: the table's halves are alike
        poses = dict(task.initial.poses)
        poses["block18"] = st.on_end(x, 0.0, TABLE_H, 0.0)
        atoms = _abstract(task, poses, (x - 0.645 if heading == 0.0 else x + 0.645, 0.0, heading))
        assert ("table_block_3", ("table", "block18")) in atoms and ("free_table_block_3", ("table",)) not in atoms
        assert ("base_table_1", ("base", "table")) in atoms
    poses = dict(task.initial.poses)
    poses["block18"] = st.on_end(1.0, 0.1, TABLE_H, 0.0)  # on end elsewhere: table_block_2, and room at the spot
    atoms = _abstract(task, poses, (0.0, 0.0, 0.0))
    assert ("table_block_2", ("table", "block18")) in atoms and ("free_table_block_3", ("table",)) in atoms
    assert ("base_table_0", ("base", "table")) in atoms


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


def test_the_expert_stands_a_ring_leg_at_the_staging_spot_and_puts_it_by_the_top_grasp(tmp_path):
    import json
    from dataclasses import replace

    from lamp_pddl.cli.main import main

    # the stonehenge's first leg (the marker's) and the arch opposite it (two legs, a cross block), from
    # the supply's two outer columns: a middle-column block's palm grasp is out of reach until a
    # neighbour has gone, and which block Fast Downward picks first is its own choice
    ring = get_domain("jenga").test_task("stonehenge_18")
    outer = {n for n, p in ring.initial.poses.items() if n.startswith("block") and abs(p.position[0] - 1.0) > 0.1}
    scene = replace(ring.scene, movable=tuple(m for m in ring.scene.movable if m.type != "block" or m.name in outer))
    initial = replace(ring.initial, poses={n: p for n, p in ring.initial.poses.items() if not n.startswith("block") or n in outer})
    task = replace(ring, name="ring_arch_4", scene=scene, initial=initial,
                   goal=replace(ring.goal, slots=tuple(ring.goal.slots[i] for i in (0, 9, 10, 11))))
    task_file = task.save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:jenga", str(task_file), "-o", str(out), "--timeout", "120", "--quiet"]) == 0
    assert json.loads((out / "result.json").read_text())["status"] == "solved"
    steps = (out / "plan.txt").read_text().splitlines()
    staged = [s.split()[3] for s in steps if s.startswith("(stand_at_staging ")]
    topped = [s.split()[3] for s in steps if s.startswith("(stand_top_at_slot_")]
    assert len(topped) >= 2 and set(topped) <= set(staged)  # each leg by the top grasp was staged first
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0
