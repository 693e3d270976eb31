"""The three robots of the default backend, as Pinocchio models with coal collision geometry.

Every robot is exposed through a *configuration vector* (``RobotModel.joint_names``) with
box bounds, which is what OMPL plans in and what datasets record:

* ``panda``: the 7 arm joints; fingers locked open (grasping is a kinematic attach), primitive
  collision model ``panda_collision.urdf`` with the SRDF's disabled pairs.
* ``tiago``: ``base_x, base_y, base_yaw, torso`` + 7 arm joints (11). Pinocchio's planar root
  joint stores ``cos, sin`` of the yaw; hand, head and wheel joints are locked.
* ``free_gripper``: ``x, y, z`` and ZYX Euler angles of a free-flying parallel gripper built
  from primitives with the same tool-frame convention as the Panda hand.

Every robot's gripper frame (``gripper``) is a tool centre point with z pointing out of the
palm along the approach direction, so relative poses learned with one robot transfer to another.
"""
from __future__ import annotations

import sysconfig
from dataclasses import dataclass, field
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin

from lamp_pddl.errors import UnknownBackendError
from lamp_pddl.geometry import Pose

REVOLUTE = "revolute"
LINEAR = "linear"


def robot_data_dir() -> Path:
    """example-robot-data's ``robots`` folder (the package ships no Python loader)."""
    share = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data"
    if not (share / "robots").is_dir():
        raise FileNotFoundError(f"example-robot-data not found at {share}; pip install example-robot-data")
    return share / "robots"


@dataclass
class RobotModel:
    """A reduced Pinocchio model plus the mapping to lamp_pddl's configuration vector."""

    name: str
    model: pin.Model
    collision: pin.GeometryModel
    joint_names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    kinds: tuple[str, ...]
    home: np.ndarray
    frames: dict[str, int]
    """Named recorded frames (``gripper``, ``base``) -> Pinocchio frame id."""
    grippers: dict[str, int]
    self_pairs: list[tuple[int, int]]
    planar_base: bool = False
    base_xy_bounds_from_scene: bool = False
    free_base: bool = False
    hand_joints: dict[str, set[int]] = field(default_factory=dict)
    """Per gripper: the joints whose geometry a held object may touch (hand and fingers)."""
    arm_joints: tuple[str, ...] = ()
    """Coordinates that move the gripper relative to the base (all of them when empty)."""

    @property
    def dof(self) -> int:
        return len(self.joint_names)

    def to_pin(self, q: np.ndarray) -> np.ndarray:
        if not self.planar_base:
            return np.asarray(q, float)
        q = np.asarray(q, float)
        return np.concatenate([q[:2], [np.cos(q[2]), np.sin(q[2])], q[3:]])

    def from_pin(self, qp: np.ndarray) -> np.ndarray:
        if not self.planar_base:
            return np.array(qp, float)
        return np.concatenate([qp[:2], [np.arctan2(qp[3], qp[2])], qp[4:]])


# ----------------------------------------------------------------------------- helpers
def reroot(model: pin.Model, cmodel: pin.GeometryModel, base: Pose) -> None:
    """Place the whole robot at ``base`` by premultiplying everything attached to the universe."""
    if base.is_close(Pose.identity(), 1e-12, 1e-12):
        return
    T = pin.XYZQUATToSE3(np.array(base.position + base.quaternion))
    for j in range(1, model.njoints):
        if model.parents[j] == 0:
            model.jointPlacements[j] = T * model.jointPlacements[j]
    for f in model.frames:
        if f.parentJoint == 0 and f.name != "universe":
            f.placement = T * f.placement
    for g in cmodel.geometryObjects:
        if g.parentJoint == 0:
            g.placement = T * g.placement


def _link_of(geom_name: str) -> str:
    return geom_name.rsplit("_", 1)[0]


def filter_self_pairs(model: pin.Model, cmodel: pin.GeometryModel, q_home: np.ndarray,
                      disabled_links: set[frozenset[str]] = frozenset()) -> list[tuple[int, int]]:
    """All geometry pairs minus: same or adjacent joints, SRDF-disabled links, pairs touching at home."""
    geoms = cmodel.geometryObjects
    pairs = []
    for i in range(len(geoms)):
        for j in range(i + 1, len(geoms)):
            ji, jj = geoms[i].parentJoint, geoms[j].parentJoint
            if ji == jj or model.parents[ji] == jj or model.parents[jj] == ji:
                continue
            if ji == 0 and jj == 0:
                continue
            if frozenset((_link_of(geoms[i].name), _link_of(geoms[j].name))) in disabled_links:
                continue
            pairs.append((i, j))
    probe = pin.GeometryModel()
    for g in geoms:
        probe.addGeometryObject(g)
    for i, j in pairs:
        probe.addCollisionPair(pin.CollisionPair(i, j))
    data, pdata = model.createData(), probe.createData()
    pin.computeCollisions(model, data, probe, pdata, q_home, False)
    return [pairs[k] for k in range(len(pairs)) if not pdata.collisionResults[k].isCollision()]


