"""Tasks: a scene, an initial state and a goal in one of the paper's three forms.

* :class:`StructureGoal` -- slots (object type + pose relative to an ``anchor``) that objects
  of that type must fill, in any assignment (planks are interchangeable), up to the shape's
  symmetries (a box turned 180 degrees about an axis looks the same);
* :class:`RegionGoal` -- each named object resting ``on`` a body's top, or ``inside`` a
  volume (a box region given by pose and size), and statically supported;
* :class:`PoseGoal` -- each named object at a world pose.

Files are YAML with schema ``lamp_pddl.task/1`` (see ``docs/formats.md``). The goal is
checked geometrically by :func:`goal_satisfied`, independently of any learned model.

Markers (:class:`~lamp_pddl.shapes.Marker`, e.g. goal locations) are movable bodies of the
scene with a pose in every state, but never goal objects: a goal may not name one, and
structure slots are filled by physical objects only (a marker sitting on a slot fills nothing).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Union

import numpy as np
import yaml

from lamp_pddl.errors import InputError
from lamp_pddl.files import read_mapping, write_atomic
from lamp_pddl.geometry import Pose, quat_angle, quat_from_axis_angle, quat_multiply, quat_rotate
from lamp_pddl.scene import ObjectSpec, Scene, WorldState, parse_pose, pose_to_dict
from lamp_pddl.shapes import Box, Cylinder, is_marker
from lamp_pddl.support import SupportConfig, check_support

TASK_SCHEMA = "lamp_pddl.task/1"


@dataclass(frozen=True)
class GoalTolerance:
    position: float = 0.01
    angle: float = 0.1


@dataclass(frozen=True)
class StructureGoal:
    anchor: Pose
    slots: tuple[tuple[str, Pose], ...]
    """(object type, pose relative to the anchor) per slot."""
    tolerance: GoalTolerance = GoalTolerance()
    kind = "structure"

    def world_slots(self) -> list[tuple[str, Pose]]:
        return [(t, self.anchor @ p) for t, p in self.slots]


@dataclass(frozen=True)
class RegionGoal:
    on: tuple[tuple[str, str], ...] = ()
    """(object, supporting body) pairs."""
    inside: tuple[tuple[str, Pose, tuple[float, float, float]], ...] = ()
    """(object, region pose, region size) triples: the object's centre must lie in the box."""
    kind = "regions"


@dataclass(frozen=True)
class PoseGoal:
    targets: tuple[tuple[str, Pose], ...]
    tolerance: GoalTolerance = GoalTolerance()
    kind = "poses"


Goal = Union[StructureGoal, RegionGoal, PoseGoal]


@dataclass(frozen=True)
class Task:
    name: str
    domain: str
    scene: Scene
    initial: WorldState
    goal: Goal | None = None
    description: str = ""

    def __post_init__(self):
        self.initial.validate_for(self.scene)
        markers = {m.name for m in self.scene.movable if is_marker(m)} | {f.name for f in self.scene.fixed
                                                                           if is_marker(f.spec)}
        names = set(self.scene.movable_names()) | markers  # markers are reported below, not as missing
        bodies = set(self.scene.body_names())
        held = sorted(o for o in self.initial.held.values() if o in markers)
        if held:
            raise InputError("initial.held", f"{held[0]!r} is a marker and cannot be held", "hold an object or null")
        goal = self.goal
        missing: list[str] = []
        named: list[str] = []
        if isinstance(goal, RegionGoal):
            named = [o for o, _ in goal.on] + [o for o, *_ in goal.inside] + [s for _, s in goal.on]
            missing = [o for o, _ in goal.on if o not in names] + [o for o, *_ in goal.inside if o not in names]
            missing += [s for _, s in goal.on if s not in bodies]
        elif isinstance(goal, PoseGoal):
            named = [o for o, _ in goal.targets]
            missing = [o for o in named if o not in names]
        elif isinstance(goal, StructureGoal):
            types = {m.type for m in physical_objects(self.scene)}
            missing = [t for t, _ in goal.slots if t not in types]
        if missing:
            raise InputError("goal", f"names not in the scene: {sorted(set(missing))}",
                             "use the scene's objects and types (structure slots need a type of physical objects)")
        used = sorted(set(named) & markers)
        if used:
            raise InputError("goal", f"{used} are markers: reference points are not goal objects and support nothing",
                             "name physical objects and bodies in the goal")

    # ------------------------------------------------------------------ I/O
    def to_dict(self) -> dict[str, Any]:
        init = self.initial
        return {"schema": TASK_SCHEMA, "name": self.name, "domain": self.domain, "description": self.description,
                "scene": self.scene.to_dict(),
                "initial": {"poses": {n: pose_to_dict(p) for n, p in init.poses.items()},
                            "joints": list(init.joints), "held": dict(init.held)},
                "goal": _goal_to_dict(self.goal)}

    @staticmethod
    def from_dict(data: Any, source: str | None = None) -> "Task":
        try:
            return _task_from_dict(data)
        except InputError as err:
            raise err.within(None, source) from None

    def save(self, path: str | Path) -> Path:
        return write_atomic(path, yaml.safe_dump(self.to_dict(), sort_keys=False))

    @staticmethod
    def load(path: str | Path) -> "Task":
        return Task.from_dict(read_mapping(path), str(path))


