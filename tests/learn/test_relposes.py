"""Relative-pose features: symmetric bodies give one feature per physical relation."""
import numpy as np

from lamp_pddl.geometry import Pose, matrix_to_quat, quat_to_matrix
from lamp_pddl.learn.objects import MOVABLE, STATIC, LearnerObject, learner_objects, shape_flips
from lamp_pddl.learn.relposes import (features_to_pose, pair_features, relative_features, symmetry_group, unfold_primary,
                                      vertical_in_frame)
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene
from lamp_pddl.shapes import Box, Tray

PLANK = LearnerObject("plank1", "plank", MOVABLE, (0.0585, 0.0115, 0.0039), "z", 2, flip=True)


def test_a_box_has_the_four_half_turn_symmetries():
    g = symmetry_group(PLANK)
    assert g.shape == (4, 3, 3)
    assert np.allclose(g[0], np.eye(3))
    assert np.allclose(np.linalg.det(g), 1.0)
    diag = sorted(tuple(np.round(np.diag(m)).astype(int)) for m in g)
    assert diag == [(-1, -1, 1), (-1, 1, -1), (1, -1, -1), (1, 1, 1)]
    assert len(symmetry_group(LearnerObject("b", "b", MOVABLE, (0.1, 0.1, 0.1), "z", 4, flip=True))) == 8


def test_turning_either_box_over_leaves_the_features_unchanged():
    rng = np.random.default_rng(0)
    pos = rng.normal(size=(50, 3))
    q = rng.normal(size=(50, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    f0 = relative_features(PLANK, PLANK, pos, q)
    group = symmetry_group(PLANK)
    for _ in range(4):
        g, h = group[rng.integers(0, 4, 50)], group[rng.integers(0, 4, 50)]
        # the primary described in frame F g, the secondary in frame G h: the same bodies
        pos2 = np.einsum("nji,nj->ni", g, pos)
        rot2 = np.einsum("nji,njk,nkl->nil", g, quat_to_matrix(q), h)
        assert np.allclose(relative_features(PLANK, PLANK, pos2, matrix_to_quat(rot2)), f0, atol=1e-9)


def test_a_plank_on_a_leg_is_one_relation_whichever_way_up_the_leg_stands():
    up = relative_features(PLANK, PLANK, np.array([[0.05, 0.0, 0.063]]), np.array([[0.0, 0.0, 0.0, 1.0]]))
    flipped = relative_features(PLANK, PLANK, np.array([[0.05, 0.0, -0.063]]), np.array([[1.0, 0.0, 0.0, 0.0]]))
    assert np.allclose(up, flipped)
    assert up[0, 2] > 0  # folded towards the "above" side


def _rotations(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def test_with_the_vertical_turning_either_box_over_still_leaves_the_features_unchanged():
    rng = np.random.default_rng(2)
    qa, pos, q = _rotations(rng, 50), rng.normal(size=(50, 3)), _rotations(rng, 50)
    up = vertical_in_frame(qa)
    f0 = relative_features(PLANK, PLANK, pos, q, up)
    group = symmetry_group(PLANK)
    for _ in range(4):
        g, h = group[rng.integers(0, 4, 50)], group[rng.integers(0, 4, 50)]
        pos2 = np.einsum("nji,nj->ni", g, pos)
        rot2 = np.einsum("nji,njk,nkl->nil", g, quat_to_matrix(q), h)
        up2 = np.einsum("nji,nj->ni", g, up)  # the same world vertical, seen in the turned frame
        assert np.allclose(relative_features(PLANK, PLANK, pos2, matrix_to_quat(rot2), up2), f0, atol=1e-9)


def _flat(x, y, z, turned_over=False):
    return np.array([x, y, z]), np.array([1.0, 0.0, 0.0, 0.0]) if turned_over else np.array([0.0, 0.0, 0.0, 1.0])


def test_with_the_vertical_a_plank_on_a_plank_and_one_under_it_are_two_relations():
    lower, upper = _flat(0.5, 0.0, 0.0039), _flat(0.5, 0.0, 0.0117)
    for turned in (False, True):  # the primary lying either way up
        pa, qa = _flat(0.5, 0.0, 0.0039, turned)
        on = pair_features(PLANK, PLANK, pa, qa, *upper)
        under_pa, under_qa = _flat(0.5, 0.0, 0.0117, turned)
        under = pair_features(PLANK, PLANK, under_pa, under_qa, *lower)
        assert on[2] > 0.007 and under[2] < -0.007  # above stays above, below stays below
    # without the vertical (the fold of a relative pose alone) both read "above"
    rel = relative_features(PLANK, PLANK, np.array([[0.0, 0.0, -0.0078]]), np.array([[0.0, 0.0, 0.0, 1.0]]))
    assert rel[0, 2] > 0


def test_with_the_vertical_a_plank_on_a_leg_is_one_relation_whichever_way_up_the_leg_stands():
    # a leg on end (its x up, or turned over: x down) and a plank lying across its top end
    stand = matrix_to_quat(np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]))  # local x -> world z
    over = matrix_to_quat(np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]))  # local x -> world -z
    top = (np.array([0.0, 0.0, 0.0624]), np.array([0.0, 0.0, 0.0, 1.0]))
    a = pair_features(PLANK, PLANK, np.zeros(3), stand, *top)
    b = pair_features(PLANK, PLANK, np.zeros(3), over, *top)
    assert np.allclose(a, b, atol=1e-9)
    below = pair_features(PLANK, PLANK, np.zeros(3), stand, np.array([0.0, 0.0, -0.0624]), top[1])
    assert not np.allclose(a[:3], below[:3], atol=1e-3)


