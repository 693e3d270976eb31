"""Regions from rest samples: known regions are found exactly; symmetry folds a ring into one."""
import numpy as np
from synthetic import REGION_A, REGION_B, write_dataset

from lamp_pddl.geometry import quat_from_axis_angle
from lamp_pddl.learn.objects import MOVABLE, STATIC, LearnerObject
from lamp_pddl.learn.pipeline import learn
from lamp_pddl.learn.regions import RegionConfig, learn_regions
from lamp_pddl.learn.relposes import pair_features


def test_two_known_regions_give_exactly_two_relations(tmp_path):
    write_dataset(tmp_path / "ds", n=12)
    model, _ = learn(tmp_path / "ds")
    regions = model.regions[("anchor", "puck")]
    assert len(regions) == 2
    centres = sorted(tuple(np.round(r.centroid[:3], 2)) for r in regions)
    assert centres == sorted([tuple(np.round(REGION_A, 2)), tuple(np.round(REGION_B, 2))])
    assert all(r.support == 1.0 for r in regions)
    # regions are numbered by centroid: the x = 0 (+y) region first
    assert regions[0].centroid[0] < 0.01 < regions[1].centroid[0]


def test_classifiers_put_each_region_pose_in_its_own_relation(tmp_path):
    write_dataset(tmp_path / "ds", n=12)
    model, _ = learn(tmp_path / "ds")
    from synthetic import scene

    from lamp_pddl.learn.objects import learner_objects
    objs = learner_objects(scene(), ())
    vocab = model.vocabulary(objs, ())
    poses = np.zeros((3, 2, 7))
    poses[..., 6] = 1.0
    poses[0, 1, :3] = REGION_B
    poses[1, 1, :3] = REGION_A
    poses[2, 1, :3] = (0.4, 0.2, 0.06)
    labels = vocab.labels(poses, np.full((3, 2), -1))[0][:, 0]
    assert list(labels) == [1, 2, 0]


def _ring(n: int, rng) -> tuple[np.ndarray, np.ndarray]:
    """Grasp-like poses on a 10 cm ring around a can, each facing the can's axis."""
    ang = rng.uniform(-np.pi, np.pi, n)
    pos = np.stack([0.1 * np.cos(ang), 0.1 * np.sin(ang), np.full(n, 0.05)], axis=1)
    quat = quat_from_axis_angle(np.tile([0.0, 0, 1], (n, 1)), ang + np.pi)
    return pos, quat


def test_symmetry_folding_keeps_a_ring_shaped_grasp_region_one_relation():
    rng = np.random.default_rng(0)
    probe = LearnerObject("probe", "probe", MOVABLE, (0.01, 0.02, 0.03))
    can = LearnerObject("can1", "can", STATIC, (0.03, 0.03, 0.075), "z", 0)
    plain = LearnerObject("can1", "can", STATIC, (0.03, 0.03, 0.075))
    pos, quat = _ring(40, rng)  # 40 demos, each grasping at its own angle
    zeros, ident = np.zeros((40, 3)), np.tile([0.0, 0, 0, 1], (40, 1))
    demos, ch = np.arange(40), np.full(40, -1, np.int8)
    folded = learn_regions(("can", "probe"), can, probe, pair_features(can, probe, zeros, ident, pos, quat),
                           demos, ch, 40, RegionConfig())
    assert len(folded) == 1 and folded[0].support == 1.0
    assert np.sqrt(np.max(np.linalg.eigvalsh(folded[0].covariances[0][:3, :3]))) < 0.01  # one compact cluster
    unfolded = learn_regions(("can", "probe"), plain, probe, pair_features(plain, probe, zeros, ident, pos, quat),
                             demos, ch, 40, RegionConfig())
    assert len(unfolded) != 1 or unfolded[0].support < 1.0  # without folding the ring falls apart


