"""`lamp-pddl learn` end to end: packing demos (real backend), determinism, files, bad input."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest
from synthetic import write_dataset

from lamp_pddl.cli.main import main
from lamp_pddl.errors import InputError
from lamp_pddl.learn.model import load_model
from lamp_pddl.learn.pipeline import LearnConfig, learn, write_model
from lamp_pddl.learn.report import render_report

MODEL_FILES = ("domain.pddl", "model.json", "regions.npz")


def test_packing_model_has_the_papers_shape(packing_model):
    model = load_model(packing_model)
    names = {n for n, _ in model.predicate_signatures()}
    # gripper-can: at grasp pose (holding nothing) and holding; can resting on the table / in the box
    assert {"gripper_can_0", "gripper_can_1", "gripper_can_2", "table_can_0", "table_can_1", "box_can_0",
            "box_can_1", "free_gripper_can_1", "free_gripper_can_2"} <= names
    grasp, hold = model.regions[("gripper", "can")]
    assert (grasp.channel, hold.channel) == (0, 1)
    assert 4 <= len(model.actions) <= 8
    report = (packing_model / "report.md").read_text()
    assert "## Actions" in report and "gripper_can_2" in report


def test_a_holding_relation_makes_every_carry_require_the_grasp(packing, packing_model, tmp_path):
    model = load_model(packing_model)
    assert model.holding_pairs == (("gripper", "can"),)
    hold = "holding_gripper_can"
    assert (hold, ("gripper", "can")) in model.predicate_signatures()
    grasps = [a for a in model.actions if any(p == hold for p, _ in a.add_effects)]
    releases = [a for a in model.actions if any(p == hold for p, _ in a.delete_effects)]
    assert grasps and releases
    # every action that moves the can into the box carries it: the grasp is a precondition
    into_box = [a for a in model.actions if any(p.startswith("box_can_") and not p.endswith("_0")
                                                for p, _ in a.add_effects)]
    assert into_box and all(any(p == hold for p, _ in a.preconditions) for a in into_box)
    assert "`holding_gripper_can`" in (packing_model / "report.md").read_text()
    # "the hand holds nothing": every grasp needs it and takes it, every release gives it back
    assert model.empty_types == ("gripper",) and ("empty_gripper", ("gripper",)) in model.predicate_signatures()
    for a in grasps:
        g = next(args[0] for p, args in a.add_effects if p == hold)
        assert ("empty_gripper", (g,)) in a.preconditions and ("empty_gripper", (g,)) in a.delete_effects
    assert all(any(p == "empty_gripper" for p, _ in a.add_effects) for a in releases)
    assert "`empty_gripper`" in (packing_model / "report.md").read_text()
    # the paper's vocabulary on request
    out = tmp_path / "plain"
    assert main(["learn", str(packing), "-o", str(out), "--quiet", "--no-holding"]) == 0
    plain = load_model(out)
    text = (out / "domain.pddl").read_text()
    assert plain.holding_pairs == () and plain.empty_types == () and "holding_" not in text and "empty_" not in text


def test_a_model_written_before_holding_relations_loads_without_them(packing_model, tmp_path):
    import shutil

    old = tmp_path / "old"
    shutil.copytree(packing_model, old)
    d = json.loads((old / "model.json").read_text())
    del d["holding_pairs"]
    d.pop("empty_types")
    (old / "model.json").write_text(json.dumps(d))
    assert load_model(old).holding_pairs == () and load_model(old).empty_types == ()


def test_domain_parses_with_up_and_with_the_pddl_package(packing_model):
    import pddl
    from unified_planning.io import PDDLReader

    up_problem = PDDLReader().parse_problem(str(packing_model / "domain.pddl"))
    model = load_model(packing_model)
    assert {a.name for a in up_problem.actions} == {a.name for a in model.actions}
    dom = pddl.parse_domain(packing_model / "domain.pddl")
    assert {p.name for p in dom.predicates} == {n for n, _ in model.predicate_signatures()}
    assert {a.name for a in dom.actions} == {a.name for a in model.actions}


def test_load_model_gives_back_an_equal_model(packing, packing_model):
    model, _ = learn(packing)
    assert load_model(packing_model) == model
    import lamp_pddl
    assert lamp_pddl.load_model(packing_model) == model


def test_same_data_and_seed_give_byte_identical_files_whatever_the_hash_seed(packing, packing_model, tmp_path):
    out = tmp_path / "again"
    env = dict(os.environ, PYTHONHASHSEED="12345")
    subprocess.run([sys.executable, "-m", "lamp_pddl", "learn", str(packing), "-o", str(out), "--quiet"],
                   check=True, env=env)
    for name in MODEL_FILES:
        assert (out / name).read_bytes() == (packing_model / name).read_bytes(), name


def test_truncated_demos_create_no_spurious_actions(tmp_path):
    write_dataset(tmp_path / "clean", n=10)
    write_dataset(tmp_path / "mixed", n=10, truncated=10)
    clean, _ = learn(tmp_path / "clean")
    mixed, stats = learn(tmp_path / "mixed")
    assert stats["demos"] == 20 and stats["successful"] == 10
    assert mixed.actions == clean.actions
    assert len(clean.actions) == 3  # enter region A, leave it, enter region B


def test_learning_twice_into_the_same_directory_replaces_it_atomically(tmp_path):
    write_dataset(tmp_path / "ds", n=6)
    model, stats = learn(tmp_path / "ds")
    out = tmp_path / "m"
    write_model(model, out, render_report(model, stats))
    write_model(model, out, render_report(model, stats))
    assert sorted(p.name for p in out.iterdir()) == ["domain.pddl", "model.json", "regions.npz", "report.md"]
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_empty_dataset_is_a_clear_error(tmp_path):
    write_dataset(tmp_path / "ds", n=0)
    with pytest.raises(InputError, match="no demos"):
        learn(tmp_path / "ds")


def test_no_successful_demo_is_a_clear_error_and_writes_nothing(tmp_path, capsys):
    write_dataset(tmp_path / "ds", n=0, truncated=3)
    assert main(["learn", str(tmp_path / "ds"), "-o", str(tmp_path / "m")]) == 2
    assert "none of the 3 demos is successful" in capsys.readouterr().err
    assert not (tmp_path / "m").exists()


def test_nan_in_a_demo_names_the_file(tmp_path):
    ds = write_dataset(tmp_path / "ds", n=3)
    path = ds.demo_path(1)
    with np.load(path, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["poses"][4, 0, 1] = np.nan
    np.savez(path, **arrays)
    with pytest.raises(InputError) as err:
        learn(tmp_path / "ds")
    assert "00001.npz" in str(err.value) and "poses[4]" in str(err.value)


def test_a_body_missing_from_the_manifest_is_a_clear_error(tmp_path):
    ds = write_dataset(tmp_path / "ds", n=2)
    manifest = json.loads((tmp_path / "ds" / "manifest.json").read_text())
    manifest["scene"]["movable"][0]["name"] = "puck9"
    (tmp_path / "ds" / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(InputError, match="unknown or missing bodies"):
        learn(tmp_path / "ds")
    assert ds.demo_ids() == [0, 1]


def test_a_corrupt_model_directory_is_a_clear_error(tmp_path):
    (tmp_path / "m").mkdir()
    (tmp_path / "m" / "model.json").write_text('{"schema": "lamp_pddl.model/0"}')
    with pytest.raises(InputError, match="unsupported model schema"):
        load_model(tmp_path / "m")


def test_a_model_whose_region_arrays_are_not_an_npz_is_a_clear_error(packing_model, tmp_path):
    import shutil

    shutil.copytree(packing_model, tmp_path / "m")
    (tmp_path / "m" / "regions.npz").write_text("not arrays")
    with pytest.raises(InputError, match="regions.npz: not an .npz archive .* re-run `lamp-pddl learn`"):
        load_model(tmp_path / "m")
    (tmp_path / "m" / "regions.npz").unlink()
    with pytest.raises(InputError, match="regions.npz: file not found .fix: re-run `lamp-pddl learn`"):
        load_model(tmp_path / "m")


def test_plot_regions_writes_one_png_per_relation(packing_model, tmp_path):
    assert main(["plot-regions", str(packing_model), "-o", str(tmp_path / "plots"), "--samples", "50",
                 "--quiet"]) == 0
    model = load_model(packing_model)
    pngs = sorted(p.name for p in (tmp_path / "plots").glob("*.png"))
    assert len(pngs) == sum(len(r) for r in model.regions.values())
    assert all((tmp_path / "plots" / p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in pngs)


def test_max_demos_limits_the_demos_read(packing):
    _, stats = learn(packing, LearnConfig(max_demos=10))
    assert stats["demos"] == 10


def test_demo_ids_choose_exactly_the_demos_read(packing):
    from lamp_pddl.dataset import Dataset

    ids = (3, 1, 7, 12, 20, 21, 30, 33, 38, 39, 5, 9)
    model, stats = learn(packing, LearnConfig(demo_ids=ids))
    ds = Dataset.open(packing)
    assert stats["demos"] == len(ids) and stats["successful"] == sum(ds.read_demo(i).success for i in ids)
    assert model.config["demo_ids"] == sorted(ids)
    with pytest.raises(InputError, match="demo 40 is not in the dataset"):
        learn(packing, LearnConfig(demo_ids=(1, 40)))


def test_decoding_a_code_by_its_layout_names_every_column_as_codes_lays_them_out(packing, packing_model):
    """Decode against naming each column afresh: labels per pair, then free, holding, empty flags."""
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.learn.objects import learner_objects
    from lamp_pddl.learn.relations import empty_name, free_name, holding_name, relation_name

    m = load_model(packing_model)
    manifest = Dataset.open(packing).manifest
    objs = learner_objects(manifest.scene, tuple(f for f in manifest.link_frames if f in m.types), "scene")
    v = m.vocabulary(objs, manifest.grippers)
    names = [o.name for o in objs]
    columns = [(pv, i, j) for pv in v.pairs for i, j in pv.table.pairs]
    flags = [(free_name(pv.table.types, k), (names[a],)) for pv in v.pairs if v._has_free(pv)
             for a in sorted({i for i, _ in pv.table.pairs}) for k in range(1, len(pv.regions) + 1)]
    flags += [(holding_name(pv.table.types), (names[i], names[j])) for pv in v.holding for i, j in pv.table.pairs]
    flags += [(empty_name(objs[i].type), (names[i],)) for i in v.empty_grippers]
    assert flags and v.holding and v.empty_grippers  # every kind of column is exercised
    rng = np.random.default_rng(0)
    for _ in range(50):
        labels = [int(rng.integers(0, len(pv.regions) + 1)) for pv, _, _ in columns]
        on = rng.integers(0, 2, len(flags))
        want = {(relation_name(pv.table.types, k), (names[i], names[j])) for (pv, i, j), k in zip(columns, labels)}
        want |= {f for f, b in zip(flags, on) if b}
        assert v.decode(np.array(labels + on.tolist(), np.int16)) == want
    with pytest.raises(ValueError, match="another vocabulary"):
        v.decode(np.zeros(len(columns) + len(flags) + 1, np.int16))


def test_putting_a_can_in_the_box_takes_it_off_the_table_in_the_printed_and_applied_model(packing, packing_model,
                                                                                          tmp_path):
    """The learned put-in-box names no table; its exclusion reset says the can left it."""
    from lamp_pddl.pddl.structs import Object

    model = load_model(packing_model)
    into = [a for a in model.actions if any(p == "box_can_1" for p, _ in a.add_effects)]
    assert into and all(any(r[:2] == ("table_can_1", "table_can_0") for r in a.resets) for a in into)
    domain = model.to_domain()
    op = domain.operator_named(into[0].name)
    assert "(forall (" in op.pddl() and ":conditional-effects" in domain.requirements
    preds = {p.name: p for p in domain.predicates}
    objs = {v.name: Object(v.name.replace("?", "").replace("_", ""), v.type) for v in op.parameters}
    step = op.ground(tuple(objs[v.name] for v in op.parameters))
    can = next(o for o in step.objects if o.type.name == "can")
    table = Object("table1", next(t for t in domain.types if t.name == "table"))
    after = step.apply(frozenset(step.preconditions) | {preds["table_can_1"](table, can)})
    assert preds["table_can_0"](table, can) in after and preds["table_can_1"](table, can) not in after
    assert preds["box_can_1"](next(o for o in step.objects if o.type.name == "box"), can) in after
    # --strips: the same actions without the resets, a domain without conditional effects
    assert main(["learn", str(packing), "-o", str(tmp_path / "strips"), "--quiet", "--strips"]) == 0
    strips = load_model(tmp_path / "strips")
    assert [a.add_effects for a in strips.actions] == [a.add_effects for a in model.actions]
    assert not any(a.resets for a in strips.actions)
    text = (tmp_path / "strips" / "domain.pddl").read_text()
    assert "forall" not in text and ":conditional-effects" not in text
