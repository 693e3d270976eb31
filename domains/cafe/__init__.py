"""Cafe: a mobile manipulator (Tiago) moves cans between five tables and a counter.

Sizes follow the paper: cans r 0.045 m, h 0.2 m; tables 0.9 x 0.9 m with their tops at 0.63 m;
a counter (1.5 x 0.6 m, top at 1.15 m). The room has two rows of three surfaces with a 1.8 m
aisle between them and 1.0-1.3 m gaps between neighbours, so Tiago can reach every side of every
surface (it stands in front of the edge nearest the can).
Surfaces are solid blocks down to the floor (the base cannot drive under them).

Training (Tiago): the one can of the training scene stands at a random spot on a random
surface; the robot, tucked, stands at a random pose in the aisle. The demo drives to the source
surface, side-grasps the can, lifts it and pulls it in over the base, drives to a random spot on
another surface, puts it down (1 mm above the top), retreats, tucks and drives back into the aisle (see
:mod:`lamp_pddl.domains.cafe.tiago`). Goal: the can rests on the target surface.

Test tasks (Tiago): 2 to 24 cans on 2 to 6 surfaces, every can to another surface, cans at
least 0.18 m apart (centres) on slots around each surface's border so the hand can reach in
between them; the paper's 8 cans on 4 surfaces, then 16, 18 and 20 cans on 6.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene, WorldState
from lamp_pddl.shapes import Box, Cylinder
from lamp_pddl.task import RegionGoal, Task

from lamp_pddl.domains.base import ScriptedDemo
from lamp_pddl.domains.cafe.tiago import Grasp, pick_and_place, spot_on, surface_top

CAN_R, CAN_H = 0.045, 0.2
TABLE_SIZE, TABLE_TOP = 0.9, 0.63
COUNTER_SIZE, COUNTER_TOP = (1.5, 0.6), 1.15
TABLES = {"table1": (-2.2, 1.35), "table2": (0.0, 1.35), "table3": (2.2, 1.35),
          "table4": (-2.2, -1.35), "table5": (0.0, -1.35)}
COUNTER_CENTRE = (2.2, -1.5)
SURFACES = ("counter", *TABLES)
SLOT_PITCH, SLOT_JITTER = 0.21, 0.015
"""Test layouts: cans on a grid of this pitch (m), each moved by up to the jitter."""
SPOT_MARGIN = CAN_R + 0.03
"""Training spots keep the can this far (m, centre) inside the surface's edges."""
START_REGION = ((-2.6, -0.4), (2.6, 0.4))
"""Training start: the base anywhere in the central aisle, facing anywhere, arm tucked."""
TEST_START = (-1.1, 0.0, 0.0)
TIAGO_HOME = (0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0)
"""Torso + arm of the backend's Tiago home (tucked)."""


def _surfaces() -> tuple[FixedObject, ...]:
    out = [FixedObject(ObjectSpec("counter", "counter", Box((*COUNTER_SIZE, COUNTER_TOP))),
                       Pose((*COUNTER_CENTRE, COUNTER_TOP / 2)))]
    for name, xy in TABLES.items():
        out.append(FixedObject(ObjectSpec(name, "table", Box((TABLE_SIZE, TABLE_SIZE, TABLE_TOP))),
                               Pose((*xy, TABLE_TOP / 2))))
    return tuple(out)


def _scene(n_cans: int) -> Scene:
    cans = tuple(ObjectSpec(f"can{i}", "can", Cylinder(CAN_R, CAN_H), "z") for i in range(1, n_cans + 1))
    return Scene("cafe", ("table", "counter", "can"), _surfaces(), cans, RobotSpec("tiago"))


def _surface(scene: Scene, name: str) -> FixedObject:
    return next(f for f in scene.fixed if f.name == name)


def can_pose(surface: FixedObject, xy) -> Pose:
    return Pose((float(xy[0]), float(xy[1]), surface_top(surface) + CAN_H / 2))


