"""What one invented relation says about others: a body relates to its nearest fixed body only."""
import numpy as np

from lamp_pddl.learn.objects import MOVABLE, ROBOT, STATIC, LearnerObject
from lamp_pddl.learn.regions import Region
from lamp_pddl.learn.relations import PairVocabulary, Vocabulary
from lamp_pddl.learn.samples import PairTable

OBJECTS = (LearnerObject("base", "base", ROBOT, (0.3, 0.3, 0.2)),
           LearnerObject("counter", "counter", STATIC, (1.0, 0.3, 0.5)),
           LearnerObject("t1", "table", STATIC, (0.5, 0.5, 0.4)),
           LearnerObject("t2", "table", STATIC, (0.5, 0.5, 0.4)),
           LearnerObject("m1", "loc", STATIC, (0.0, 0.0, 0.0), marker=True),
           LearnerObject("m2", "loc", STATIC, (0.0, 0.0, 0.0), marker=True),
           LearnerObject("can1", "can", MOVABLE, (0.03, 0.03, 0.06)),
           LearnerObject("can2", "can", MOVABLE, (0.03, 0.03, 0.06)))


def _regions(types, n):
    """``n`` stand-in regions (exclusions read only how many a pair has)."""
    return tuple(Region(types, -1, np.ones(1), np.zeros((1, 3)), np.eye(3)[None], 0.0, 1.0, 1, np.zeros(3),
                        np.zeros((1, 3))) for _ in range(n))


def _vocabulary():
    pairs = {("base", "table"): ((0, 2), (0, 3)), ("counter", "can"): ((1, 6), (1, 7)),
             ("table", "can"): ((2, 6), (2, 7), (3, 6), (3, 7)), ("loc", "can"): ((4, 6), (4, 7), (5, 6), (5, 7)),
             ("base", "can"): ((0, 6), (0, 7))}
    counts = {("base", "table"): 1, ("counter", "can"): 1, ("table", "can"): 2, ("loc", "can"): 1, ("base", "can"): 2}
    return Vocabulary(OBJECTS, tuple(PairVocabulary(PairTable(t, p, False), _regions(t, counts[t]))
                                     for t, p in pairs.items()))


def test_a_relation_to_scenery_rules_out_the_movers_relations_to_all_other_scenery():
    ex = _vocabulary().exclusions()
    scenery = (("counter_can_1", "counter_can_0", 1), ("table_can_1", "table_can_0", 1),
               ("table_can_2", "table_can_0", 1))
    assert ex["table_can_1"] == ex["table_can_2"] == ex["counter_can_1"] == (1, scenery)
    # the base is the mover of base-table relations, at position 0; no base-counter relation exists
    assert ex["base_table_1"] == (0, (("base_table_1", "base_table_0", 0),))


def test_markers_rule_out_only_other_markers_of_their_type_and_bodies_that_both_move_nothing():
    ex = _vocabulary().exclusions()
    assert ex["loc_can_1"] == (1, (("loc_can_1", "loc_can_0", 1),))
    assert not any(name.startswith("base_can_") for name in ex)  # neither body is scenery
    assert not any(name.endswith("_0") for name in ex)  # "in no region" rules nothing out


def test_every_exclusion_holds_in_every_demonstrated_state(packing, packing_model):
    """The claim the resets rest on, checked on real labels: while a mover is in a region of one
    fixed body, it is in no region of any other fixed body the exclusions name."""
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.learn.model import load_model
    from lamp_pddl.learn.objects import held_matrix, learner_objects, trajectory_poses

    model, ds = load_model(packing_model), Dataset.open(packing)
    objects = learner_objects(ds.manifest.scene, tuple(f for f in ds.manifest.link_frames if f in model.types), "scene")
    vocab = model.vocabulary(objects, ds.manifest.grippers)
    ex = vocab.exclusions()
    assert {"table_can_1", "box_can_1"} <= set(ex)
    checked = 0
    for i in ds.demo_ids()[:10]:
        tr = ds.read_demo(i)
        _, states = vocab.abstract(trajectory_poses(objects, ds.manifest.scene, tr), held_matrix(objects, tr))
        for state in states:
            for p, args in state:
                if p not in ex:
                    continue
                where, ruled = ex[p]
                position = {q: pos for q, _, pos in ruled}
                others = {(q, a) for q, a in state if q in position and a[position[q]] == args[where]}
                assert others == {(p, args)}, (i, p, args, others)
                checked += 1
    assert checked > 10


