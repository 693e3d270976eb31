"""Keva: build structures of identical wooden planks (0.117 x 0.023 x 0.0078 m) on a table.

Training (free-flying gripper): three planks; one is moved from a supply area onto a small
structure of 0-2 planks already standing at a random table pose -- a piece of a pi (planks on
end or on their long edge with one across them), a flat stack, a crossed stack, a
side-by-side pair, a corner or roof joint of a flat house, a plank bridging two others, or a
plank on end on a flat one. Test tasks (Panda arm): pi towers, stacked pis, flat towers,
three towers, a flat house, a stonehenge and more, of 3 to 30 planks, all from the supply grid.

Every scene also has one goal-location marker ``goal1`` (type ``goal``, see
:func:`lamp_pddl.domains.base.goal_marker`) at the world pose of the structure's first slot
(``anchor @ slots[0]``: in training the first pre-placed plank, or the moved plank's target
when there is none). It never moves; it shows a learner where the structure stands, and a
planner where to anchor a test structure.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene, WorldState
from lamp_pddl.shapes import Box
from lamp_pddl.task import StructureGoal, Task, physical_objects, pose_error

from lamp_pddl.domains.base import GOAL_TYPE, ScriptedDemo, goal_marker
from lamp_pddl.domains.keva import structures as st
from lamp_pddl.domains.keva.motion import (PLACE_GAP, Segment, pick_segments, place_segments, raised, tool_frame,
                                           variants)
from lamp_pddl.domains.keva.structures import L, T, W, frame

TABLE_CENTRE, TABLE_SIZE = (0.55, 0.0), 0.9
N_TRAIN = 3
TRAIN_SUPPLY = ((0.36, -0.32), (0.55, -0.32), (0.74, -0.32))
"""Supply spots of the training planks (jittered per demo)."""
STAGING = (0.55, -0.15)
"""Where a plank is stood on end to be grasped again by its edge (for targets on edge)."""
TRAIN_ANCHOR_BOX = ((0.35, 0.75), (0.12, 0.32))
CLEAR_Z = 0.30
"""Carry height of the tool point in training (planks hang below it, clear of any structure)."""
GRASP_DEPTH = (0.0165, 0.018)
"""Range of the tool point's height above the grasped face. The fingers reach 1.5 cm past the
tool point, so the grasp is this high for them to stay clear of the table and of neighbours."""
UPRIGHT_OFFSET = 0.03
"""A plank going on end (or on edge) is held this far towards its upper end: the palm then
clears the table."""

TEST_ANCHOR = frame(0.45, 0.2, yaw=np.pi / 2)
SUPPLY_COLUMNS = (0.33, 0.46, 0.59)
SUPPLY_ROWS = tuple(-0.06 - 0.04 * k for k in range(10))
"""The test supply grid: 30 planks along x, 4 cm apart across, all within 0.75 m of the Panda."""

FREE_GRIPPER_HOME = (0.55, 0.1, 0.5, 0.0, 0.0, np.pi)
PANDA_HOME = (0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398)


def plank_specs(n: int) -> tuple[ObjectSpec, ...]:
    return tuple(ObjectSpec(f"plank{i}", "plank", Box((L, W, T))) for i in range(1, n + 1))


GOAL_MARKER = "goal1"
"""The marker at the structure's first slot."""


def _scene(n: int, robot: str) -> Scene:
    table = FixedObject(ObjectSpec("table", "table", Box((TABLE_SIZE, TABLE_SIZE, 0.05))),
                        Pose((*TABLE_CENTRE, -0.025)))
    return Scene("keva", ("table", "plank", GOAL_TYPE), (table,), plank_specs(n) + (goal_marker(GOAL_MARKER),),
                 RobotSpec(robot))


def plank_names(scene: Scene) -> list[str]:
    return [m.name for m in physical_objects(scene)]


