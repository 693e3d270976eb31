"""Unit tests of lamp_pddl.support.check_support (plain geometry, no simulator)."""
from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from numpy.testing import assert_allclose

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import ObjectSpec
from lamp_pddl.shapes import Box, Cylinder, Marker
from lamp_pddl.support import SupportConfig, SupportResult, _hull, _inside_margin, check_support

KEVA = (0.117, 0.023, 0.0078)  # Keva plank: long x, wide y, thin z
CAN_R, CAN_H = 0.0325, 0.15

TABLE = ObjectSpec("table", "table", Box((1.0, 1.0, 0.05)))
TABLE_POSE = Pose((0.0, 0.0, -0.025))  # top face at z = 0, edges at x, y = +-0.5
BLOCK = ObjectSpec("block", "block", Box((0.1, 0.1, 0.1)))
CAN = ObjectSpec("can", "can", Cylinder(CAN_R, CAN_H))


def on_table() -> list[tuple[ObjectSpec, Pose]]:
    return [(TABLE, TABLE_POSE)]


def upright(x: float) -> Pose:
    """A Keva plank standing on its small end (long axis vertical) on the table at ``x``."""
    return Pose.from_xyz_rpy(x, 0.0, KEVA[0] / 2, pitch=math.pi / 2)


# ----------------------------------------------------------------------------- resting / falling
def test_box_resting_exactly_on_table():
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.05)), on_table())
    assert isinstance(r, SupportResult)
    assert r.supported and bool(r)
    assert r.supporters == ("table",)
    assert "rests on table" in r.reason


def test_box_slightly_sunk_into_table_is_resting():
    assert check_support(BLOCK, Pose((0.0, 0.0, 0.048)), on_table()).supported


def test_box_within_tolerance_above_table():
    r = check_support(BLOCK, Pose((0.1, -0.2, 0.053)), on_table())  # 3 mm gap < 4 mm tolerance
    assert r.supported
    assert r.supporters == ("table",)


def test_tolerance_is_configurable():
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.053)), on_table(), SupportConfig(tolerance=0.001))
    assert not r.supported
    assert "fall" in r.reason


def test_box_in_mid_air_falls():
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.07)), on_table())  # 2 cm gap
    assert not r.supported and not bool(r)
    assert "fall" in r.reason
    assert "block" in r.reason
    assert r.supporters == ()


def test_box_with_nothing_around_falls():
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.05)), [])
    assert not r.supported and "fall" in r.reason


def test_box_beside_the_table_falls():
    r = check_support(BLOCK, Pose((0.6, 0.0, 0.05)), on_table())
    assert not r.supported and "fall" in r.reason


def test_object_is_not_its_own_supporter():
    # the object itself in `others` (same name) is skipped
    others = on_table() + [(BLOCK, Pose((0.0, 0.0, 0.2)))]
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.2)), others)
    assert not r.supported and "fall" in r.reason


# ----------------------------------------------------------------------------- tipping
def test_box_overhanging_table_edge_tips():
    # centre of mass 2 cm beyond the edge at x = 0.5
    r = check_support(BLOCK, Pose((0.52, 0.0, 0.05)), on_table())
    assert not r.supported
    assert "tip" in r.reason
    assert "+20.0 mm outside" in r.reason
    assert r.supporters == ("table",)


def test_box_overhanging_with_centre_over_table_is_supported():
    r = check_support(BLOCK, Pose((0.47, 0.0, 0.05)), on_table())  # 3 cm overhang, centre 3 cm inside
    assert r.supported and r.supporters == ("table",)


def test_com_margin_is_configurable():
    pose = Pose((0.47, 0.0, 0.05))  # contacts x in [0.42, 0.5]: centre 30 mm inside the table edge
    assert check_support(BLOCK, pose, on_table(), SupportConfig(com_margin=0.029)).supported
    r = check_support(BLOCK, pose, on_table(), SupportConfig(com_margin=0.031))
    assert not r.supported
    assert "tip" in r.reason and "only 30.0 mm inside" in r.reason