def _goal_to_dict(goal: Goal | None) -> dict[str, Any] | None:
    if goal is None:
        return None
    if isinstance(goal, StructureGoal):
        return {"kind": "structure", "anchor": pose_to_dict(goal.anchor),
                "slots": [{"type": t, "pose": pose_to_dict(p)} for t, p in goal.slots],
                "tolerance": {"position": goal.tolerance.position, "angle": goal.tolerance.angle}}
    if isinstance(goal, RegionGoal):
        return {"kind": "regions", "on": [{"object": o, "body": s} for o, s in goal.on],
                "inside": [{"object": o, "pose": pose_to_dict(p), "size": list(sz)} for o, p, sz in goal.inside]}
    return {"kind": "poses", "targets": [{"object": o, "pose": pose_to_dict(p)} for o, p in goal.targets],
            "tolerance": {"position": goal.tolerance.position, "angle": goal.tolerance.angle}}


def _tolerance(d: Any) -> GoalTolerance:
    d = d or {}
    return GoalTolerance(float(d.get("position", 0.01)), float(d.get("angle", 0.1)))


def _goal_from_dict(d: Any) -> Goal | None:
    if d is None:
        return None
    if not isinstance(d, dict) or "kind" not in d:
        raise InputError("goal.kind", "missing", "use kind: structure, regions or poses")
    kind = d["kind"]
    if kind == "structure":
        slots = tuple((s["type"], parse_pose(s["pose"], f"goal.slots[{i}].pose")) for i, s in enumerate(d.get("slots", [])))
        return StructureGoal(parse_pose(d.get("anchor", {}), "goal.anchor"), slots, _tolerance(d.get("tolerance")))
    if kind == "regions":
        on = tuple((e["object"], e["body"]) for e in d.get("on", []))
        inside = tuple((e["object"], parse_pose(e["pose"], f"goal.inside[{i}].pose"), tuple(float(x) for x in e["size"]))
                       for i, e in enumerate(d.get("inside", [])))
        return RegionGoal(on, inside)
    if kind == "poses":
        targets = tuple((e["object"], parse_pose(e["pose"], f"goal.targets[{i}].pose"))
                        for i, e in enumerate(d.get("targets", [])))
        return PoseGoal(targets, _tolerance(d.get("tolerance")))
    raise InputError("goal.kind", f"unknown goal kind {kind!r}", "use structure, regions or poses")


def _task_from_dict(d: Any) -> Task:
    if not isinstance(d, dict):
        raise InputError("", "a task must be a mapping", "see docs/formats.md")
    if d.get("schema") != TASK_SCHEMA:
        raise InputError("schema", f"unsupported task schema {d.get('schema')!r}", f"set schema: {TASK_SCHEMA}")
    for key in ("name", "domain", "scene", "initial"):
        if key not in d:
            raise InputError(key, "missing", f"add '{key}'")
    try:
        scene = Scene.from_dict(d["scene"])
    except InputError as err:
        raise err.within("scene") from None
    init = d["initial"]
    poses = {n: parse_pose(p, f"initial.poses.{n}") for n, p in (init.get("poses") or {}).items()}
    try:
        state = WorldState(poses, tuple(init.get("joints") or ()), dict(init.get("held") or {}))
    except InputError as err:
        raise err.within("initial") from None
    try:
        goal = _goal_from_dict(d.get("goal"))
    except (KeyError, TypeError) as exc:
        raise InputError("goal", f"malformed goal: {exc!r}", "see docs/formats.md for the goal forms") from None
    return Task(d["name"], d["domain"], scene, state, goal, str(d.get("description", "")))


# ---------------------------------------------------------------------- goal checking
def physical_objects(scene: Scene) -> list[ObjectSpec]:
    """The scene's movable objects that are not markers: what can be picked, placed and checked."""
    return [m for m in scene.movable if not is_marker(m)]


def _symmetries(spec: ObjectSpec) -> list[np.ndarray]:
    """Rotations (quaternions, local frame) under which the shape looks the same."""
    ident = np.array([0.0, 0.0, 0.0, 1.0])
    if isinstance(spec.shape, Box):
        return [ident] + [quat_from_axis_angle(np.eye(3)[i], np.pi) for i in range(3)]
    if isinstance(spec.shape, Cylinder):
        return [ident, quat_from_axis_angle(np.eye(3)[0], np.pi)]
    return [ident]