# ---------------------------------------------------------------------------- training pieces
def _pieces() -> dict[str, Callable[[np.random.Generator], tuple[list[Pose], Pose]]]:
    """Training structures: (pre-placed slots, moved slot), in the anchor frame."""
    f = Pose()
    house = st.house_2d(f)  # floor, left wall, right wall, ceiling, left roof, right roof
    ceiling = house[3]

    base = st.flat(0.0, 0.0, 0.0)

    def rel(p: Pose, ref: Pose) -> Pose:  # p re-anchored so that ref becomes ``base``
        return base @ ref.relative(p)

    def leg_on_flat(rng, n_pre):
        side = float(rng.choice([-1.0, 1.0]))
        legs = [st.on_end(s * st.LEG_X, 0.0, T, 0.0 if s > 0 else np.pi) for s in (side, -side)]
        return [st.flat(0.0, 0.0, 0.0)] + legs[:n_pre], legs[n_pre]

    def bridge(rng):
        gap = float(rng.uniform(0.028, 0.042))
        return st.flat_layer(f, gap), st.flat(0.0, 0.0, T, np.pi / 2)

    return {
        "flat_on_table": lambda rng: ([], st.flat(0.0, 0.0, 0.0)),
        "end_on_table": lambda rng: ([], st.on_end(0.0, 0.0, 0.0)),
        "edge_on_table": lambda rng: ([], st.on_edge(0.0, 0.0, 0.0)),
        "pi_second_leg": lambda rng: (st.pi(f)[:1], st.pi(f)[1]),
        "pi_cross": lambda rng: (st.pi(f)[:2], st.pi(f)[2]),
        "edge_pi_second_leg": lambda rng: (st.pi(f, "edge")[:1], st.pi(f, "edge")[1]),
        "edge_pi_cross": lambda rng: (st.pi(f, "edge")[:2], st.pi(f, "edge")[2]),
        "flat_on_flat": lambda rng: (st.flat_stack(f, 2)[:1], st.flat_stack(f, 2)[1]),
        "cross_on_flat": lambda rng: (st.flat_stack(f, 2, np.pi / 2)[:1], st.flat_stack(f, 2, np.pi / 2)[1]),
        "side_by_side": lambda rng: (st.row(f, 2)[:1], st.row(f, 2)[1]),
        "corner": lambda rng: ([base], rel(house[2], house[0])),
        "roof": lambda rng: ([base, rel(house[4], ceiling)], rel(house[5], ceiling)),
        "bridge": bridge,
        "leg_on_flat": lambda rng: leg_on_flat(rng, 0),
        "second_leg_on_flat": lambda rng: leg_on_flat(rng, 1),
    }


PIECES = _pieces()


def _flat_in(xy, yaw: float) -> Pose:
    return Pose((float(xy[0]), float(xy[1]), T / 2), frame(yaw=yaw).quaternion)


class KevaDomain:
    name = "keva"
    training_robot = "free_gripper"
    test_robot = "panda"
    description = __doc__.splitlines()[0]

    def training_scene(self) -> Scene:
        return _scene(N_TRAIN, self.training_robot)

    def training_task(self, rng: np.random.Generator) -> Task:
        scene = self.training_scene()
        kind = str(rng.choice(sorted(PIECES)))
        pre, moved = PIECES[kind](rng)
        (x0, x1), (y0, y1) = TRAIN_ANCHOR_BOX
        anchor = frame(rng.uniform(x0, x1), rng.uniform(y0, y1), yaw=rng.uniform(-np.pi, np.pi))
        names = [str(n) for n in rng.permutation(plank_names(scene))]
        poses = {n: anchor @ p for n, p in zip(names, pre)}
        poses[GOAL_MARKER] = anchor @ (pre + [moved])[0]
        spots = list(rng.permutation(len(TRAIN_SUPPLY)))
        for n in names[len(pre):]:
            xy = np.array(TRAIN_SUPPLY[spots.pop()]) + rng.uniform(-0.015, 0.015, 2)
            poses[n] = _flat_in(xy, rng.uniform(-0.3, 0.3) + np.pi * rng.integers(0, 2))
        goal = StructureGoal(anchor, tuple(("plank", p) for p in pre + [moved]))
        return Task("train", self.name, scene, WorldState(poses, FREE_GRIPPER_HOME, {"gripper": None}), goal,
                    f"{kind}: add one plank to a structure of {len(pre)}")

    # ------------------------------------------------------------------------ demonstrator
    def demonstrate(self, demo: ScriptedDemo, task: Task) -> list[Callable[[], None]]:
        goal = task.goal
        planks = physical_objects(task.scene)
        spec = planks[0]
        poses = {m.name: task.initial.poses[m.name] for m in planks}  # markers are not planks to move

        def at(p: Pose, s: Pose) -> bool:
            return max(np.array(pose_error(spec, p, s)) / (0.005, 0.05)) <= 1

        slot = next(s for _, s in goal.world_slots() if not any(at(p, s) for p in poses.values()))
        free = sorted(n for n, p in poses.items() if not any(at(p, s) for _, s in goal.world_slots()))
        obj = str(demo.rng.choice(free))
        outward = np.array(slot.position[:2]) - np.array(goal.anchor.position[:2])
        return plank_segments(demo, obj, poses[obj], slot, outward, CLEAR_Z, STAGING)

    # ------------------------------------------------------------------------ test tasks
    def test_tasks(self) -> dict[str, Callable[[], Task]]:
        return {name: (lambda name=name: self.test_task(name)) for name in st.TEST_STRUCTURES}

    def test_task(self, name: str) -> Task:
        build, what = st.TEST_STRUCTURES[name]
        slots = build(Pose())
        n = len(slots)
        grid = [(x, y) for y in SUPPLY_ROWS for x in SUPPLY_COLUMNS]
        if n > len(grid):
            raise ValueError(f"{name} needs {n} planks; the supply grid holds {len(grid)}")
        scene = _scene(n, self.test_robot)
        poses = {m: _flat_in(xy, 0.0) for m, xy in zip(plank_names(scene), grid)}
        poses[GOAL_MARKER] = TEST_ANCHOR @ slots[0]
        goal = StructureGoal(TEST_ANCHOR, tuple(("plank", p) for p in slots))
        return Task(name, self.name, scene, WorldState(poses, PANDA_HOME, {"gripper": None}), goal,
                    f"build {what} ({n} planks)")