def _demo_arrays(packing, packing_model, n_demos=3):
    from lamp_pddl.dataset import Dataset
    from lamp_pddl.learn.model import load_model
    from lamp_pddl.learn.objects import held_matrix, learner_objects, trajectory_poses

    model, ds = load_model(packing_model), Dataset.open(packing)
    objects = learner_objects(ds.manifest.scene, tuple(f for f in ds.manifest.link_frames if f in model.types), "scene")
    arrays = []
    for i in ds.demo_ids()[:n_demos]:
        tr = ds.read_demo(i)
        arrays.append((trajectory_poses(objects, ds.manifest.scene, tr), held_matrix(objects, tr)))
    poses = np.concatenate([p for p, _ in arrays])
    held = np.concatenate([h for _, h in arrays])
    return model.vocabulary(objects, ds.manifest.grippers), model, objects, ds, poses, held


def test_remembered_rows_give_the_same_codes_and_are_not_classified_again(packing, packing_model, monkeypatch):
    from lamp_pddl.learn import relations

    vocab, model, objects, ds, poses, held = _demo_arrays(packing, packing_model)
    plain = vocab.codes(poses, held)
    remembering = model.vocabulary(objects, ds.manifest.grippers)
    remembering.remember_rows(size=64)  # smaller than the rows: forgets and relearns as it goes
    chunks = [remembering.codes(poses[i:i + 25], held[i:i + 25]) for i in range(0, len(poses), 25)]
    np.testing.assert_array_equal(np.concatenate(chunks), plain)
    one = [remembering.codes(poses[i:i + 1], held[i:i + 1])[0] for i in range(0, len(poses), 7)]
    np.testing.assert_array_equal(np.stack(one), plain[::7])

    calls = []
    real = relations.demo_pair_features
    monkeypatch.setattr(relations, "demo_pair_features", lambda *a, **k: calls.append(1) or real(*a, **k))
    remembering.remember_rows()
    first = remembering.codes(poses[:40], held[:40])
    n_first = len(calls)
    again = remembering.codes(poses[:40], held[:40])
    assert n_first == len(vocab.pairs) and len(calls) == n_first  # every table once, then none
    np.testing.assert_array_equal(first, again)
    moved = poses[:40].copy()
    moved[:, [i for i, o in enumerate(objects) if o.role == MOVABLE][0], 0] += 0.01
    np.testing.assert_array_equal(remembering.codes(moved, held[:40]), vocab.codes(moved, held[:40]))
    assert len(calls) > n_first  # a moved body is classified afresh


def test_a_pair_is_labelled_with_its_best_scoring_region_or_none():
    from lamp_pddl.learn.relations import region_scores

    near = Region(("table", "can"), -1, np.ones(1), np.zeros((1, 3)), 0.01 * np.eye(3)[None], -5.0, 1.0, 1,
                  np.zeros(3), np.zeros((1, 3)))
    wide = Region(("table", "can"), -1, np.ones(1), np.zeros((1, 3)), 1.0 * np.eye(3)[None], -5.0, 1.0, 1,
                  np.zeros(3), np.zeros((1, 3)))
    feats = np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [9.0, 0.0, 0.0]])
    sc = region_scores((near, wide), feats, np.full(3, -1))
    np.testing.assert_allclose(sc[:, 0], near.score(feats))
    np.testing.assert_allclose(sc[:, 1], wide.score(feats))
    assert sc[0, 0] > sc[0, 1] >= 0 and sc[1, 0] < 0 <= sc[1, 1] and np.all(sc[2] < 0)
    gripper = Region(("gripper", "can"), 1, np.ones(1), np.zeros((1, 3)), np.eye(3)[None], -5.0, 1.0, 1,
                     np.zeros(3), np.zeros((1, 3)))
    assert np.all(np.isneginf(region_scores((gripper,), feats, np.zeros(3, np.int8))))  # another channel
