"""Unit tests of lamp_pddl.shapes: primitives, surface sampling and parsing from dicts."""
from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from lamp_pddl.errors import InputError, NonFiniteError
from lamp_pddl.shapes import SHAPE_KINDS, Box, Cylinder, Marker, Mesh, is_marker, shape_from_dict


def nearest_gap(pts: np.ndarray, samples: np.ndarray) -> float:
    """Largest distance from a sample to its nearest point of ``pts``."""
    d = np.linalg.norm(samples[:, None, :] - pts[None, :, :], axis=-1)
    return float(d.min(axis=1).max())


# ----------------------------------------------------------------------------- Box
def test_box_basics():
    b = Box((0.2, 0.4, 0.6))
    assert b.size == (0.2, 0.4, 0.6)
    assert_allclose(b.half_extents, [0.1, 0.2, 0.3])
    assert b.bounding_radius == pytest.approx(math.sqrt(0.01 + 0.04 + 0.09))
    assert Box([0.2, 0.4, 0.6]) == b  # list input is normalised to a tuple
    assert b.to_dict() == {"kind": "box", "size": [0.2, 0.4, 0.6]}
    assert shape_from_dict(b.to_dict()) == b


def test_box_contains():
    b = Box((0.2, 0.4, 0.6))
    pts = np.array([
        [0, 0, 0],          # centre
        [0.1, 0.2, 0.3],    # corner (boundary is inside)
        [-0.1, 0, 0],       # face
        [0.1001, 0, 0],     # just outside x
        [0, -0.2001, 0],    # just outside y
        [0, 0, 0.31],       # outside z
        [0.05, -0.15, 0.25],
    ])
    assert b.contains(pts).tolist() == [True, True, True, False, False, False, True]
    # margin grows the box
    assert b.contains(np.array([0.105, 0, 0]), margin=0.01)
    assert not b.contains(np.array([0.105, 0, 0]))
    # negative margin shrinks it
    assert not b.contains(np.array([0.1, 0, 0]), margin=-1e-6)
    # broadcasting over leading axes
    assert b.contains(np.zeros((2, 5, 3))).shape == (2, 5)


@pytest.mark.parametrize("size,spacing", [((0.2, 0.1, 0.05), 0.01), ((0.117, 0.023, 0.0078), 0.005),
                                          ((0.01, 0.01, 0.01), 0.05)])
def test_box_surface_points_on_surface_and_cover_all_faces(size, spacing):
    b = Box(size)
    h = b.half_extents
    pts = b.surface_points(spacing)
    assert pts.ndim == 2 and pts.shape[1] == 3
    assert len(np.unique(pts, axis=0)) == len(pts)
    # every point is in the box and on at least one face
    assert np.all(b.contains(pts, 1e-12))
    on_face = np.isclose(np.abs(pts), h, atol=1e-12)
    assert np.all(on_face.any(axis=1))
    # every one of the six faces is sampled, including its corners
    for i in range(3):
        for sign in (-1, 1):
            face = pts[np.isclose(pts[:, i], sign * h[i], atol=1e-12)]
            assert len(face) >= 4
            others = [a for a in range(3) if a != i]
            for a in others:
                assert_allclose(face[:, a].min(), -h[a], atol=1e-12)
                assert_allclose(face[:, a].max(), h[a], atol=1e-12)
    # density: every point of the surface has a sample within spacing / sqrt(2) (grid cell half-diagonal)
    rng = np.random.default_rng(1)
    samples = rng.uniform(-h, h, size=(300, 3))
    axis = rng.integers(0, 3, size=300)
    samples[np.arange(300), axis] = np.where(rng.random(300) < 0.5, -1, 1) * h[axis]
    assert nearest_gap(pts, samples) <= spacing / math.sqrt(2) + 1e-12


def test_box_surface_points_spacing_controls_density():
    b = Box((0.1, 0.1, 0.1))
    assert len(b.surface_points(0.005)) > len(b.surface_points(0.02))


# ----------------------------------------------------------------------------- Cylinder
def test_cylinder_basics():
    c = Cylinder(0.0325, 0.15)
    assert_allclose(c.half_extents, [0.0325, 0.0325, 0.075])
    assert c.bounding_radius == pytest.approx(math.hypot(0.0325, 0.075))
    assert c.to_dict() == {"kind": "cylinder", "radius": 0.0325, "height": 0.15}
    assert shape_from_dict(c.to_dict()) == c
    assert isinstance(Cylinder(1, 2).radius, float)


def test_cylinder_contains():
    c = Cylinder(0.05, 0.2)
    pts = np.array([
        [0, 0, 0],
        [0.05, 0, 0.1],               # rim of the top cap
        [0.05 / math.sqrt(2), 0.05 / math.sqrt(2), -0.1],
        [0.04, 0.04, 0],              # inside the bounding box but outside the radius
        [0, 0, 0.1001],
        [0, 0.0501, 0],
    ])
    assert c.contains(pts, 1e-12).tolist() == [True, True, True, False, False, False]
    assert c.contains(np.array([0.0, 0.051, 0.0]), margin=0.002)