def _srdf_disabled(path: Path) -> set[frozenset[str]]:
    import xml.etree.ElementTree as ET

    out = set()
    for el in ET.parse(path).getroot().iter("disable_collisions"):
        out.add(frozenset((el.get("link1"), el.get("link2"))))
    return out


def convexify(cmodel: pin.GeometryModel) -> None:
    """Replace triangle meshes by their convex hulls: GJK on a hull is ~10x faster than a BVH,
    and a hull is conservative (it contains the mesh), so no collision is missed."""
    for g in cmodel.geometryObjects:
        if isinstance(g.geometry, coal.BVHModelBase):
            g.geometry.buildConvexHull(True, "Qt")
            g.geometry = g.geometry.convex


def merge_hulls(cmodel: pin.GeometryModel, group_of) -> pin.GeometryModel:
    """Replace each group of convex geometries on one joint by the convex hull of their union.

    ``group_of(name)`` returns a group name or None (kept as is). Used for Tiago's hand, whose
    locked fingers are 7-8 small links each: one hull per finger keeps the shape faithful
    (a straight finger is nearly convex) and removes ~35 geometries from every query.
    """
    groups: dict[tuple[int, str], list[pin.GeometryObject]] = {}
    out = pin.GeometryModel()
    for g in cmodel.geometryObjects:
        key = group_of(g.name)
        if key is None or not isinstance(g.geometry, coal.ConvexBase):
            out.addGeometryObject(g)
        else:
            groups.setdefault((g.parentJoint, key), []).append(g)
    for (joint, key), members in sorted(groups.items()):
        points = coal.StdVec_Vec3s()
        for g in members:
            pts = np.asarray(g.geometry.points())
            for p in pts @ g.placement.rotation.T + g.placement.translation:
                points.append(p)
        hull = coal.ConvexBase.convexHull(points, True, "Qt")
        out.addGeometryObject(pin.GeometryObject(f"{key}_0", joint, members[0].parentFrame,
                                                 pin.SE3.Identity(), hull))
    return out


def _tiago_finger(name: str) -> str | None:
    for finger in ("index", "little", "middle", "ring", "thumb"):
        if name.startswith(f"hand_{finger}_"):
            return f"hand_{finger}"
    return None


def _lock(model: pin.Model, cmodel: pin.GeometryModel, keep: set[str], q_ref: np.ndarray):
    lock_ids = [model.getJointId(n) for n in model.names[1:] if n not in keep]
    reduced, (rcmodel,) = pin.buildReducedModel(model, [cmodel], lock_ids, q_ref)
    return reduced, rcmodel


# ----------------------------------------------------------------------------- robots
def build_panda(base: Pose, use_never_pairs: bool = True) -> RobotModel:
    root = robot_data_dir() / "panda_description"
    model, cmodel = pin.buildModelsFromUrdf(str(root / "urdf" / "panda_collision.urdf"),
                                               package_dirs=[str(robot_data_dir().parent.parent)],
                                               geometry_types=[pin.COLLISION])
    q_ref = pin.neutral(model)
    q_ref[7:9] = 0.04  # fingers open
    model, cmodel = _lock(model, cmodel, {f"panda_joint{i}" for i in range(1, 8)}, q_ref)
    reroot(model, cmodel, base)
    home = np.array([0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398])
    pairs = filter_self_pairs(model, cmodel, home, _srdf_disabled(root / "srdf" / "panda.srdf"))
    tcp = model.getFrameId("panda_hand_tcp")
    hand_joint = model.frames[tcp].parentJoint
    return RobotModel(
        "panda", model, cmodel, tuple(f"panda_joint{i}" for i in range(1, 8)),
        np.array(model.lowerPositionLimit), np.array(model.upperPositionLimit), (REVOLUTE,) * 7, home,
        {"gripper": tcp, "base": model.getFrameId("panda_link0")}, {"gripper": tcp}, pairs,
        hand_joints={"gripper": {hand_joint}})


TIAGO_ARM = tuple(f"arm_{i}_joint" for i in range(1, 8))


