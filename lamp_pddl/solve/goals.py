"""Goal transcription: a task's geometric goal -> atoms of the learned vocabulary (paper Sec. 4).

* **Structure** (Keva, Jenga): objects of each slot type are assigned to the slots in name order,
  numbers in names compared as numbers (``block2`` before ``block10``: the order a scene lists
  its objects in; lexicographically, a tower's first layer would take blocks 1, 10 and 11, from
  deep inside a supply laid out in that order). A naming, not an ordering: the planner decides
  what is built when. The goal is every region
  relation that holds in that goal configuration among goal objects and their reference bodies
  (markers, scenery, each other).
* **Regions** (Packing, Cafe): for "object on/inside body S" the learned region of the pair
  ``(type(S), type(object))`` whose samples, placed on S, fall in the named region most often is
  the goal relation; refinement later draws the actual pose from that region.
* **World poses** (Dinner): the goal configuration puts each object at its target; the goal is
  the relations it has with the goal-location markers placed there (``loc_glass_1``...).

A structure or pose goal is met within its tolerance (1 cm and 0.1 rad by default), and the
demonstrations rarely put an object exactly where a test structure's slot is: every Keva plank
was released 1 mm above its support, so "flat on a flat plank" was learned 8.8 mm above the
plank's centre, and a test stack's slots, 7.8 mm apart, lie just outside it. So a pair that is
in none of its regions in the goal configuration also gets the region that puts the object
within half the goal's tolerance of its slot (relative to the reference at its own slot) for at
least ``share`` of the region's samples: half, so that the reference may be off by the other
half. Without it no relation would say where the stack's planks go; with the whole tolerance the
plank two above another would also be "flat on it" (6.8 mm from that), which no build can be.

Robot parts appear in goals only to say the robot has let go: every goal object must be in
the ``_0`` relation with every gripper (released and left, as at the end of every successful
demonstration); a geometric goal is met by objects at rest, not by objects still in hand. A
goal with nothing the vocabulary can express, or with an object no relation of it names, raises
:class:`GoalTranscriptionError`.
"""
from __future__ import annotations

import re

import numpy as np

from lamp_pddl.errors import LampError
from lamp_pddl.geometry import Pose
from lamp_pddl.learn.objects import ROBOT
from lamp_pddl.learn.relations import Atom, relation_name
from lamp_pddl.learn.relposes import column_rotations, features_to_pose
from lamp_pddl.learn.samples import demo_pair_features, nearest_static_mask
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.task import PoseGoal, RegionGoal, StructureGoal, Task


class GoalTranscriptionError(LampError):
    """The learned vocabulary cannot express (part of) the task's goal."""


def _region_atoms(view: TaskView, state: WorldState, links, goal_objects: set[str]) -> frozenset[Atom]:
    robot = {o.name for o in view.objects if o.role == ROBOT}
    out = set()
    for p, args in view.abstract(state, links):
        if p.startswith("free_") or p.endswith("_0") or set(args) & robot:
            continue
        if set(args) & goal_objects:
            out.add((p, args))
    return frozenset(out)


def natural_key(name: str) -> tuple:
    """Sort key comparing the digit runs of a name as numbers (``block2`` < ``block10``)."""
    return tuple((0, int(part), part) if part.isdigit() else (1, 0, part) for part in re.findall(r"\d+|\D+", name))


def goal_configuration(task: Task) -> tuple[WorldState, set[str]]:
    """The initial state with every goal object at its goal pose (structure and pose goals)."""
    goal = task.goal
    poses = dict(task.initial.poses)
    if isinstance(goal, StructureGoal):
        by_type: dict[str, list[str]] = {}
        for m in sorted(task.scene.movable, key=lambda m: natural_key(m.name)):
            by_type.setdefault(m.type, []).append(m.name)
        queues = {t: iter(names) for t, names in by_type.items()}  # each type's objects, in order
        used: set[str] = set()
        for t, world in goal.world_slots():
            name = next(queues.get(t, iter(())), None)
            if name is None:
                raise GoalTranscriptionError(f"the structure needs more objects of type {t!r} than the scene has")
            used.add(name)
            poses[name] = world
        return WorldState(poses, task.initial.joints, {g: None for g in task.initial.held}), used
    if isinstance(goal, PoseGoal):
        for name, pose in goal.targets:
            poses[name] = pose
        return WorldState(poses, task.initial.joints, {g: None for g in task.initial.held}), \
            {n for n, _ in goal.targets}
    raise TypeError(goal)


def goal_poses(task: Task) -> dict[str, Pose]:
    """Each goal object's pose in the goal configuration (structure and pose goals; a region
    goal names no pose): the refiner offers it as a placement (:mod:`lamp_pddl.solve.goalposes`)."""
    if not isinstance(task.goal, (StructureGoal, PoseGoal)):
        return {}
    state, used = goal_configuration(task)
    return {name: state.poses[name] for name in sorted(used, key=natural_key)}


def transcribe(view: TaskView, task: Task, links: dict[str, Pose], rng: np.random.Generator,
               n_samples: int = 200) -> frozenset[Atom]:
    atoms = _transcribe(view, task, links, rng, n_samples)
    goal_objects = {a for _, args in atoms for a in args if view.objects[view.index(a)].role != ROBOT
                    and a in task.initial.poses}
    released = set()
    for g in view.grippers:
        if g not in view.vocabulary.index:
            continue
        tg = view.objects[view.index(g)].type
        for o in sorted(goal_objects):
            types = (tg, view.objects[view.index(o)].type)
            if types in view.model.regions:
                released.add((relation_name(types, 0), (g, o)))
    return frozenset(atoms | released)