@pytest.mark.parametrize("radius,height,spacing", [(0.0325, 0.15, 0.005), (0.05, 0.01, 0.01), (0.003, 0.02, 0.01)])
def test_cylinder_surface_points(radius, height, spacing):
    c = Cylinder(radius, height)
    pts = c.surface_points(spacing)
    assert len(np.unique(pts, axis=0)) == len(pts)
    r = np.hypot(pts[:, 0], pts[:, 1])
    assert np.all(c.contains(pts, 1e-12))
    on_side = np.isclose(r, radius, atol=1e-12)
    on_cap = np.isclose(np.abs(pts[:, 2]), height / 2, atol=1e-12)
    assert np.all(on_side | on_cap)
    # side, both caps and the caps' centres are all sampled
    assert np.sum(on_side) > 0
    if height > spacing:  # a short cylinder's side is covered by the two rims alone
        assert np.sum(on_side & ~on_cap) > 0
    for s in (-1, 1):
        cap = pts[np.isclose(pts[:, 2], s * height / 2, atol=1e-12)]
        assert len(cap) > 0
        assert np.any(np.hypot(cap[:, 0], cap[:, 1]) < 1e-12)
    # the side is sampled all the way round and from bottom to top
    ang = np.unique(np.round(np.arctan2(pts[on_side, 1], pts[on_side, 0]), 9))
    gaps = np.diff(np.append(ang, ang[0] + 2 * np.pi))
    assert np.max(gaps) <= min(spacing / radius, 2 * np.pi / 12) + 1e-6
    assert_allclose([pts[:, 2].min(), pts[:, 2].max()], [-height / 2, height / 2], atol=1e-12)
    # density over random side/cap points
    rng = np.random.default_rng(2)
    a = rng.uniform(0, 2 * np.pi, 200)
    side = np.column_stack([radius * np.cos(a), radius * np.sin(a), rng.uniform(-height / 2, height / 2, 200)])
    rr = radius * np.sqrt(rng.random(200))
    caps = np.column_stack([rr * np.cos(a), rr * np.sin(a), np.where(rng.random(200) < 0.5, -1, 1) * height / 2])
    assert nearest_gap(pts, np.vstack([side, caps])) <= spacing


# ----------------------------------------------------------------------------- Mesh
def test_mesh_uses_its_bounding_box(tmp_path):
    m = Mesh("meshes/table.stl", (1.0, 0.6, 0.05))
    box = Box((1.0, 0.6, 0.05))
    assert_allclose(m.surface_points(0.05), box.surface_points(0.05))
    p = np.array([[0.49, 0.29, 0.02], [0.51, 0, 0]])
    assert m.contains(p).tolist() == [True, False]
    assert m.scale == (1.0, 1.0, 1.0)
    assert m.resolved(tmp_path) == tmp_path / "meshes/table.stl"
    assert m.resolved(None).as_posix() == "meshes/table.stl"
    assert Mesh("/abs/t.stl", (1, 1, 1)).resolved(tmp_path).as_posix() == "/abs/t.stl"
    assert shape_from_dict(m.to_dict()) == m


def test_mesh_rejects_empty_path():
    with pytest.raises(InputError) as info:
        Mesh("", (1, 1, 1))
    assert info.value.field == "path"


# ----------------------------------------------------------------------------- validation
@pytest.mark.parametrize("size", [(0.1, -0.1, 0.1), (0.1, 0.0, 0.1), (-1, -1, -1)])
def test_box_rejects_non_positive_sizes(size):
    with pytest.raises(InputError) as info:
        Box(size)
    assert info.value.field == "size"
    assert "positive" in info.value.problem


@pytest.mark.parametrize("size", [(np.nan, 0.1, 0.1), (0.1, np.inf, 0.1)])
def test_box_rejects_non_finite_sizes(size):
    with pytest.raises(NonFiniteError) as info:
        Box(size)
    assert info.value.field == "size"


@pytest.mark.parametrize("size", [(0.1, 0.1), (0.1, 0.1, 0.1, 0.1), "abc", 0.1])
def test_box_rejects_wrong_length(size):
    with pytest.raises(InputError) as info:
        Box(size)
    assert info.value.field == "size"


@pytest.mark.parametrize("radius,height,field,exc", [
    (-0.1, 0.1, "radius", InputError),
    (0.0, 0.1, "radius", InputError),
    (0.1, -0.1, "height", InputError),
    (np.nan, 0.1, "radius", NonFiniteError),
    (0.1, np.inf, "height", NonFiniteError),
])
def test_cylinder_rejects_bad_values(radius, height, field, exc):
    with pytest.raises(exc) as info:
        Cylinder(radius, height)
    assert info.value.field == field


