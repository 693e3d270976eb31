"""Hand-written expert models: loading, their hand-coded regions, and solving with the same engine."""
import json
import shutil
import tomllib
from pathlib import Path

import numpy as np
import pytest

from lamp_pddl.cli.main import main
from lamp_pddl.domains import get_domain
from lamp_pddl.errors import InputError
from lamp_pddl.expert import BoxRegion, expert_dir, load_any_model, load_expert
from lamp_pddl.geometry import quat_multiply
from lamp_pddl.learn.model import LearnedModel
from lamp_pddl.learn.objects import learner_objects
from lamp_pddl.learn.relposes import rotation_feature
from lamp_pddl.registry import create_backend
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.goals import transcribe

ROOT = Path(__file__).resolve().parents[1]
PACKING = get_domain("packing")


def test_every_expert_directory_is_installed_as_package_data():
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    for d in sorted((ROOT / "domains").glob("*/expert")):
        assert "expert/*" in data.get(f"lamp_pddl.domains.{d.parent.name}", []), d


def test_packing_expert_loads_as_a_model_with_its_hand_written_actions():
    model = load_any_model("expert:packing")
    assert isinstance(model, LearnedModel)
    assert sorted(a.name for a in model.actions) == ["approach", "grasp", "lift", "place", "release", "retreat"]
    assert {t: len(rs) for t, rs in model.regions.items()} == {
        ("box", "can"): 1, ("gripper", "can"): 2, ("table", "can"): 1}
    assert all(isinstance(r, BoxRegion) for rs in model.regions.values() for r in rs)
    domain = model.to_domain()
    place = domain.operator_named("place")
    assert {a.predicate.name for a in place.preconditions} == {"gripper_can_2", "table_can_0", "box_can_0"}


def test_expert_classifiers_abstract_a_packing_scene():
    model = load_expert(expert_dir("packing"))
    task = PACKING.test_task(3, 0)
    view, links = _view_of(model, task)
    init = view.abstract(task.initial, links)
    for can in ("can1", "can2", "can3"):
        assert ("table_can_1", ("table", can)) in init
        assert ("box_can_0", ("box1", can)) in init
        assert ("gripper_can_0", ("gripper", can)) in init
    assert ("free_gripper_can_2", ("gripper",)) in init


def test_box_region_samples_are_members_and_outside_poses_are_not():
    model = load_any_model("expert:packing")
    box = model.regions[("box", "can")][0]
    x = box.sample(200, np.random.default_rng(0))
    assert np.all(box.score(x) >= 0)
    assert np.all(np.abs(x[:, :2]) <= 0.042) and np.allclose(x[:, 3:], [0, 0, 1])
    far = x.copy()
    far[:, 0] += 0.2
    tilted = x.copy()
    tilted[:, 3:] = [0.0, np.sin(0.3), np.cos(0.3)]
    assert np.all(box.score(far) < 0) and np.all(box.score(tilted) < 0)


def _view_of(model, task) -> tuple[TaskView, dict]:
    """The task through the model on a real backend: its view and the robot's links at the start."""
    b = create_backend()
    b.load(task.scene)
    return TaskView.create(model, task.scene, b.link_frames, b.grippers), b.forward_kinematics(np.array(task.initial.joints))


def _copy(tmp_path) -> Path:
    d = tmp_path / "expert"
    shutil.copytree(expert_dir("packing"), d)
    return d


def test_a_predicate_without_a_region_is_refused_naming_the_file(tmp_path):
    d = _copy(tmp_path)
    text = (d / "domain.pddl").read_text().replace("(box_can_1 ?b - box ?c - can)",
                                                  "(box_can_1 ?b - box ?c - can) (box_can_2 ?b - box ?c - can)")
    (d / "domain.pddl").write_text(text)
    with pytest.raises(InputError) as exc:
        load_expert(d)
    assert "box_can_2" in str(exc.value) and "domain.pddl" in str(exc.value)


def test_an_expert_domain_may_use_holding_relations_over_a_gripper_pair(tmp_path):
    d = _copy(tmp_path)
    pddl = (d / "domain.pddl").read_text()
    (d / "domain.pddl").write_text(pddl.replace("(free_gripper_can_1 ?g - gripper)",
                                                "(holding_gripper_can ?g - gripper ?c - can) (free_gripper_can_1 ?g - gripper)"))
    model = load_expert(d)
    assert model.holding_pairs == (("gripper", "can"),)
    task = get_domain("packing").test_task(1, 0)
    view, links = _view_of(model, task)
    state = task.initial
    assert not any(p == "holding_gripper_can" for p, _ in view.abstract(state, links))
    held = type(state)(state.poses, state.joints, {"gripper": "can1"})
    assert ("holding_gripper_can", ("gripper", "can1")) in view.abstract(held, links)
    # over a pair that is not a gripper pair it is refused
    (d / "domain.pddl").write_text(pddl.replace("(free_gripper_can_1 ?g - gripper)",
                                                "(holding_box_can ?b - box ?c - can) (free_gripper_can_1 ?g - gripper)"))
    with pytest.raises(InputError, match="holding_box_can"):
        load_expert(d)