def test_sampled_poses_about_a_box_that_stays_put_keep_its_vertical():
    rng = np.random.default_rng(3)
    # boxes lying flat, turned over, on end or on edge (either way up), at random yaws
    bases = [np.diag(d) for d in ((1, 1, 1), (1, -1, -1))] + [
        np.array([[0.0, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, 0.0]]) for s in (1.0, -1.0)] + [
        np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -s], [0.0, s, 0.0]]) for s in (1.0, -1.0)]
    yaw = rng.uniform(-np.pi, np.pi, 30)
    turn = np.stack([np.array([[np.cos(t), -np.sin(t), 0.0], [np.sin(t), np.cos(t), 0.0], [0.0, 0.0, 1.0]]) for t in yaw])
    qa = matrix_to_quat(turn @ np.stack([bases[i % 6] for i in range(30)]))
    up = vertical_in_frame(qa)
    pos0 = rng.normal(size=(30, 3))
    feats = relative_features(PLANK, PLANK, pos0, _rotations(rng, 30), up)
    pos, quat = features_to_pose(PLANK, feats, rng)
    pos, quat = unfold_primary(PLANK, pos, quat, rng, up)
    assert np.allclose(relative_features(PLANK, PLANK, pos, quat, up), feats, atol=1e-9)
    # each sample is as high above (or below) the box as the pose it was folded from
    assert np.allclose(np.einsum("ni,ni->n", up, pos), np.einsum("ni,ni->n", up, pos0), atol=1e-9)
    # unfolded without the vertical, some land on the box's other side
    free, _ = unfold_primary(PLANK, *features_to_pose(PLANK, feats, rng), rng)
    assert not np.allclose(np.einsum("ni,ni->n", up, free), np.einsum("ni,ni->n", up, pos0), atol=1e-3)


def test_sampled_poses_round_trip_through_the_features():
    rng = np.random.default_rng(1)
    feats = relative_features(PLANK, PLANK, rng.normal(size=(20, 3)), matrix_to_quat(np.stack(
        [np.linalg.qr(rng.normal(size=(3, 3)))[0] * np.sign(np.linalg.det(np.linalg.qr(rng.normal(size=(3, 3)))[0]))
         for _ in range(20)])))
    pos, quat = features_to_pose(PLANK, feats, rng)
    pos, quat = unfold_primary(PLANK, pos, quat, rng)
    assert np.allclose(relative_features(PLANK, PLANK, pos, quat), feats, atol=1e-9)


def test_only_movable_plain_boxes_flip():
    box = ObjectSpec("plank1", "plank", Box((0.117, 0.023, 0.0078)))
    tray = ObjectSpec("box1", "box", Tray((0.15, 0.15, 0.1), 0.005))
    assert shape_flips(box) and not shape_flips(tray)
    scene = Scene("s", ("table", "plank"), (FixedObject(ObjectSpec("table", "table", Box((0.9, 0.9, 0.05))), Pose()),),
                  (box,), RobotSpec("free_gripper"))
    objs = {o.name: o for o in learner_objects(scene, ())}
    assert objs["plank1"].flip and objs["plank1"].role == MOVABLE
    assert not objs["table"].flip and objs["table"].role == STATIC  # a table never turns over