def _transcribe(view: TaskView, task: Task, links: dict[str, Pose], rng: np.random.Generator,
                n_samples: int) -> frozenset[Atom]:
    goal = task.goal
    if isinstance(goal, (StructureGoal, PoseGoal)):
        state, objs = goal_configuration(task)
        atoms = _region_atoms(view, state, links, objs) | _tolerated_atoms(view, state, links, objs, goal.tolerance,
                                                                           rng, n_samples)
        if not atoms:
            raise GoalTranscriptionError("no learned relation holds in the goal configuration")
        # an object no relation names could end anywhere: the plan would build the rest and
        # refinement would spend the time limit on a goal it cannot meet
        unsaid = sorted(objs - {a for _, args in atoms for a in args}, key=natural_key)
        if unsaid:
            raise GoalTranscriptionError(f"no relation of the model holds for {', '.join(unsaid)} in the goal "
                                         "configuration (the model cannot say where they go)")
        return atoms
    if isinstance(goal, RegionGoal):
        return _transcribe_regions(view, task, goal, rng, n_samples)
    raise GoalTranscriptionError(f"unsupported goal kind {type(goal).__name__}")


def _rotation_frames(x: np.ndarray) -> np.ndarray:
    """``(n, 3, 3)`` rotations of ``(n, 6)`` rotation features (two matrix columns), or ``(n, 3)``
    unit axes of ``(n, 3)`` ones (a body with continuous symmetry)."""
    if x.shape[1] == 3:
        return x / np.linalg.norm(x, axis=1, keepdims=True)
    return column_rotations(x)


def _rotation_angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(len(a), len(b))`` angles between the rotations of :func:`_rotation_frames` ``a`` and ``b``."""
    if a.ndim == 2:
        return np.arccos(np.clip(a @ b.T, -1.0, 1.0))
    return np.arccos(np.clip((np.einsum("aij,bij->ab", a, b) - 1.0) / 2.0, -1.0, 1.0))


def _tolerated_atoms(view: TaskView, state: WorldState, links, goal_objects: set[str], tolerance,
                     rng: np.random.Generator, n_samples: int, share: float = 0.5) -> frozenset[Atom]:
    """Relations of the pairs in no region in the goal configuration whose samples put the
    object within half of ``tolerance`` of its goal pose for at least ``share`` of them (module
    doc); the region with the largest such share, the first of equals."""
    voc = view.vocabulary
    poses, held = view.poses(state, links)
    goal_idx = {voc.index[o] for o in goal_objects if o in voc.index}
    out = set()
    for pv, lab in zip(voc.pairs, voc.labels(poses[None], held[None])):
        if pv.table.has_channel or any(voc.objects[i].role == ROBOT for i in pv.table.pairs[0]):
            continue
        near = nearest_static_mask(voc.objects, pv.table, poses[None])[0]
        cols = [c for c, (i, j) in enumerate(pv.table.pairs) if lab[0, c] == 0 and near[c] and {i, j} & goal_idx]
        if not cols:
            continue
        f = demo_pair_features(voc.objects, pv.table, poses[None], held[None])[0][0][cols]
        f_rot = _rotation_frames(f[:, 3:])
        within = np.empty((len(cols), len(pv.regions)))  # per pair, per region: share of its samples
        for k, region in enumerate(pv.regions):
            x = region.sample(n_samples, rng)
            close = np.linalg.norm(f[:, None, :3] - x[None, :, :3], axis=2) <= tolerance.position / 2
            close &= _rotation_angles(f_rot, _rotation_frames(x[:, 3:])) <= tolerance.angle / 2
            within[:, k] = close.mean(axis=1)
        best = np.argmax(within, axis=1)  # the first of equals
        for c, k, w in zip(cols, best, within[np.arange(len(cols)), best]):
            if w >= share:
                i, j = pv.table.pairs[c]
                out.add((relation_name(pv.table.types, int(k) + 1), (voc.objects[i].name, voc.objects[j].name)))
    return frozenset(out)


def _transcribe_regions(view: TaskView, task: Task, goal: RegionGoal, rng, n_samples: int) -> frozenset[Atom]:
    inside = {o: (p, np.array(s)) for o, p, s in goal.inside}
    atoms = set()
    targets = list(goal.on) + [(o, None) for o in inside if o not in dict(goal.on)]
    for obj, support in targets:
        if support is None:
            raise GoalTranscriptionError(f"{obj}: an 'inside' goal needs a supporting body ('on') to relate to")
        ta, tb = task.scene.body(support).type, task.scene.body(obj).type
        regions = view.model.regions.get((ta, tb), ())
        spec = view.objects[view.index(obj)]
        support_pose = task.scene.fixed_pose(support) if support in {f.name for f in task.scene.fixed} \
            else task.initial.poses[support]
        best, best_score = 0, 0.0
        for k, region in enumerate(regions, start=1):
            if region.channel != -1:
                continue
            pos, quat = features_to_pose(spec, region.sample(n_samples, rng), rng)
            world = np.array([(support_pose @ Pose.normalized(p, q)).position for p, q in zip(pos, quat)])
            ok = np.ones(len(world), dtype=bool)
            if obj in inside:
                centre, size = inside[obj]
                local = np.array([centre.inverse().transform_points(w[None])[0] for w in world])
                ok &= np.all(np.abs(local) <= size / 2, axis=1)
            score = float(ok.mean())
            if score > best_score:
                best, best_score = k, score
        if not best:
            raise GoalTranscriptionError(f"no learned {ta}-{tb} region puts {obj} where the goal asks "
                                         f"(on {support}{', inside the goal region' if obj in inside else ''})")
        atoms.add((relation_name((ta, tb), best), (support, obj)))
    return frozenset(atoms)