@pytest.mark.parametrize("edit, field", [
    (("low: [-0.042, -0.042, 0.0295]", "low: [0.1, -0.042, 0.0295]"), "relations.box_can_1"),
    (("box_can_1:", "box_can_3:"), "relations"),
    (("schema: lamp_pddl.expert/1", "schema: lamp_pddl.expert/9"), "schema"),
    (("    tolerance: 0.05\n  table_can_1:", "    tolerance: 0.05\n    sample: {low: [0, 0, 0.1], high: [0, 0, 0.2]}\n"
      "  table_can_1:"), "relations.gripper_can_2.sample"),  # a sample box outside the region's box
])
def test_bad_expert_yaml_names_file_and_field(tmp_path, edit, field):
    d = _copy(tmp_path)
    y = d / "expert.yaml"
    y.write_text(y.read_text().replace(*edit))
    with pytest.raises(InputError) as exc:
        load_expert(d)
    assert exc.value.field.startswith(field) and str(y) in str(exc.value)


def test_unknown_expert_domain_is_a_clear_error():
    with pytest.raises(InputError, match="unknown domain"):
        load_any_model("expert:nosuch")


def test_packing_expert_solves_two_cans_through_the_cli(tmp_path):
    task_file = PACKING.test_task(2, 1).save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:packing", str(task_file), "-o", str(out), "--timeout", "120"]) == 0
    result = json.loads((out / "result.json").read_text())
    assert result["status"] == "solved" and result["plan_length"] == 12
    assert (out / "plan.txt").read_text().splitlines()[0].startswith("(approach gripper1 can")
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0


CAFE = get_domain("cafe")


def test_cafe_expert_abstracts_the_start_tucked_with_every_can_on_its_surface_out_of_reach():
    model = load_any_model("expert:cafe")
    drive = model.to_domain().operator_named("drive_to_table_can")
    # a drive takes every other can, table and counter out of reach: hand-written resets
    assert sorted(r.predicate.name for r in drive.resets) == ["base_can_1", "base_can_2", "base_counter_1",
                                                              "base_table_1"]
    task = CAFE.test_task(3, 2, 0)
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    init = view.abstract(task.initial, b.forward_kinematics(np.array(task.initial.joints)))
    assert ("base_gripper_1", ("base", "gripper")) in init
    from lamp_pddl.domains.cafe import _supporting_surface

    for can, pose in task.initial.poses.items():
        surface = _supporting_surface(task.scene, pose)
        assert (f"{surface.spec.type}_can_1", (surface.name, can)) in init
        assert ("base_can_0", ("base", can)) in init
    # the carry pose holding a can is base_gripper_2, the can out of reach relations
    q = np.array(task.initial.joints, float)
    from lamp_pddl.domains.cafe.tiago import CARRY_ARM

    q[3:] = CARRY_ARM["side"]
    carry = view.abstract(task.initial, b.forward_kinematics(q))
    assert ("base_gripper_2", ("base", "gripper")) in carry and ("base_gripper_1", ("base", "gripper")) not in carry


def test_cafe_expert_solves_two_cans_with_a_mobile_base_and_the_trajectory_validates(tmp_path):
    task_file = CAFE.test_task(2, 2, 0).save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:cafe", str(task_file), "-o", str(out), "--timeout", "180"]) == 0
    result = json.loads((out / "result.json").read_text())
    assert result["status"] == "solved"
    steps = (out / "plan.txt").read_text().splitlines()
    # per can: drive, approach, grasp, carry, drive, place, release, retreat (a drive is skipped
    # when the can is already in reach; Fast Downward's satisficing plan may hold a needless drive)
    assert 12 <= result["plan_length"] == len(steps) <= 18
    assert sum(s.startswith("(grasp") for s in steps) == 2
    assert steps[0].startswith("(drive_to_table_can base1 gripper1 can")
    assert sum(s.startswith("(place_on_table") for s in steps) == 2
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0