# ---------------------------------------------------------------------------- grasps
def face_grasp(u: float, theta: float, depth: float) -> Pose:
    """Tool over the plank's wide face (local +z side), ``u`` along its length, fingers closing
    along the width turned by ``theta`` about the approach axis."""
    return tool_frame((u, 0.0, T / 2 + depth), (0.0, 0.0, -1.0), (np.sin(theta), np.cos(theta), 0.0))


def edge_grasp(u: float, theta: float, depth: float) -> Pose:
    """Tool over the plank's long edge (local +y side), fingers closing across its thickness
    turned by ``theta``."""
    return tool_frame((u, W / 2 + depth, 0.0), (0.0, -1.0, 0.0), (np.sin(theta), 0.0, np.cos(theta)))


def top_grasp(theta: float, depth: float) -> Pose:
    """Tool over the plank's end (local +x side), fingers closing across its width turned by
    ``theta``: a top-down grasp of a plank standing on end."""
    return tool_frame((L / 2 + depth, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, np.cos(theta), np.sin(theta)))


def _upright_theta(rng: np.random.Generator) -> float:
    """Finger axis of a side grasp: 20-30 degrees off horizontal (the free gripper's Euler
    angles are singular with the tool x axis vertical), either way round."""
    return float(rng.choice([-1.0, 1.0]) * rng.uniform(0.35, 0.52) + np.pi * rng.integers(0, 2))


def _vertical(rotation: np.ndarray, axis: int) -> bool:
    return rotation[2, axis] > 0.5


def plank_segments(demo: ScriptedDemo, obj: str, start: Pose, target: Pose, outward: np.ndarray,
                   clear_z: float, staging: tuple[float, float], active=None) -> list[Segment]:
    """Segments moving plank ``obj`` from lying flat at ``start`` to the slot ``target``.

    Flat: one top-down face grasp. On end: either the face grasp turned into a side grasp, the
    arm outside the structure (``outward``), or -- half the time, and the way a robot reaches
    into a crowded structure -- stood on end at ``staging`` and grasped again from the top.
    On edge: stood on end at ``staging``, then grasped again over its edge.
    """
    rng = demo.rng
    depth = lambda: float(rng.uniform(*GRASP_DEPTH))  # noqa: E731
    R = target.rotation()
    up_end, up_edge = abs(R[2, 0]) > 0.5, abs(R[2, 1]) > 0.5
    if not (up_end or up_edge):  # flat
        flip = float(rng.normal(0, 0.05) + np.pi * rng.integers(0, 2))  # fingers across the width, either way
        grasp = face_grasp(float(rng.uniform(-0.01, 0.01)), flip, depth())
        return (pick_segments(demo, obj, start @ grasp, clear_z, active)
                + place_segments(demo, grasp, variants(target, lambda r: _vertical(r, 2)), clear_z, active))
    face = face_grasp(UPRIGHT_OFFSET + float(rng.uniform(-0.005, 0.005)), _upright_theta(rng), depth())
    segments = pick_segments(demo, obj, start @ face, clear_z, active)
    if up_end and rng.random() < 0.5:
        side = outward / np.linalg.norm(outward) if np.linalg.norm(outward) > 1e-3 else None
        keep = (lambda r: _vertical(r, 0) and (side is None or np.dot(r[:2, 2], side) > 0))
        return segments + place_segments(demo, face, variants(target, keep), clear_z, active)
    stand = st.on_end(float(staging[0]), float(staging[1]), 0.0, float(rng.uniform(-np.pi, np.pi)))
    segments += place_segments(demo, face, [stand], clear_z, active)
    if up_end:
        again, keep = top_grasp(float(rng.normal(0, 0.05) + np.pi * rng.integers(0, 2)), depth()), 0
    else:
        again, keep = edge_grasp(UPRIGHT_OFFSET + float(rng.uniform(-0.005, 0.005)), _upright_theta(rng), depth()), 1
    return (segments + pick_segments(demo, obj, raised(stand, PLACE_GAP) @ again, clear_z, active)
            + place_segments(demo, again, variants(target, lambda r: _vertical(r, keep)), clear_z, active))


DOMAIN = KevaDomain()