def build_tiago(base: Pose, use_never_pairs: bool = True) -> RobotModel:
    root = robot_data_dir() / "tiago_description"
    model, cmodel = pin.buildModelsFromUrdf(str(root / "robots" / "tiago.urdf"),
                                               package_dirs=[str(robot_data_dir().parent.parent)],
                                               root_joint=pin.JointModelPlanar(),
                                               geometry_types=[pin.COLLISION])
    q_ref = pin.neutral(model)
    model, cmodel = _lock(model, cmodel, {"root_joint", "torso_lift_joint", *TIAGO_ARM}, q_ref)
    convexify(cmodel)
    cmodel = merge_hulls(cmodel, _tiago_finger)
    # the URDF's hand_safety_box is a 0.2 x 0.115 x 0.18 m safety volume around the whole hand,
    # not a link shape: kept, it makes every grasp approach a collision (the hand's own links,
    # palm and fingers, are checked instead)
    cmodel.removeGeometryObject("hand_safety_box_0")
    reroot(model, cmodel, base)
    grasp = model.getFrameId("hand_grasping_frame")
    gframe = model.frames[grasp]
    # z out of the palm (the grasping frame's x axis), as every lamp_pddl gripper frame
    tcp_placement = gframe.placement * pin.SE3(pin.utils.rotate("y", np.pi / 2), np.zeros(3))
    tcp = model.addFrame(pin.Frame("lamp_tcp", gframe.parentJoint, gframe.parentFrame, tcp_placement,
                                   pin.FrameType.OP_FRAME))
    names = ("base_x", "base_y", "base_yaw", "torso_lift_joint") + TIAGO_ARM
    lower = np.concatenate([[-5.0, -5.0, -np.pi], model.lowerPositionLimit[4:]])
    upper = np.concatenate([[5.0, 5.0, np.pi], model.upperPositionLimit[4:]])
    home = np.array([0.0, 0.0, 0.0, 0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0])
    rm = RobotModel(
        "tiago", model, cmodel, names, lower, upper, (LINEAR, LINEAR, REVOLUTE, LINEAR) + (REVOLUTE,) * 7,
        home, {"gripper": tcp, "base": model.getFrameId("base_footprint")}, {"gripper": tcp}, [],
        planar_base=True, base_xy_bounds_from_scene=True,
        hand_joints={"gripper": {gframe.parentJoint}}, arm_joints=names[3:])
    rm.self_pairs = filter_self_pairs(model, cmodel, rm.to_pin(home))
    if use_never_pairs:
        from lamp_pddl.backends.pinocchio.pair_filter import load_never_pairs

        never = load_never_pairs("tiago")
        names = [g.name for g in cmodel.geometryObjects]
        rm.self_pairs = [(i, j) for i, j in rm.self_pairs if frozenset((names[i], names[j])) not in never]
    return rm


FREE_GRIPPER_OPENING = 0.10
"""Distance between the free gripper's finger pads (m)."""


def build_free_gripper(base: Pose, use_never_pairs: bool = True) -> RobotModel:
    model = pin.Model()
    model.name = "free_gripper"
    jt = model.addJoint(0, pin.JointModelTranslation(), pin.SE3.Identity(), "translation")
    jr = model.addJoint(jt, pin.JointModelSphericalZYX(), pin.SE3.Identity(), "rotation")
    model.appendBodyToJoint(jr, pin.Inertia.FromBox(0.5, 0.06, 0.16, 0.06), pin.SE3.Identity())
    tcp = model.addFrame(pin.Frame("tcp", jr, 0, pin.SE3.Identity(), pin.FrameType.OP_FRAME))
    cmodel = pin.GeometryModel()
    half = FREE_GRIPPER_OPENING / 2
    # palm face 4.5 cm behind the tool point, so a 6.5 cm can centred on it clears the palm
    parts = [("palm", (0.06, 0.16, 0.06), (0.0, 0.0, -0.075)),
             ("finger_left", (0.02, 0.012, 0.06), (0.0, half + 0.006, -0.015)),
             ("finger_right", (0.02, 0.012, 0.06), (0.0, -half - 0.006, -0.015))]
    for name, size, pos in parts:
        cmodel.addGeometryObject(pin.GeometryObject(f"free_gripper_{name}", jr, 0,
                                                    pin.SE3(np.eye(3), np.array(pos)), coal.Box(*size)))
    reroot(model, cmodel, base)
    names = ("x", "y", "z", "yaw", "pitch", "roll")
    lower = np.array([-5.0, -5.0, -0.5, -np.pi, -np.pi / 2, -np.pi])
    upper = np.array([5.0, 5.0, 3.0, np.pi, np.pi / 2, np.pi])
    return RobotModel("free_gripper", model, cmodel, names, lower, upper, (LINEAR,) * 3 + (REVOLUTE,) * 3,
                      np.array([0.0, 0.0, 1.2, 0.0, 0.0, np.pi]), {"gripper": tcp}, {"gripper": tcp}, [],
                      base_xy_bounds_from_scene=True, free_base=True, hand_joints={"gripper": {jr}})


ROBOT_BUILDERS = {"free_gripper": build_free_gripper, "panda": build_panda, "tiago": build_tiago}


def build_robot(name: str, base: Pose) -> RobotModel:
    if name not in ROBOT_BUILDERS:
        raise UnknownBackendError(f"unknown robot {name!r} for backend 'pinocchio'; robots: {sorted(ROBOT_BUILDERS)}")
    return ROBOT_BUILDERS[name](base)