def test_a_region_with_any_turn_samples_all_around_and_ignores_the_turn():
    model = load_any_model("expert:dinner")
    reach = model.regions[("base", "loc")][0]
    assert reach.any_turn and reach.rotation.shape == (6,)  # a marker has no symmetry: two frame columns
    x = reach.sample(400, np.random.default_rng(1))
    assert np.all(reach.score(x) >= 0)
    turns = np.arctan2(x[:, 4], x[:, 3])  # the marker's x axis in the base frame
    assert np.histogram(turns, bins=4, range=(-np.pi, np.pi))[0].min() > 60
    tilted = x.copy()
    tilted[:, 5:6], tilted[:, 3:5] = 0.5, tilted[:, 3:5] * np.sqrt(0.75)  # its y column tips up
    assert np.all(reach.score(tilted) < 0)


def test_dinner_expert_sets_a_bowl_and_a_glass_and_the_trajectory_validates(tmp_path):
    task_file = get_domain("dinner").test_task(1, 1, 0).save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:dinner", str(task_file), "-o", str(out), "--timeout", "180"]) == 0
    result = json.loads((out / "result.json").read_text())
    assert result["status"] == "solved"
    steps = (out / "plan.txt").read_text().splitlines()
    for i, s in enumerate(steps):  # every placement is let go of right after, at the same goal location
        if s.startswith("(place_"):
            kind, obj, goal = s.split()[0][len("(place_"):], s.split()[3], s.split()[4]
            assert steps[i + 1] == f"(release_{kind} gripper1 {obj} {goal}"
    assert sum(s.startswith("(place_bowl") for s in steps) == 1 and sum(s.startswith("(place_glass") for s in steps) == 1
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0


def test_a_sample_box_draws_inside_itself_while_the_region_classifies_its_whole_box():
    model = load_any_model("expert:keva")
    for slot in model.regions[("loc", "plank")]:  # "the plank at slot k of the marker"
        x = slot.sample(300, np.random.default_rng(0))
        assert np.all((x[:, :3] >= slot.sample_low) & (x[:, :3] <= slot.sample_high))
        assert np.all(slot.sample_high - slot.sample_low <= 0.001 + 1e-12)  # 0.5 mm either way
        edge = x.copy()
        edge[:, :3] = slot.low + 0.0005  # near the classifier's corner, far outside the sampler's
        assert np.all(slot.score(x) >= 0) and np.all(slot.score(edge) >= 0)


def test_any_turn_of_a_box_that_equals_itself_turned_over_compares_only_its_vertical():
    # table_plank_2: a plank on end on the table, any yaw, either end up; lying flat it is not
    model = load_any_model("expert:keva")
    on_end = model.regions[("table", "plank")][1]
    scene = get_domain("keva").training_scene()
    plank = next(o for o in learner_objects(scene, (), "x") if o.type == "plank")
    rng = np.random.default_rng(3)

    def feats(quats):
        rot = np.array([rotation_feature(plank, np.asarray(q, float)) for q in quats])
        return np.concatenate([np.tile([0.1, 0.1, 0.084], (len(quats), 1)), rot], axis=1)

    up = (0.0, -np.sqrt(0.5), 0.0, np.sqrt(0.5))  # plank x to the table's z
    down = (0.0, np.sqrt(0.5), 0.0, np.sqrt(0.5))  # the other end up
    yaws = rng.uniform(-np.pi, np.pi, 50)
    turned = [quat_multiply(np.array([0.0, 0.0, np.sin(t / 2), np.cos(t / 2)]), np.array(q)) for t in yaws for q in (up, down)]
    assert np.all(on_end.score(feats(turned)) >= 0)
    flat = [(0.0, 0.0, np.sin(t / 2), np.cos(t / 2)) for t in yaws]
    assert np.all(on_end.score(feats(flat)) < 0)


def _keva_slot_numbers(structure: str) -> list[int]:
    """The loc_plank_k number of each plank of a Keva structure in the expert model."""
    from lamp_pddl.domains.keva import slots as ks

    number = {s: k for k, s in enumerate(ks.model_slots().slots, start=1)}
    return [number[s] for s in ks.structure_slots(structure)]


def test_keva_expert_abstracts_a_pi_and_names_its_planks_by_their_slots_about_the_marker():
    model = load_any_model("expert:keva")
    task = get_domain("keva").test_task("single_pi_3")
    view, links = _view_of(model, task)
    init = view.abstract(task.initial, links)
    assert {("table_plank_1", ("table", f"plank{i}")) for i in (1, 2, 3)} <= init
    assert {("loc_plank_0", ("goal1", f"plank{i}")) for i in (1, 2, 3)} <= init  # the supply is at no slot
    assert {(f"free_gripper_plank_{k}", ("gripper",)) for k in (1, 2, 3, 4)} <= init
    goal = {a for a in transcribe(view, task, links, np.random.default_rng(0)) if not a[0].startswith("gripper")}
    legs, cross = _keva_slot_numbers("single_pi_3")[:2], _keva_slot_numbers("single_pi_3")[2]
    assert goal == {(f"loc_plank_{legs[0]}", ("goal1", "plank1")), (f"loc_plank_{legs[1]}", ("goal1", "plank2")),
                    (f"loc_plank_{cross}", ("goal1", "plank3")),
                    ("table_plank_2", ("table", "plank1")), ("table_plank_2", ("table", "plank2"))}