def border_slots(surface: FixedObject) -> list[np.ndarray]:
    """Can positions around a surface's border (no slot has slots on all four sides)."""
    sx, sy = surface.spec.shape.size[:2]
    c = np.array(surface.pose.position[:2])
    axes = []
    for size in (sx, sy):
        n = int((size - 2 * (CAN_R + 0.03 + SLOT_JITTER)) // SLOT_PITCH) + 1
        axes.append((np.arange(n) - (n - 1) / 2) * SLOT_PITCH)
    out = []
    for i, ox in enumerate(axes[0]):
        for j, oy in enumerate(axes[1]):
            if i in (0, len(axes[0]) - 1) or j in (0, len(axes[1]) - 1):
                out.append(c + np.array([ox, oy]))
    return out


class CafeDomain:
    name = "cafe"
    training_robot = "tiago"
    test_robot = "tiago"
    description = __doc__.splitlines()[0]

    def training_scene(self) -> Scene:
        return _scene(1)

    def training_task(self, rng: np.random.Generator) -> Task:
        scene = self.training_scene()
        source, target = rng.choice(len(SURFACES), 2, replace=False)
        src = _surface(scene, SURFACES[source])
        lo, hi = START_REGION
        base = (*rng.uniform(lo, hi), float(rng.uniform(-np.pi, np.pi)))
        init = WorldState({"can1": can_pose(src, spot_on(src, rng, SPOT_MARGIN))}, (*base, *TIAGO_HOME),
                          {"gripper": None})
        goal = RegionGoal(on=(("can1", SURFACES[target]),))
        return Task("train", self.name, scene, init, goal,
                    f"move the can from {SURFACES[source]} to {SURFACES[target]}")

    def demonstrate(self, demo: ScriptedDemo, task: Task) -> list[Callable[[], None]]:
        scene = task.scene
        (can, target), = task.goal.on
        src = _supporting_surface(scene, task.initial.poses[can])
        dst = _surface(scene, target)
        xy = spot_on(dst, demo.rng, SPOT_MARGIN)
        return pick_and_place(demo, can, src, dst, xy, Grasp.for_cylinder(scene.body(can).shape, "side"),
                              park=START_REGION)

    # ------------------------------------------------------------------ test tasks
    LAYOUTS = ((2, 2, 0), (3, 2, 0), (4, 3, 0), (5, 3, 0), (6, 4, 0), (8, 4, 0), (8, 4, 1), (8, 4, 2),
               (10, 5, 0), (12, 6, 0), (16, 6, 0), (18, 6, 0), (20, 6, 0), (24, 6, 0))
    """(cans, surfaces, layout seed) of each test task."""

    def test_tasks(self) -> dict[str, Callable[[], Task]]:
        return {f"cafe{n}_s{k}_l{s}": (lambda n=n, k=k, s=s: self.test_task(n, k, s)) for n, k, s in self.LAYOUTS}

    def _layout(self, n_cans: int, n_surfaces: int, seed: int):
        """(surfaces used, initial positions, goal surfaces, goal positions) of a test task."""
        if not 2 <= n_surfaces <= len(SURFACES):
            raise ValueError(f"use 2 to {len(SURFACES)} surfaces, not {n_surfaces}")
        scene = _scene(0)
        rng = np.random.default_rng([n_cans, n_surfaces, seed])
        used = [SURFACES[i] for i in sorted(rng.choice(len(SURFACES), n_surfaces, replace=False))]
        slots = {s: border_slots(_surface(scene, s)) for s in used}
        start = [used[i % n_surfaces] for i in range(n_cans)]
        for _ in range(1000):  # every can to another used surface, with room there
            goal = [rng.choice([s for s in used if s != a]) for a in start]
            if all(goal.count(s) <= len(slots[s]) and start.count(s) <= len(slots[s]) for s in used):
                break
        else:
            raise ValueError("no goal assignment fits")

        def positions(where):
            out = []
            free = {s: list(rng.permutation(len(slots[s]))) for s in used}
            for s in where:
                xy = slots[s][free[s].pop()] + rng.uniform(-SLOT_JITTER, SLOT_JITTER, 2)
                out.append(can_pose(_surface(scene, s), xy))
            return out

        return used, positions(start), [str(g) for g in goal], positions(goal)

    def test_task(self, n_cans: int, n_surfaces: int, seed: int = 0) -> Task:
        used, init_poses, goal, _ = self._layout(n_cans, n_surfaces, seed)
        scene = _scene(n_cans)
        names = scene.movable_names()
        init = WorldState(dict(zip(names, init_poses)), (*TEST_START, *TIAGO_HOME), {"gripper": None})
        return Task(f"cafe{n_cans}_s{n_surfaces}_l{seed}", self.name, scene, init,
                    RegionGoal(on=tuple(zip(names, goal))),
                    f"move {n_cans} cans between {', '.join(used)}: each onto another surface")

    def goal_state(self, n_cans: int, n_surfaces: int, seed: int = 0) -> WorldState:
        """A state meeting test task (n_cans, n_surfaces, seed)'s goal (for checking the task)."""
        task = self.test_task(n_cans, n_surfaces, seed)
        _, _, _, poses = self._layout(n_cans, n_surfaces, seed)
        return WorldState(dict(zip(task.scene.movable_names(), poses)), task.initial.joints, {"gripper": None})


def _supporting_surface(scene: Scene, pose: Pose) -> FixedObject:
    """The surface under a can standing at ``pose``."""
    x, y, _ = pose.position
    for f in scene.fixed:
        half = np.array(f.spec.shape.size[:2]) / 2
        if np.all(np.abs(np.array([x, y]) - np.array(f.pose.position[:2])) <= half):
            return f
    raise ValueError(f"nothing under {pose.position}")


DOMAIN = CafeDomain()