def test_an_arm_pose_seen_in_few_demos_is_not_a_relation_of_two_robot_parts():
    """Base-gripper rest poses: "tucked" in all 12 demos, one reach pose in 3 of them."""
    from lamp_pddl.learn.objects import ROBOT

    base, gripper = (LearnerObject(n, n, ROBOT, (0.0, 0.0, 0.0)) for n in ("base", "gripper"))
    rng = np.random.default_rng(0)
    tucked = np.tile([0.1, 0.15, 0.77, 1, 0, 0, 0, 1, 0], (36, 1)) + rng.normal(0, 1e-3, (36, 9))
    reach = np.tile([0.8, -0.1, 0.76, 0, 0, 1, 0, 1, 0], (9, 1)) + rng.normal(0, 1e-3, (9, 9))
    feats = np.concatenate([tucked, reach])
    demos = np.concatenate([np.repeat(np.arange(12), 3), np.repeat([0, 1, 2], 3)])
    channels = np.full(len(feats), -1, np.int8)
    default = learn_regions(("base", "gripper"), base, gripper, feats, demos, channels, 12)
    loose = learn_regions(("base", "gripper"), base, gripper, feats, demos, channels, 12,
                          RegionConfig(robot_robot_threshold=0.1))
    assert [round(r.support, 2) for r in default] == [1.0]
    assert sorted(round(r.support, 2) for r in loose) == [0.25, 1.0]


def _placements(spots: np.ndarray) -> tuple[LearnerObject, LearnerObject, np.ndarray]:
    """Upright-can rest features, one per spot, on top of a 1.5 m x 0.6 m counter."""
    counter = LearnerObject("counter1", "counter", STATIC, (0.75, 0.3, 0.575))
    can = LearnerObject("can1", "can", MOVABLE, (0.03, 0.03, 0.075), "z", 0)
    n = len(spots)
    pos = np.column_stack([spots, np.full(n, 0.65)])
    ident = np.tile([0.0, 0, 0, 1], (n, 1))
    return counter, can, pair_features(counter, can, np.zeros((n, 3)), ident, pos, ident)


def test_a_placement_spread_thinly_over_a_wide_support_is_one_region():
    """9 of 20 demos put a can on the counter, each at its own spot: no cell of the grid is
    visited by ``min_demos`` of them, but the visited cells touch, and together they are one
    region (a cell threshold of 3 demos left Cafe's 40-demo models without a counter)."""
    rng = np.random.default_rng(0)
    spots = np.column_stack([rng.uniform(-0.6, 0.6, 9), rng.uniform(-0.2, 0.2, 9)])
    counter, can, feats = _placements(spots)
    regions = learn_regions(("counter", "can"), counter, can, feats, np.arange(9), np.full(9, -1, np.int8), 20)
    assert [round(r.support, 2) for r in regions] == [0.45]
    assert regions[0].score(feats).min() >= 0.0  # every demonstrated spot is in it


def test_a_spot_seen_in_fewer_than_min_demos_demos_is_no_region():
    """Two demos of twenty put a can at the same spot: below ``min_demos`` (3) demos, no region;
    a third makes it one."""
    counter, can, feats = _placements(np.array([[0.3, 0.1], [0.301, 0.1], [0.302, 0.1]]))
    ch = np.full(3, -1, np.int8)
    assert learn_regions(("counter", "can"), counter, can, feats[:2], np.arange(2), ch[:2], 20) == []
    assert len(learn_regions(("counter", "can"), counter, can, feats, np.arange(3), ch, 20)) == 1


def test_a_robot_part_spread_thinly_is_still_no_region():
    """The gripper's reach poses relative to the base, each demo's at its own spot: a robot part's
    dwell poses keep the per-cell count, so they do not join into one "reaching" relation that
    every grasp and placement would then split over."""
    from lamp_pddl.learn.objects import ROBOT

    base, gripper = (LearnerObject(n, n, ROBOT, (0.0, 0.0, 0.0)) for n in ("base", "gripper"))
    rng = np.random.default_rng(0)
    reach = np.tile([0.8, -0.1, 0.76, 0, 0, 1, 0, 1, 0], (20, 1))
    reach[:, :2] += np.column_stack([np.linspace(-0.2, 0.2, 20), rng.uniform(-0.02, 0.02, 20)])
    regions = learn_regions(("base", "gripper"), base, gripper, reach, np.arange(20), np.full(20, -1, np.int8), 20)
    assert regions == []
