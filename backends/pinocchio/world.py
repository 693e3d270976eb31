"""The collision world: robot geometry, fixed scenery, movable and held objects in one coal model.

Pairs checked (each with its own coal request):

* robot self pairs, filtered (adjacent links, SRDF, pairs touching at home);
* robot links vs fixed and movable objects (exact contact is a collision), except the robot's
  mounting links vs the fixed body they stand on;
* objects vs objects and vs fixed scenery, with a negative security margin of
  ``contact_tolerance``: resting contact (a can on a table, planks side by side) is not a
  collision, interpenetration deeper than the tolerance is;
* a held object is re-parented to the hand joint; it collides with the scene and the arm but
  not with the hand and fingers holding it.

Markers (:class:`~lamp_pddl.shapes.Marker`, invisible reference points) get no geometry
object at all: nothing can collide with them, and they are not in :attr:`CollisionWorld.index`
(so ``kind``/``owner``, which are per geometry object, never mention them). Their poses live
only in the backend's state; they cannot be attached to a gripper.

Two activity masks exist: ``full`` (every pair: validating a whole state) and ``moving`` (only
pairs with a moving body: what motion planning must re-check, since resting objects cannot
start colliding with each other while the robot moves). Yes/no queries under either mask go
through coal's dynamic AABB tree (a broad phase), so only pairs whose bounding boxes overlap
reach the narrow phase; ``colliding_pairs`` (diagnostics) checks every active pair.
"""
from __future__ import annotations

import warnings
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin

from lamp_pddl.errors import GraspError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import Scene
from lamp_pddl.shapes import Box, Cylinder, Mesh, Shape, Tray, is_marker

from lamp_pddl.backends.pinocchio.robots import RobotModel

ROBOT, FIXED, MOVABLE = "robot", "fixed", "movable"


def se3(p: Pose) -> pin.SE3:
    return pin.XYZQUATToSE3(np.array(p.position + p.quaternion))


def pose_of(m: pin.SE3) -> Pose:
    """``m`` as a Pose: :meth:`Pose.normalized`'s numbers, from plain floats (forward kinematics
    makes ~100,000 of these per solve; the numpy checks took about a tenth of the refinement)."""
    v = pin.SE3ToXYZQUAT(m).tolist()
    return Pose._unit((v[0], v[1], v[2]), (v[3], v[4], v[5], v[6]))


def coal_shape(shape: Shape, mesh_base: Path | None = None):
    if isinstance(shape, Box):
        return coal.Box(*shape.size)
    if isinstance(shape, Cylinder):
        return coal.Cylinder(shape.radius, shape.height)
    if isinstance(shape, Mesh):
        path = shape.resolved(mesh_base)
        if not path.is_file():
            raise FileNotFoundError(f"mesh file {path} not found")
        loader = coal.MeshLoader()
        return loader.load(str(path), np.array(shape.scale))
    raise TypeError(f"unsupported shape {shape!r}")


def _set_request(request, margin: float) -> None:
    """A pair's coal request: its security margin, and GJK from the default guess. Pinocchio
    enables coal's cached GJK guess; with it a pair checked clear at one configuration was
    reported clear again at a colliding one (coal 3.0.3, seen with box-box pairs). The flag is
    deprecated, but setting gjk_initial_guess alone does not switch the cache off."""
    request.security_margin = margin
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        request.enable_cached_gjk_guess = False
    request.gjk_initial_guess = coal.GJKInitialGuess.DefaultGuess


