"""Scenes and world states: what exists, and where everything is.

A :class:`Scene` is static knowledge: declared object types, fixed scenery with poses,
movable objects (shape only; their poses live in the state), the robot and named frames
(e.g. goal locations). A :class:`WorldState` is one instant: every movable body's pose, the
robot's joint values and what each gripper holds.

Validation happens at construction. Errors (all :class:`~lamp_pddl.errors.InputError`):

* :class:`~lamp_pddl.errors.NonFiniteError` -- NaN/inf in a pose, size or joint value;
* :class:`~lamp_pddl.errors.QuaternionError` -- a quaternion that is not unit;
* :class:`~lamp_pddl.errors.UnknownTypeError` -- an object type not in ``Scene.types``;
* :class:`~lamp_pddl.errors.DuplicateNameError` -- two bodies/frames/types with one name;
* :class:`~lamp_pddl.errors.PddlNameError` -- a name PDDL cannot use (must match
  ``[a-z][a-z0-9_-]*`` and not be a PDDL keyword); names become PDDL objects and types.

Each error's ``field`` is a dotted path such as ``movable[3].type`` so a user can find the value.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from lamp_pddl.errors import (DuplicateNameError, InputError, NonFiniteError, PddlNameError,
                              UnknownTypeError)
from lamp_pddl.geometry import Pose
from lamp_pddl.shapes import Shape, shape_from_dict

SCENE_SCHEMA = "lamp_pddl.scene/1"
PDDL_NAME = re.compile(r"^[a-z][a-z0-9_\-]*$")
PDDL_RESERVED = frozenset({
    # PDDL keywords (also those of PDDL 3 / PDDL+): unified-planning's PDDLWriter renames any name
    # equal to one (a type `goal` would be written as `goal_`), so they are refused up front.
    "action", "adl", "all", "always", "always-within", "and", "assign", "at", "at-most-once", "condition",
    "conditional-effects", "constants", "constraints", "contingent", "continuous-effects", "decrease", "define",
    "derived", "derived-predicates", "disjunctive-preconditions", "domain", "duration", "durative-action",
    "durative-actions", "effect", "either", "end", "equality", "event", "existential-preconditions", "exists",
    "fluents", "forall", "goal", "hold-after", "hold-during", "imply", "increase", "init", "is-violated",
    "maximize", "metric", "minimize", "negative-preconditions", "not", "number", "object", "objects", "or",
    "over", "parameters", "precondition", "predicates", "preference", "preferences", "problem", "process",
    "quantified-preconditions", "requirements", "scale-down", "scale-up", "sometime", "sometime-after",
    "sometime-before", "start", "strips", "time", "timed-initial-effects", "timed-initial-literals",
    "total-cost", "total-time", "types", "typing", "universal-preconditions", "when", "within",
})
SYMMETRY_AXES = ("x", "y", "z")


def check_pddl_name(name: Any, field_name: str) -> str:
    """Return ``name`` if PDDL can use it as an identifier, else raise PddlNameError."""
    if not isinstance(name, str) or not PDDL_NAME.match(name) or name in PDDL_RESERVED:
        raise PddlNameError(
            field_name, f"{name!r} is not a usable PDDL name",
            "use lower-case letters, digits, '_' or '-', starting with a letter, and no PDDL keyword")
    return name


def parse_pose(data: Any, field_name: str) -> Pose:
    """Parse a pose from ``{position: [..], quaternion: [..]}`` or a 7-list."""
    try:
        if isinstance(data, Pose):
            return data
        if isinstance(data, dict):
            return Pose(tuple(data.get("position", (0, 0, 0))), tuple(data.get("quaternion", (0, 0, 0, 1))))
        return Pose.from_array(data)
    except InputError as err:
        if err.field == "pose":  # Pose.from_array's name for the whole 7-vector, i.e. field_name itself
            raise type(err)(field_name, err.problem, err.fix, err.source) from None
        raise err.within(field_name) from None
    except (TypeError, ValueError) as exc:
        raise InputError(field_name, f"bad pose {data!r}: {exc}",
                         "write {position: [x, y, z], quaternion: [qx, qy, qz, qw]}") from None


def pose_to_dict(p: Pose) -> dict[str, list[float]]:
    return {"position": list(p.position), "quaternion": list(p.quaternion)}


@dataclass(frozen=True)
class ObjectSpec:
    """A body: PDDL-usable ``name`` and ``type``, a ``shape``, and an optional symmetry.

    ``symmetry_axis`` (``"x"``, ``"y"`` or ``"z"`` of the local frame) declares that the body
    looks the same when turned about that axis; ``symmetry_order`` is the number of identical
    turns (0 = continuous, as a can; 2 = half-turn, as a plank about its long axis).
    """

    name: str
    type: str
    shape: Shape
    symmetry_axis: str | None = None
    symmetry_order: int = 0

    def __post_init__(self):
        check_pddl_name(self.name, "name")
        check_pddl_name(self.type, "type")
        if self.symmetry_axis is not None and self.symmetry_axis not in SYMMETRY_AXES:
            raise InputError("symmetry_axis", f"{self.symmetry_axis!r} is not an axis", "use x, y, z or null")
        if not isinstance(self.symmetry_order, int) or self.symmetry_order < 0 or self.symmetry_order == 1:
            raise InputError("symmetry_order", f"bad order {self.symmetry_order!r}",
                             "use 0 (continuous) or an integer >= 2")

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"name": self.name, "type": self.type, "shape": self.shape.to_dict()}
        if self.symmetry_axis is not None:
            d["symmetry_axis"] = self.symmetry_axis
        if self.symmetry_axis is not None or self.symmetry_order:
            d["symmetry_order"] = self.symmetry_order
        return d

    @staticmethod
    def from_dict(data: Any, field_name: str) -> "ObjectSpec":
        if not isinstance(data, dict):
            raise InputError(field_name, "expected a mapping", "write {name: ..., type: ..., shape: ...}")
        for key in ("name", "type", "shape"):
            if key not in data:
                raise InputError(f"{field_name}.{key}", "missing", f"add '{key}'")
        shape = shape_from_dict(data["shape"], f"{field_name}.shape")
        try:
            # symmetry_order is validated by ObjectSpec (int() would truncate 2.5 or raise a bare ValueError)
            return ObjectSpec(data["name"], data["type"], shape, data.get("symmetry_axis"),
                              data.get("symmetry_order", 0))
        except InputError as err:
            raise err.within(field_name) from None


@dataclass(frozen=True)
class FixedObject:
    """Fixed scenery (tables, walls, a counter): a spec and its world pose."""

    spec: ObjectSpec
    pose: Pose

    @property
    def name(self) -> str:
        return self.spec.name


@dataclass(frozen=True)
class RobotSpec:
    """Which robot model (by the backend's robot name) and where its root stands."""

    model: str
    base_pose: Pose = field(default_factory=Pose)

    def to_dict(self) -> dict[str, Any]:
        return {"model": self.model, "base_pose": pose_to_dict(self.base_pose)}


@dataclass(frozen=True)
class Scene:
    """Everything static about a world. See the module docstring for validation."""

    name: str
    types: tuple[str, ...]
    fixed: tuple[FixedObject, ...]
    movable: tuple[ObjectSpec, ...]
    robot: RobotSpec
    frames: tuple[tuple[str, Pose], ...] = ()

    def __post_init__(self):
        check_pddl_name(self.name, "name")
        object.__setattr__(self, "types", tuple(self.types))
        object.__setattr__(self, "fixed", tuple(self.fixed))
        object.__setattr__(self, "movable", tuple(self.movable))
        object.__setattr__(self, "frames", tuple((n, p) for n, p in self.frames))
        seen_types: set[str] = set()
        for i, t in enumerate(self.types):
            check_pddl_name(t, f"types[{i}]")
            if t in seen_types:
                raise DuplicateNameError(f"types[{i}]", f"type {t!r} declared twice", "declare each type once")
            seen_types.add(t)
        names: dict[str, str] = {}

        def claim(name: str, where: str) -> None:
            if name in names:
                raise DuplicateNameError(f"{where}.name", f"{name!r} is already used by {names[name]}",
                                         "give every body and frame a unique name")
            names[name] = where

        for i, f in enumerate(self.fixed):
            self._check_type(f.spec, f"fixed[{i}]")
            claim(f.spec.name, f"fixed[{i}]")
        for i, m in enumerate(self.movable):
            self._check_type(m, f"movable[{i}]")
            claim(m.name, f"movable[{i}]")
        for i, (n, _) in enumerate(self.frames):
            check_pddl_name(n, f"frames[{i}].name")
            claim(n, f"frames[{i}]")

    def _check_type(self, spec: ObjectSpec, where: str) -> None:
        if spec.type not in self.types:
            raise UnknownTypeError(f"{where}.type", f"type {spec.type!r} is not declared",
                                   f"add it to 'types' or use one of {list(self.types)}")

    # lookups ------------------------------------------------------------------------
    def body(self, name: str) -> ObjectSpec:
        for f in self.fixed:
            if f.spec.name == name:
                return f.spec
        for m in self.movable:
            if m.name == name:
                return m
        raise InputError("body", f"no body named {name!r}", f"use one of {self.body_names()}")

    def body_names(self) -> list[str]:
        return [f.spec.name for f in self.fixed] + [m.name for m in self.movable]

    def movable_names(self) -> list[str]:
        return [m.name for m in self.movable]

    def fixed_pose(self, name: str) -> Pose:
        for f in self.fixed:
            if f.spec.name == name:
                return f.pose
        raise InputError("fixed", f"no fixed object named {name!r}", "check the scene's fixed objects")

    def frame(self, name: str) -> Pose:
        for n, p in self.frames:
            if n == name:
                return p
        raise InputError("frames", f"no frame named {name!r}", "check the scene's frames")

    # I/O ----------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        return {
            "schema": SCENE_SCHEMA,
            "name": self.name,
            "types": list(self.types),
            "robot": self.robot.to_dict(),
            "fixed": [dict(f.spec.to_dict(), pose=pose_to_dict(f.pose)) for f in self.fixed],
            "movable": [m.to_dict() for m in self.movable],
            "frames": [{"name": n, "pose": pose_to_dict(p)} for n, p in self.frames],
        }

    @staticmethod
    def from_dict(data: Any, source: str | None = None) -> "Scene":
        """Build and validate a scene from parsed YAML/JSON; errors name ``source`` and field."""
        try:
            return Scene._from_dict(data)
        except InputError as err:
            raise err.within(None, source) from None

    @staticmethod
    def _from_dict(data: Any) -> "Scene":
        if not isinstance(data, dict):
            raise InputError("", "a scene must be a mapping", "see docs/formats.md in the lamp_pddl repository for the scene layout")
        schema = data.get("schema")
        if schema != SCENE_SCHEMA:
            raise InputError("schema", f"unsupported scene schema {schema!r}", f"set schema: {SCENE_SCHEMA}")
        for key in ("name", "types", "robot"):
            if key not in data:
                raise InputError(key, "missing", f"add '{key}'")
        if not isinstance(data["types"], list):
            raise InputError("types", "must be a list of type names", "write types: [can, table]")
        robot = data["robot"]
        if not isinstance(robot, dict) or "model" not in robot:
            raise InputError("robot.model", "missing", "name a robot, e.g. robot: {model: panda}")
        fixed = []
        for i, f in enumerate(data.get("fixed") or []):
            spec = ObjectSpec.from_dict(f, f"fixed[{i}]")
            if "pose" not in f:
                raise InputError(f"fixed[{i}].pose", "missing", "give the fixed object's world pose")
            fixed.append(FixedObject(spec, parse_pose(f["pose"], f"fixed[{i}].pose")))
        movable = [ObjectSpec.from_dict(m, f"movable[{i}]") for i, m in enumerate(data.get("movable") or [])]
        frames = []
        for i, fr in enumerate(data.get("frames") or []):
            if not isinstance(fr, dict) or "name" not in fr or "pose" not in fr:
                raise InputError(f"frames[{i}]", "a frame needs 'name' and 'pose'", "write {name: ..., pose: ...}")
            frames.append((fr["name"], parse_pose(fr["pose"], f"frames[{i}].pose")))
        return Scene(data["name"], tuple(data["types"]), tuple(fixed), tuple(movable),
                     RobotSpec(robot["model"], parse_pose(robot.get("base_pose", {}), "robot.base_pose")),
                     tuple(frames))