@pytest.mark.parametrize("data,field,exc", [
    ({"kind": "box", "size": [0.1, -0.2, 0.3]}, "movable[0].shape.size", InputError),
    ({"kind": "box", "size": [0.1, float("nan"), 0.3]}, "movable[0].shape.size", NonFiniteError),
    ({"kind": "box", "size": [0.1, 0.2]}, "movable[0].shape.size", InputError),
    ({"kind": "box", "size": 0.1}, "movable[0].shape.size", InputError),
    ({"kind": "box"}, "movable[0].shape.size", InputError),
    ({"kind": "cylinder", "radius": 0.1}, "movable[0].shape.height", InputError),
    ({"kind": "cylinder", "height": 0.1}, "movable[0].shape.radius", InputError),
    ({"kind": "cylinder", "radius": -0.1, "height": 0.1}, "movable[0].shape.radius", InputError),
    ({"kind": "cylinder", "radius": 0.1, "height": float("inf")}, "movable[0].shape.height", NonFiniteError),
    ({"kind": "mesh", "extents": [1, 1, 1]}, "movable[0].shape.path", InputError),
    ({"kind": "mesh", "path": "t.stl"}, "movable[0].shape.extents", InputError),
    ({"kind": "mesh", "path": "t.stl", "extents": [1, 1, 1], "scale": [1, 0, 1]}, "movable[0].shape.scale",
     InputError),
    ({"kind": "marker", "size": [0.1, 0.1, 0.1]}, "movable[0].shape.size", InputError),
    ({"kind": "sphere", "radius": 0.1}, "movable[0].shape.kind", InputError),
    ({"size": [0.1, 0.1, 0.1]}, "movable[0].shape.kind", InputError),
    ([0.1, 0.1, 0.1], "movable[0].shape", InputError),
])
def test_shape_from_dict_errors_name_the_field(data, field, exc):
    with pytest.raises(exc) as info:
        shape_from_dict(data, "movable[0].shape")
    assert info.value.field == field
    assert str(info.value).startswith(field + ":")


def test_unknown_kind_lists_the_known_ones():
    with pytest.raises(InputError) as info:
        shape_from_dict({"kind": "cone"})
    assert info.value.field == "shape.kind"
    assert "'cone'" in info.value.problem
    for kind in SHAPE_KINDS:
        assert kind in info.value.fix


def test_shape_from_dict_parses_each_kind():
    assert shape_from_dict({"kind": "box", "size": [1, 2, 3]}) == Box((1, 2, 3))
    assert shape_from_dict({"kind": "cylinder", "radius": 0.5, "height": 2}) == Cylinder(0.5, 2)
    m = shape_from_dict({"kind": "mesh", "path": "t.stl", "extents": [1, 2, 3], "scale": [2, 2, 2]})
    assert m == Mesh("t.stl", (1, 2, 3), (2, 2, 2))


def test_tray_is_open_on_top_and_round_trips():
    from lamp_pddl.shapes import Tray, shape_from_dict

    tray = Tray((0.17, 0.17, 0.1), 0.01)
    assert shape_from_dict(tray.to_dict()) == tray
    inside = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -0.0475], [0.08, 0.0, 0.0], [0.0, 0.0, 0.06]])
    assert tray.contains(inside).tolist() == [False, True, True, False]
    with pytest.raises(InputError, match="wall"):
        Tray((0.1, 0.1, 0.1), 0.06)


# ----------------------------------------------------------------------------- Marker
def test_marker_is_a_point_that_occupies_nothing():
    m = Marker()
    assert_allclose(m.half_extents, np.zeros(3))
    assert m.bounding_radius == 0.0
    assert m.surface_points().shape == (0, 3) and m.surface_points(0.001).shape == (0, 3)
    assert m.contains(np.zeros((4, 3)), margin=1.0).tolist() == [False] * 4
    assert m.contains(np.zeros((2, 5, 3))).shape == (2, 5)
    assert m.to_dict() == {"kind": "marker"} and shape_from_dict({"kind": "marker"}) == m
    assert "marker" in SHAPE_KINDS
    assert is_marker(m) and not is_marker(Box((1, 1, 1)))


def test_marker_round_trips_through_scene_yaml(tmp_path):
    from lamp_pddl import FixedObject, ObjectSpec, Pose, RobotSpec, Scene
    from lamp_pddl.files import load_scene, save_scene

    table = FixedObject(ObjectSpec("table", "table", Box((0.9, 0.9, 0.05))), Pose((0.5, 0.0, -0.025)))
    goal = ObjectSpec("goal1", "loc", Marker())
    scene = Scene("s", ("table", "can", "loc"), (table,), (ObjectSpec("can1", "can", Cylinder(0.03, 0.1)), goal),
                  RobotSpec("panda"))
    path = save_scene(scene, tmp_path / "scene.yaml")
    assert "kind: marker" in path.read_text()
    back = load_scene(path)
    assert back == scene and is_marker(back.body("goal1")) and back.movable_names() == ["can1", "goal1"]