@pytest.mark.parametrize("name", ["stonehenge_18", "twin_stacked_pi_30", "three_towers_24", "house_2d_6", "two_edge_pi_6"])
def test_keva_expert_goal_puts_every_plank_at_its_own_slot_and_ground_planks_on_the_table(name):
    # a goal configuration's planks each classify as their structure's slot (nominal poses, no
    # placement gap), and every plank standing or lying on the table as such: the stonehenge's
    # legs stand 0.35 m from the table's centre, where the staging band was before
    from lamp_pddl.domains.keva import slots as ks

    model = load_any_model("expert:keva")
    task = get_domain("keva").test_task(name)
    view, links = _view_of(model, task)
    goal = transcribe(view, task, links, np.random.default_rng(0))
    slots = _keva_slot_numbers(name)
    build, _ = ks.st.TEST_STRUCTURES[name]
    for i, (k, pose) in enumerate(zip(slots, build(ks.Pose())), start=1):
        plank = f"plank{i}"
        assert {a for a, args in goal if a.startswith("loc_") and args[1] == plank} == {f"loc_plank_{k}"}, plank
        table = {a for a, args in goal if a.startswith("table_") and args[1] == plank}
        on_table = ks.z_range(pose)[0] < 1e-3
        on = {"end": "table_plank_2", "edge": "table_plank_4", "flat": "table_plank_1"}[ks.kind(pose)]
        assert table == ({on} if on_table else set()), plank


def test_keva_expert_builds_a_pi_and_the_trajectory_validates(tmp_path):
    task_file = get_domain("keva").test_task("single_pi_3").save(tmp_path / "task.yaml")
    out = tmp_path / "out"
    assert main(["solve", "expert:keva", str(task_file), "-o", str(out), "--timeout", "180"]) == 0
    result = json.loads((out / "result.json").read_text())
    assert result["status"] == "solved"
    steps = (out / "plan.txt").read_text().splitlines()
    # each leg: picked, stood on end in the staging corner, let go, taken again from the top at
    # once, stood at its slot; the cross plank: picked and laid at its slot on both legs
    legs, cross = _keva_slot_numbers("single_pi_3")[:2], _keva_slot_numbers("single_pi_3")[2]
    staged = [i for i, s in enumerate(steps) if s.startswith("(stand_in_staging")]
    assert len(staged) == 2
    for i in staged:
        plank = steps[i].split()[2]
        assert steps[i + 1] == f"(release_face gripper1 {plank})" and steps[i + 2].startswith(f"(regrasp_top gripper1 {plank}")
    assert sorted(s.split()[0] for s in steps if s.startswith("(stand_at_slot_")) == sorted(f"(stand_at_slot_{k}" for k in legs)
    assert [s.split()[0] for s in steps if s.startswith("(lay_at_slot_")] == [f"(lay_at_slot_{cross}"]
    assert main(["validate", str(task_file), str(out / "trajectory.npz")]) == 0


def test_keva_expert_files_are_what_its_generator_writes():
    from lamp_pddl.domains.keva import expert_model

    d = expert_dir("keva")
    assert (d / "expert.yaml").read_text() == expert_model.expert_yaml()
    assert (d / "domain.pddl").read_text() == expert_model.expert_pddl()