@dataclass(frozen=True, eq=False)
class WorldState:
    """One instant: movable poses by name, robot joint values, held object per gripper.

    ``joints`` is the robot's configuration vector in the backend's coordinates (see
    ``Backend.joint_names``). ``held`` maps each gripper name to the held object or ``None``.
    Treat instances as values: ``with_*`` return modified copies.
    """

    poses: Mapping[str, Pose]
    joints: tuple[float, ...]
    held: Mapping[str, str | None] = field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "poses", dict(sorted(self.poses.items())))
        object.__setattr__(self, "held", dict(sorted(self.held.items())))
        try:
            q = np.asarray(self.joints, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise InputError("joints", f"expected numbers, got {self.joints!r}",
                             "give joint values as numbers") from None
        if not np.all(np.isfinite(q)):
            bad = int(np.flatnonzero(~np.isfinite(q))[0])
            raise NonFiniteError(f"joints[{bad}]", f"non-finite joint value {q[bad]}", "give finite joint values")
        object.__setattr__(self, "joints", tuple(float(x) for x in q))
        for name, p in self.poses.items():
            if not isinstance(p, Pose):
                raise InputError(f"poses.{name}", f"expected a Pose, got {type(p).__name__}", "use lamp_pddl.Pose")

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, WorldState) and self.poses == other.poses
                and self.joints == other.joints and self.held == other.held)

    @property
    def q(self) -> np.ndarray:
        return np.array(self.joints)

    def with_joints(self, q) -> "WorldState":
        return WorldState(self.poses, tuple(np.asarray(q, float)), self.held)

    def with_pose(self, name: str, pose: Pose) -> "WorldState":
        poses = dict(self.poses)
        poses[name] = pose
        return WorldState(poses, self.joints, self.held)

    def with_held(self, gripper: str, obj: str | None) -> "WorldState":
        held = dict(self.held)
        held[gripper] = obj
        return WorldState(self.poses, self.joints, held)

    def validate_for(self, scene: Scene) -> None:
        """Raise InputError unless this state has a pose for exactly the scene's movables."""
        movable = set(scene.movable_names())
        for name in self.poses:
            if name not in movable:
                raise InputError(f"poses.{name}", f"{name!r} is not a movable object of scene {scene.name!r}",
                                 f"use one of {sorted(movable)}")
        missing = sorted(movable - set(self.poses))
        if missing:
            raise InputError("poses", f"no pose for {missing}", "give every movable object a pose")
        for g, obj in self.held.items():
            if obj is not None and obj not in movable:
                raise InputError(f"held.{g}", f"{obj!r} is not a movable object", "hold a movable object or None")