def test_rotated_table_supports_within_its_rotated_footprint():
    # a table turned 45 degrees: its corner reaches x = 0.5 * sqrt(2) along the world x axis
    turned = Pose.from_xyz_rpy(0.0, 0.0, -0.025, yaw=math.pi / 4)
    assert check_support(BLOCK, Pose((0.6, 0.0, 0.05)), [(TABLE, turned)]).supported
    r = check_support(BLOCK, Pose((0.0, 0.6, 0.05)), [(TABLE, TABLE_POSE)])
    assert not r.supported  # the same point is off the unrotated table


# ----------------------------------------------------------------------------- Keva planks
def test_upright_plank_stands_on_table():
    # the rotation puts the long axis vertical
    pts = upright(0.05).transform_points(Box(KEVA).surface_points(0.05))
    assert_allclose(pts.max(axis=0) - pts.min(axis=0), [KEVA[2], KEVA[1], KEVA[0]], atol=1e-12)
    r = check_support(ObjectSpec("upright-1", "plank", Box(KEVA)), upright(0.05), on_table())
    assert r.supported and r.supporters == ("table",)


def test_plank_across_two_uprights_pi_shape():
    u1 = ObjectSpec("upright-1", "plank", Box(KEVA))
    u2 = ObjectSpec("upright-2", "plank", Box(KEVA))
    top = ObjectSpec("top", "plank", Box(KEVA))
    world = on_table() + [(u1, upright(-0.05)), (u2, upright(0.05))]
    top_pose = Pose((0.0, 0.0, KEVA[0] + KEVA[2] / 2))  # lying flat on the uprights' tops
    r = check_support(top, top_pose, world)
    assert r.supported, r.reason
    assert r.supporters == ("upright-1", "upright-2")  # the table is 11.7 cm below: not a supporter
    # both uprights are supported by the table, and not by each other
    for spec, pose in world[1:]:
        others = [(s, p) for s, p in world if s.name != spec.name] + [(top, top_pose)]
        res = check_support(spec, pose, others)
        assert res.supported and res.supporters == ("table",)


def test_plank_on_one_upright_only_tips():
    u1 = ObjectSpec("upright-1", "plank", Box(KEVA))
    u2 = ObjectSpec("upright-2", "plank", Box(KEVA))
    top = ObjectSpec("top", "plank", Box(KEVA))
    world = on_table() + [(u1, upright(-0.05)), (u2, upright(0.05))]
    # shifted 10 cm along +x: it only touches upright-2, whose top ends at x = 0.0539
    r = check_support(top, Pose((0.1, 0.0, KEVA[0] + KEVA[2] / 2)), world)
    assert not r.supported and "tip" in r.reason
    assert r.supporters == ("upright-2",)


def test_plank_lying_flat_on_table():
    plank = ObjectSpec("plank", "plank", Box(KEVA))
    assert check_support(plank, Pose((0.2, 0.2, KEVA[2] / 2)), on_table()).supported
    # on its thin side edge (narrow face down): still a 117 x 7.8 mm face, centre inside
    on_side = Pose.from_xyz_rpy(0.2, 0.2, KEVA[1] / 2, roll=math.pi / 2)
    assert check_support(plank, on_side, on_table()).supported


# ----------------------------------------------------------------------------- cans
def test_upright_can_on_table():
    r = check_support(CAN, Pose((0.1, 0.1, CAN_H / 2)), on_table())
    assert r.supported and r.supporters == ("table",)


def test_upright_can_centre_beyond_edge_tips():
    r = check_support(CAN, Pose((0.51, 0.0, CAN_H / 2)), on_table())
    assert not r.supported and "tip" in r.reason


@pytest.mark.parametrize("rpy", [(math.pi / 2, 0.0, 0.0), (0.0, math.pi / 2, 0.0), (math.pi / 2, 0.0, 0.7)])
def test_can_lying_on_its_side(rpy):
    """Documented behaviour: a can on its side is *supported*.

    Its contact is a line in theory (and a 2-point hull supports nothing, see the next test),
    but check_support counts every bottom point within ``flat_band`` (2 mm) of the lowest one
    whose probe reaches the table. On a 32.5 mm radius the 2 mm band is a strip about
    +-11 mm wide, so the contact polygon is a 150 x ~22 mm rectangle with the centre of mass on
    its mid-line, well over ``com_margin`` inside. (Physically right too: a cylinder on its
    side is in neutral equilibrium and stays where it is let go.)
    """
    r = check_support(CAN, Pose.from_xyz_rpy(0.0, 0.0, CAN_R, *rpy), on_table())
    assert r.supported, r.reason
    assert r.supporters == ("table",)