def test_keva_expert_puts_no_plank_under_another_nor_where_the_hand_would_meet_a_higher_one():
    from lamp_pddl.domains.keva import slots as ks

    model = ks.model_slots()
    assert len(set(model.slots)) == len(model.slots) and list(model.slots) == sorted(model.slots)
    assert set(ks.MODELLED) == set(get_domain("keva").test_tasks())
    pi = ks.structure_slots("single_pi_3")
    assert model.above[pi[1]] == (pi[2],) and pi[2] in model.above[pi[0]]  # the cross lies on both legs
    # "at the marker" is one slot for the first plank of a pi, an edge pi and a flat tower: three ways
    assert [w.kind for w in model.ways[pi[0]]] == ["edge", "end", "flat"] and model.ways[pi[1]][0].kind == "end"
    # pi_tower_9: the upper pi's legs stand across the two lower cross planks; each lower cross
    # is laid while the upper legs are empty, the one on it by support, the other one by the hand
    tower = ks.structure_slots("pi_tower_9")
    for cross, leg in ((tower[2], tower[6]), (tower[5], tower[7])):
        assert leg in model.above[cross]
    assert tower[7] in model.in_the_way[tower[2]] or tower[7] in model.above[tower[2]]
    assert tower[6] in model.in_the_way[tower[5]] or tower[6] in model.above[tower[5]]
    for name in ks.MODELLED:
        build, _ = ks.st.TEST_STRUCTURES[name]
        poses = build(ks.Pose())
        own = ks.structure_slots(name)
        for s, p in zip(own, poses):  # every plank above the table lies on a plank of its own structure
            assert ks.z_range(p)[0] < 1e-3 or any(s in model.above[t] for t in own), name
        # building by height satisfies every room rule (so some order always does)
        order = sorted(range(len(own)), key=lambda i: ks.z_range(poses[i])[1])
        placed = set()
        for i in order:
            assert not (set(model.above[own[i]]) | set(model.in_the_way[own[i]])) & placed, (name, i)
            placed.add(own[i])


def test_jenga_expert_names_each_block_by_its_slot_and_knows_which_slots_are_empty():
    from lamp_pddl.solve.goals import goal_configuration

    model = load_any_model("expert:jenga")
    task = get_domain("jenga").test_task("jenga_tower_6")
    view, links = _view_of(model, task)
    init = view.abstract(task.initial, links)
    n = len(model.regions[("loc", "block")])
    assert {(f"free_loc_block_{k}", ("goal1",)) for k in range(1, n + 1)} <= init
    assert {("table_block_1", ("table", f"block{i}")) for i in range(1, 7)} <= init
    assert ("base_gripper_1", ("base", "gripper")) in init
    goal = {a for a in transcribe(view, task, links, np.random.default_rng(0)) if not a[0].startswith("gripper")}
    slots = {args[1]: p for p, args in goal if p.startswith("loc_block_")}
    assert sorted(slots) == [f"block{i}" for i in range(1, 7)] and len(set(slots.values())) == 6
    assert {a for a in goal if a[0] == "table_block_1"} == {("table_block_1", ("table", f"block{i}")) for i in (1, 2, 3)}
    assert len(goal) == 9  # slots and the first layer on the table: no block-block relation
    done, _ = goal_configuration(task)
    after = view.abstract(done, links)
    occupied = {int(p.rsplit("_", 1)[1]) for p in slots.values()}
    assert {k for k in range(1, n + 1) if (f"free_loc_block_{k}", ("goal1",)) not in after} == occupied


def test_a_free_relation_of_fixed_scenery_is_had_where_the_domain_declares_it(tmp_path):
    # "region 1 of the box has room for a can", as the Jenga model's "the staging spot is empty":
    # a hand-written model may know such a place; the learner's rule (no free relations of
    # static bodies) holds for every pair a domain does not declare one of
    assert ("box", "can") not in load_expert(_copy(tmp_path / "plain")).free_pairs
    d = _copy(tmp_path / "declared")
    text = (d / "domain.pddl").read_text().replace("(free_gripper_can_1 ?g - gripper)",
                                                  "(free_box_can_1 ?b - box) (free_gripper_can_1 ?g - gripper)")
    (d / "domain.pddl").write_text(text)
    assert ("box", "can") in load_expert(d).free_pairs
    text = text.replace("(free_box_can_1 ?b - box)", "(free_box_can_9 ?b - box)")  # no such region
    (d / "domain.pddl").write_text(text)
    with pytest.raises(InputError, match="free_box_can_9"):
        load_expert(d)


@pytest.mark.parametrize("domain", ["jenga", "keva", "dinner", "cafe"])
def test_boxes_scored_together_score_as_each_alone(domain):
    """Vocabulary scores a pair's boxes in one call (BoxRegion.score_many); the scores must be
    each box's own, any-turn boxes included, on members and on random poses alike."""
    model = load_any_model(f"expert:{domain}")
    rng = np.random.default_rng(0)
    for types, regions in sorted(model.regions.items()):
        regions = list(regions)
        members = np.concatenate([r.sample(20, rng) for r in regions])
        feats = np.concatenate([members, members + rng.normal(0, 0.05, members.shape)])
        together = BoxRegion.score_many(regions, feats)
        alone = np.stack([r.score(feats) for r in regions], axis=1)
        np.testing.assert_allclose(together, alone, rtol=0, atol=1e-12, err_msg=str(types))
        assert np.all((together >= 0) == (alone >= 0)), types