def pose_error(spec: ObjectSpec, pose: Pose, target: Pose) -> tuple[float, float]:
    """(position error m, rotation error rad) up to the shape's symmetries."""
    dp = float(np.linalg.norm(np.subtract(pose.position, target.position)))
    q = np.array(pose.quaternion)
    t = np.array(target.quaternion)
    if isinstance(spec.shape, Cylinder):  # any turn about the axis is the same; ends are alike
        za, zb = quat_rotate(q, np.array([0, 0, 1.0])), quat_rotate(t, np.array([0, 0, 1.0]))
        return dp, float(np.arccos(np.clip(abs(np.dot(za, zb)), 0.0, 1.0)))
    return dp, float(min(quat_angle(quat_multiply(q, s), t) for s in _symmetries(spec)))


def _matching_size(costs_ok: np.ndarray) -> int:
    """How many slots (rows) a maximum matching to objects (cols) fills (augmenting paths)."""
    n_slots, n_obj = costs_ok.shape
    owner = [-1] * n_obj

    def augment(r: int, seen: list[bool]) -> bool:
        for c in range(n_obj):
            if costs_ok[r, c] and not seen[c]:
                seen[c] = True
                if owner[c] < 0 or augment(owner[c], seen):
                    owner[c] = r
                    return True
        return False

    return sum(augment(r, [False] * n_obj) for r in range(n_slots))


@dataclass(frozen=True)
class GoalGap:
    """One part of a goal a state misses, and which bodies could mend it: at least ``needed``
    of ``bodies`` must stand elsewhere (a pose or region goal: its one object; a structure:
    ``needed`` unfilled slots of a type, and ``bodies`` the objects of that type in no slot).

    Why the bodies: a refiner whose refined plan ends with the goal missed can back up to the
    step that last moved them (:meth:`lamp_pddl.solve.refine.Refiner.refine`), rather than
    resampling the last steps first; a body a plan never moves cannot be mended by that plan."""

    reason: str
    bodies: tuple[str, ...]
    needed: int = 1


def goal_gaps(task: Task, state: WorldState, support: SupportConfig = SupportConfig()) -> list[GoalGap]:
    """What of the task's goal ``state`` misses geometrically (empty: the goal is met)."""
    goal, scene = task.goal, task.scene
    if goal is None:
        return []
    gaps: list[GoalGap] = []
    held = {o for o in state.held.values() if o}
    if isinstance(goal, PoseGoal):
        for obj, target in goal.targets:
            dp, da = pose_error(scene.body(obj), state.poses[obj], target)
            if dp > goal.tolerance.position or da > goal.tolerance.angle:
                gaps.append(GoalGap(f"{obj} is {dp:.3f} m / {da:.3f} rad from its goal pose", (obj,)))
    elif isinstance(goal, StructureGoal):
        for typ in sorted({t for t, _ in goal.slots}):
            slots = [p for t, p in goal.world_slots() if t == typ]
            objs = [m for m in physical_objects(scene) if m.type == typ]
            ok = np.array([[all(e <= tol for e, tol in zip(pose_error(m, state.poses[m.name], s),
                                                            (goal.tolerance.position, goal.tolerance.angle)))
                            for m in objs] for s in slots], dtype=bool).reshape(len(slots), len(objs))
            unfilled = len(slots) - _matching_size(ok)
            if unfilled:
                filled = int(ok.any(axis=1).sum())
                gaps.append(GoalGap(f"structure: only {filled} of {len(slots)} {typ} slots can be filled",
                                    tuple(m.name for m, used in zip(objs, ok.any(axis=0)) if not used), unfilled))
    else:
        others = [(f.spec, f.pose) for f in scene.fixed]
        for obj, body in goal.on:
            rest = others + [(scene.body(n), p) for n, p in state.poses.items() if n != obj and n not in held]
            verdict = check_support(scene.body(obj), state.poses[obj], rest, support)
            if obj in held or body not in verdict.supporters:
                gaps.append(GoalGap(f"{obj} is not resting on {body} ({verdict.reason})", (obj,)))
        for obj, region, size in goal.inside:
            local = region.inverse().transform_points(np.array(state.poses[obj].position)[None])[0]
            if obj in held or np.any(np.abs(local) > 0.5 * np.array(size)):
                gaps.append(GoalGap(f"{obj} is not inside its goal region", (obj,)))
    return gaps


def goal_satisfied(task: Task, state: WorldState, support: SupportConfig = SupportConfig()) -> tuple[bool, list[str]]:
    """Does ``state`` meet the task's goal geometrically? Returns (ok, reasons for failure)."""
    gaps = goal_gaps(task, state, support)
    return not gaps, [g.reason for g in gaps]