class CollisionWorld:
    """Owns the combined geometry model and answers collision queries for pin configurations."""

    def __init__(self, robot: RobotModel, scene: Scene, contact_tolerance: float = 0.002,
                 mesh_base: Path | None = None):
        self.robot = robot
        self.model = robot.model
        self.data = robot.model.createData()
        self.contact_tolerance = contact_tolerance
        gm = pin.GeometryModel()
        self.kind: list[str] = []
        self.owner: list[str] = []
        for g in robot.collision.geometryObjects:
            gm.addGeometryObject(g)
            self.kind.append(ROBOT)
            self.owner.append(g.name.rsplit("_", 1)[0])
        self.index: dict[str, int] = {}
        self.markers: frozenset[str] = frozenset(
            [f.name for f in scene.fixed if is_marker(f.spec)] + [m.name for m in scene.movable if is_marker(m)])
        for f in scene.fixed:
            if f.name in self.markers:
                continue
            parts = f.spec.shape.parts() if isinstance(f.spec.shape, Tray) else [((0.0, 0.0, 0.0), f.spec.shape)]
            for k, (offset, shape) in enumerate(parts):
                placement = se3(f.pose @ Pose(offset))
                name = f.name if len(parts) == 1 else f"{f.name}#{k}"
                self.index[name] = gm.addGeometryObject(
                    pin.GeometryObject(name, 0, 0, placement, coal_shape(shape, mesh_base)))
                self.kind.append(FIXED)
                self.owner.append(f.name)
        for m in scene.movable:
            if m.name in self.markers:
                continue
            self.index[m.name] = gm.addGeometryObject(
                pin.GeometryObject(m.name, 0, 0, pin.SE3.Identity(), coal_shape(m.shape)))
            self.kind.append(MOVABLE)
            self.owner.append(m.name)
        self.gmodel = gm
        self._tool_pin = robot.model.createData()  # tool_collides's joint placements
        n = len(self.kind)
        pairs: list[tuple[int, int]] = list(robot.self_pairs)
        for i in range(n):
            for j in range(i + 1, n):
                ki, kj = self.kind[i], self.kind[j]
                if ki == ROBOT and kj == ROBOT:
                    continue
                if ki == FIXED and kj == FIXED:
                    continue
                if ki == ROBOT and kj == FIXED and gm.geometryObjects[i].parentJoint == 0:
                    continue  # static robot base vs static scenery
                pairs.append((i, j))
        for i, j in pairs:
            gm.addCollisionPair(pin.CollisionPair(i, j))
        self.pairs = pairs
        self.full = gm.createData()
        self.moving = gm.createData()
        for k, (i, j) in enumerate(pairs):
            margin = 0.0 if ROBOT in (self.kind[i], self.kind[j]) else -contact_tolerance
            for cd in (self.full, self.moving):
                _set_request(cd.collisionRequests[k], margin)
        self.mount_disabled: set[int] = set()
        self.held: dict[int, str] = {}  # geometry index -> gripper
        self._disable_mounting_contacts(robot.to_pin(robot.home))
        self.refresh_masks()
        # Yes/no queries go through coal's dynamic AABB tree: only pairs whose boxes overlap reach
        # the narrow phase, with each pair's own request and activity flag (the same answers as
        # checking every pair, measured on 11000 cafe configurations; 5x faster with 20 cans).
        # The managers read the geometry model and data by reference, so re-parenting a held
        # object and the activity masks need no rebuild.
        manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager
        self._broadphase = {False: manager(self.model, self.gmodel, self.full),  # keyed by moving_only
                            True: manager(self.model, self.gmodel, self.moving)}

    # --------------------------------------------------------------------- masks
    def _disable_mounting_contacts(self, q_home: np.ndarray) -> None:
        """A fixed-base arm's first links touch the table it stands on: not a collision."""
        if self.robot.free_base or self.robot.planar_base:
            return
        pin.computeCollisions(self.model, self.data, self.gmodel, self.full, q_home, False)
        for k, (i, j) in enumerate(self.pairs):
            if self.kind[i] == ROBOT and self.kind[j] == FIXED and self.full.collisionResults[k].isCollision():
                joint = self.gmodel.geometryObjects[i].parentJoint
                if self.model.parents[joint] == 0:
                    self.mount_disabled.add(k)

    def _hand_geoms(self, gripper: str) -> set[int]:
        joints = self.robot.hand_joints[gripper]
        return {i for i, g in enumerate(self.gmodel.geometryObjects)
                if self.kind[i] == ROBOT and g.parentJoint in joints}

    def refresh_masks(self) -> None:
        self._tool_cache: dict[tuple[int, float], object] = {}
        hand_block: set[tuple[int, int]] = set()
        for g, gripper in self.held.items():
            for h in self._hand_geoms(gripper):
                hand_block.add((min(g, h), max(g, h)))
        for k, (i, j) in enumerate(self.pairs):
            active = k not in self.mount_disabled and (i, j) not in hand_block
            moving = active and (self.is_moving(i) or self.is_moving(j))
            for cd, on in ((self.full, active), (self.moving, moving)):
                if on:
                    cd.activateCollisionPair(k)
                else:
                    cd.deactivateCollisionPair(k)

    def is_moving(self, g: int) -> bool:
        return self.gmodel.geometryObjects[g].parentJoint != 0

    # --------------------------------------------------------------------- objects
    def set_object_pose(self, name: str, pose: Pose) -> None:
        if name in self.markers:
            return  # no geometry to place
        g = self.index[name]
        if g not in self.held:
            self.gmodel.geometryObjects[g].placement = se3(pose)

    def attach(self, name: str, gripper: str, tcp_to_obj: Pose) -> None:
        """Hold ``name`` in ``gripper`` at ``tcp_to_obj``; re-holding only moves the grasp."""
        if name in self.markers:
            raise GraspError(f"{name} is a marker (an invisible reference point): there is nothing to grasp")
        g = self.index[name]
        frame = self.model.frames[self.robot.grippers[gripper]]
        geom = self.gmodel.geometryObjects[g]
        geom.parentJoint = frame.parentJoint
        geom.parentFrame = self.robot.grippers[gripper]
        geom.placement = frame.placement * se3(tcp_to_obj)
        if self.held.get(g) != gripper:  # the pair masks depend only on who holds what
            self.held[g] = gripper
            self.refresh_masks()

    def detach(self, name: str, world_pose: Pose) -> None:
        g = self.index[name]
        geom = self.gmodel.geometryObjects[g]
        geom.parentJoint = 0
        geom.parentFrame = 0
        geom.placement = se3(world_pose)
        self.held.pop(g, None)
        self.refresh_masks()

    def held_relative(self, name: str) -> Pose:
        """The held object's pose in its gripper's frame."""
        g = self.index[name]
        frame = self.model.frames[self.robot.grippers[self.held[g]]]
        return pose_of(frame.placement.actInv(self.gmodel.geometryObjects[g].placement))

    # --------------------------------------------------------------------- queries
    def collides(self, qpin: np.ndarray, moving_only: bool = False) -> bool:
        return bool(pin.computeCollisions(self.model, self.data, self._broadphase[moving_only], qpin, True))

    def collides_pairwise(self, qpin: np.ndarray, moving_only: bool = False) -> bool:
        """:meth:`collides` checking every active pair, without the broad phase (the reference)."""
        cd = self.moving if moving_only else self.full
        return bool(pin.computeCollisions(self.model, self.data, self.gmodel, cd, qpin, True))

    def tool_collides(self, gripper: str, tool: Pose, slack: float = 0.0005) -> bool:
        """Does what is rigid with ``gripper``'s tool frame -- the link carrying it, the hand and
        locked fingers, a held object -- meet a piece of scenery or a lying object when the tool
        is at ``tool``, whatever the rest of the arm does? Then no configuration reaching
        ``tool`` is collision-free, and IK need not try its restarts (a Keva leg stood on end
        from a face grasp puts the Panda's wrist into the table: 21 descents per candidate).

        Only those pairs are active in the geometry data it checks, each with the full mask's
        margin less ``slack`` (m), so that a solution within IK's tolerance (0.1 mm, 1 mrad) of
        ``tool`` is never refused here; the tool's joint is put where ``tool`` needs it and the
        check runs in Pinocchio, as :meth:`collides` does."""
        frame = self.model.frames[self.robot.grippers[gripper]]
        gdata = self._tool_data(frame.parentJoint, slack)
        if gdata is None:
            return False
        self._tool_pin.oMi[frame.parentJoint] = se3(tool) * frame.placement.inverse()
        pin.updateGeometryPlacements(self.model, self._tool_pin, self.gmodel, gdata[0])
        gdata[1].update(False)
        return bool(pin.computeCollisions(gdata[1], True))

    def _tool_data(self, joint: int, slack: float):
        """Geometry data with only the active pairs of a geometry on ``joint`` and one standing
        in the world (scenery, a lying object); None if there are none. Cached until the masks
        change (a body held or let go)."""
        key = (joint, slack)
        if key not in self._tool_cache:
            geoms = self.gmodel.geometryObjects
            gdata = self.gmodel.createData()
            any_pair = False
            for k, (i, j) in enumerate(self.pairs):
                rigid = [g for g in (i, j) if geoms[g].parentJoint == joint]
                world = [g for g in (i, j) if geoms[g].parentJoint == 0 and self.kind[g] != ROBOT]
                on = self.full.activeCollisionPairs[k] and len(rigid) == 1 and len(world) == 1
                if on:
                    any_pair = True
                    gdata.activateCollisionPair(k)
                    _set_request(gdata.collisionRequests[k], self.full.collisionRequests[k].security_margin - slack)
                else:
                    gdata.deactivateCollisionPair(k)
            manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(self.model, self.gmodel, gdata)
            self._tool_cache[key] = (gdata, manager) if any_pair else None
        return self._tool_cache[key]

    def colliding_pairs(self, qpin: np.ndarray) -> list[tuple[str, str]]:
        pin.computeCollisions(self.model, self.data, self.gmodel, self.full, qpin, False)
        out = set()
        for k, (i, j) in enumerate(self.pairs):
            if self.full.activeCollisionPairs[k] and self.full.collisionResults[k].isCollision():
                out.add(tuple(sorted((self.owner[i], self.owner[j]))))
        return sorted(out)

    def frame_poses(self, qpin: np.ndarray, frame_ids: dict[str, int]) -> dict[str, Pose]:
        pin.framesForwardKinematics(self.model, self.data, qpin)
        return {name: pose_of(self.data.oMf[fid]) for name, fid in frame_ids.items()}

    def object_world_pose(self, name: str, qpin: np.ndarray) -> Pose:
        g = self.index[name]
        geom = self.gmodel.geometryObjects[g]
        if geom.parentJoint == 0:
            return pose_of(geom.placement)
        pin.forwardKinematics(self.model, self.data, qpin)
        return pose_of(self.data.oMi[geom.parentJoint] * geom.placement)