def test_can_on_its_side_with_a_thin_band_is_a_line_and_tips():
    # with a flat band thinner than the sampling's height steps, only one line of points is
    # the bottom layer: a 2-point hull, which supports no centre with com_margin > 0
    cfg = SupportConfig(flat_band=1e-6)
    pose = Pose.from_xyz_rpy(0.0, 0.0, CAN_R, roll=math.pi / 2)
    r = check_support(CAN, pose, on_table(), cfg)
    assert not r.supported
    assert "tip" in r.reason
    assert r.supporters == ("table",)


def test_box_balanced_on_an_edge_tips():
    # a cube turned 45 degrees about y rests on one edge: a line contact under its centre
    pose = Pose.from_xyz_rpy(0.0, 0.0, 0.05 * math.sqrt(2), pitch=math.pi / 4)
    r = check_support(BLOCK, pose, on_table())
    assert not r.supported
    assert "tip" in r.reason


# ----------------------------------------------------------------------------- supporters
def test_stacked_boxes_name_only_the_body_directly_below():
    lower = ObjectSpec("lower", "block", Box((0.1, 0.1, 0.1)))
    others = on_table() + [(lower, Pose((0.0, 0.0, 0.05)))]
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.15)), others)
    assert r.supported and r.supporters == ("lower",)


def test_box_across_two_boxes_names_both():
    a = ObjectSpec("a", "block", Box((0.1, 0.1, 0.1)))
    b = ObjectSpec("b", "block", Box((0.1, 0.1, 0.1)))
    long = ObjectSpec("long", "block", Box((0.3, 0.1, 0.02)))
    others = on_table() + [(a, Pose((-0.1, 0.0, 0.05))), (b, Pose((0.1, 0.0, 0.05)))]
    r = check_support(long, Pose((0.0, 0.0, 0.11)), others)
    assert r.supported and r.supporters == ("a", "b")


def test_neighbour_touching_the_side_is_not_a_supporter():
    neighbour = ObjectSpec("neighbour", "block", Box((0.1, 0.1, 0.1)))
    others = on_table() + [(neighbour, Pose((0.1, 0.0, 0.05)))]  # face to face with the block
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.05)), others)
    assert r.supported
    assert r.supporters == ("table",)


def test_wall_touching_the_side_does_not_hold_an_overhanging_box():
    wall = ObjectSpec("wall", "wall", Box((0.1, 1.0, 1.0)))
    # the block's centre is 2 cm beyond the table edge; its far side touches a wall's face
    others = on_table() + [(wall, Pose((0.62, 0.0, -0.4)))]
    r = check_support(BLOCK, Pose((0.52, 0.0, 0.05)), others)
    assert not r.supported
    assert "tip" in r.reason
    assert r.supporters == ("table",)


def test_box_against_a_wall_in_mid_air_falls():
    wall = ObjectSpec("wall", "wall", Box((0.1, 1.0, 1.0)))
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.2)), on_table() + [(wall, Pose((0.1, 0.0, 0.2)))])
    assert not r.supported and "fall" in r.reason
    assert r.supporters == ()


def test_no_numpy_deprecation_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_support(BLOCK, Pose((0.0, 0.0, 0.05)), on_table())


# ----------------------------------------------------------------------------- helpers
def test_hull_of_square_with_interior_and_collinear_points():
    pts = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.5, 0], [0.2, 0.7], [1, 0.3]], float)
    hull = _hull(pts)
    assert len(hull) == 4
    assert {tuple(p) for p in hull} == {(0, 0), (1, 0), (1, 1), (0, 1)}
    # counter-clockwise: positive signed area
    x, y = hull[:, 0], hull[:, 1]
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == pytest.approx(1.0)


def test_hull_of_random_points_encloses_them_with_input_vertices_counter_clockwise():
    rng = np.random.default_rng(3)
    for n in (3, 10, 1000):
        pts = rng.normal(size=(n, 2)) * [0.3, 0.05] + [2.2, -1.5]  # metres, as a can on the counter
        hull = _hull(pts)
        assert {tuple(p) for p in hull} <= {tuple(p) for p in np.round(pts, 9)}
        x, y = hull[:, 0], hull[:, 1]
        assert np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) > 0
        assert min(_inside_margin(hull, p) for p in pts) > -1e-9  # every point inside or on it
        # and each vertex is needed: without it, that vertex falls outside the rest's hull
        for k in range(len(hull)):
            assert _inside_margin(_hull(np.delete(hull, k, axis=0)), hull[k]) < 0


def test_hull_degenerate_cases():
    line = np.column_stack([np.linspace(0, 1, 7), np.zeros(7)])
    h = _hull(line)
    assert len(h) == 2
    assert {tuple(p) for p in h} == {(0.0, 0.0), (1.0, 0.0)}
    assert len(_hull(np.array([[0.3, 0.3], [0.3, 0.3]]))) == 1


def test_inside_margin():
    square = _hull(np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float))
    assert _inside_margin(square, np.array([0.5, 0.5])) == pytest.approx(0.5)
    assert _inside_margin(square, np.array([0.9, 0.5])) == pytest.approx(0.1)
    assert _inside_margin(square, np.array([1.2, 0.5])) == pytest.approx(-0.2)
    # a 2-point hull (line contact): zero on the line, negative off it, never >= com_margin
    seg = np.array([[0.0, 0.0], [1.0, 0.0]])
    assert _inside_margin(seg, np.array([0.5, 0.0])) == pytest.approx(0.0)
    assert _inside_margin(seg, np.array([0.5, 0.1])) == pytest.approx(-0.1)
    assert _inside_margin(seg, np.array([1.3, 0.4])) == pytest.approx(-0.5)
    assert _inside_margin(seg, np.array([0.5, 0.0])) < SupportConfig().com_margin
    # a single point
    assert _inside_margin(np.array([[1.0, 1.0]]), np.array([1.0, 2.0])) == pytest.approx(-1.0)


def test_can_inside_a_tray_rests_on_its_floor():
    from lamp_pddl.shapes import Tray

    tray = ObjectSpec("box1", "box", Tray((0.17, 0.17, 0.1), 0.01))
    can = ObjectSpec("can1", "can", Cylinder(0.0325, 0.15))
    tray_pose = Pose((0.5, 0.0, 0.05))
    on_floor = Pose((0.5 + 0.0375, 0.0375, 0.01 + 0.075))
    assert check_support(can, on_floor, [(tray, tray_pose)]).supporters == ("box1",)
    assert not check_support(can, Pose((0.5, 0.0, 0.2)), [(tray, tray_pose)]).supported


# ----------------------------------------------------------------------------- markers
MARKER = ObjectSpec("goal1", "loc", Marker())


def test_a_marker_is_always_supported():
    for pose in (Pose((0.0, 0.0, 0.5)), Pose((3.0, 3.0, -1.0)), Pose((0.0, 0.0, 0.0))):
        r = check_support(MARKER, pose, on_table())
        assert r.supported and r.supporters == () and "marker" in r.reason
    assert check_support(MARKER, Pose(), []).supported


def test_a_marker_supports_nothing():
    # a block in mid-air with a marker right under its bottom (and one at its centre) still falls
    pose = Pose((0.0, 0.0, 0.2))
    others = on_table() + [(MARKER, Pose((0.0, 0.0, 0.15))), (ObjectSpec("goal2", "loc", Marker()), pose)]
    r = check_support(BLOCK, pose, others)
    assert not r.supported and "fall" in r.reason
    # ... and one resting on the table names only the table
    r = check_support(BLOCK, Pose((0.0, 0.0, 0.05)), others + [(MARKER, Pose((0.0, 0.0, 0.0)))])
    assert r.supported and r.supporters == ("table",)
