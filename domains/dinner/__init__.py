"""Dinner Table: Tiago sets a dining table with bowls and glasses taken from a side table.

Sizes follow the paper: bowls r 0.085 m, h 0.07 m; glasses r 0.035 m, h 0.25 m; two tables.
The side table (0.6 x 1.8 m, top at 0.63 m) holds the tableware in one row along its front
edge, bowls and glasses alternating 0.22 m apart; the dining table (1.6 x 0.9 m, top at 0.72 m)
has four place settings, two on each long side, each a bowl spot 0.2 m in from the edge and a
glass spot beside it (on the side away from which the hand reaches for it). Tables are solid
blocks down to the floor.

Training (Tiago): the training scene has one bowl and one glass, both on the side table's front
strip at random spots at least 0.25 m apart; each demo moves ONE of them (chosen at random) to
a random place setting of its kind: a bowl is grasped by its rim from above, a glass from the
side (see :mod:`lamp_pddl.domains.cafe.tiago`). Goal: that object at its target pose (a
``PoseGoal``, "AtGoal" style).

Test tasks (Tiago): 1 to 8 objects (up to 4 bowls and 4 glasses) on side-table slots, each to a
distinct place setting.

Every object ``o`` has a goal-location marker ``goal_<o>`` (type ``goal``, see
:func:`lamp_pddl.domains.base.goal_marker`): in training the moved object's marker sits at its
target pose and the other object's at its start pose (its goal is to stay); in a test task
each marker sits at its object's target. Markers never move and nothing collides with them.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene, WorldState
from lamp_pddl.shapes import Box, Cylinder
from lamp_pddl.task import PoseGoal, Task

from lamp_pddl.domains.base import GOAL_TYPE, ScriptedDemo, goal_marker
from lamp_pddl.domains.cafe.tiago import Grasp, pick_and_place, surface_top

BOWL = Cylinder(0.085, 0.07)
GLASS = Cylinder(0.035, 0.25)
SIDE_CENTRE, SIDE_SIZE, SIDE_TOP = (-1.6, 0.0), (0.6, 1.8), 0.63
DINING_CENTRE, DINING_SIZE, DINING_TOP = (1.2, 0.0), (1.6, 0.9), 0.72
SLOT_DEPTH, SLOT_PITCH = 0.15, 0.22
"""Side-table slots: this far (m) in from its front edge (facing +x), this far apart."""
FRONT_STRIP = (0.12, 0.26)
"""Training spots: depth range (m) in from the side table's front edge."""
MIN_APART = 0.25
GRASPS = {"bowl": "rim", "glass": "side"}
START_REGION = ((-0.85, -1.0), (-0.25, 1.0))
"""Training start: the base between the tables, facing anywhere, arm tucked."""
TEST_START = (-0.5, 0.0, 0.0)
TIAGO_HOME = (0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0)
"""Torso + arm of the backend's Tiago home (tucked)."""


def _tables() -> tuple[FixedObject, FixedObject]:
    side = FixedObject(ObjectSpec("side_table", "table", Box((*SIDE_SIZE, SIDE_TOP))),
                       Pose((*SIDE_CENTRE, SIDE_TOP / 2)))
    dining = FixedObject(ObjectSpec("dining_table", "table", Box((*DINING_SIZE, DINING_TOP))),
                         Pose((*DINING_CENTRE, DINING_TOP / 2)))
    return side, dining


def marker_of(obj: str) -> str:
    """The name of ``obj``'s goal-location marker."""
    return f"goal_{obj}"


def _scene(n_bowls: int, n_glasses: int) -> Scene:
    movable = [ObjectSpec(f"bowl{i}", "bowl", BOWL, "z") for i in range(1, n_bowls + 1)]
    movable += [ObjectSpec(f"glass{i}", "glass", GLASS, "z") for i in range(1, n_glasses + 1)]
    movable += [goal_marker(marker_of(m.name)) for m in list(movable)]
    return Scene("dinner", ("table", "bowl", "glass", GOAL_TYPE), _tables(), tuple(movable), RobotSpec("tiago"))


def _on(table: FixedObject, xy, shape: Cylinder) -> Pose:
    return Pose((float(xy[0]), float(xy[1]), surface_top(table) + shape.height / 2))


def settings() -> dict[str, list[np.ndarray]]:
    """Target (x, y) per kind: four place settings, two on each long side of the dining table."""
    cx, cy = DINING_CENTRE
    half_y = DINING_SIZE[1] / 2
    out: dict[str, list[np.ndarray]] = {"bowl": [], "glass": []}
    for s in (-1.0, 1.0):
        for dx in (-0.4, 0.4):
            out["bowl"].append(np.array([cx + dx, cy + s * (half_y - 0.2)]))
            # the hand reaches for a glass from its right (seen from the diner): keep the bowl on its left
            out["glass"].append(np.array([cx + dx - 0.2 * s, cy + s * (half_y - 0.12)]))
    return out


def side_slots() -> dict[str, list[np.ndarray]]:
    """Start (x, y) per kind: one row along the side table's front edge, alternating kinds."""
    x = SIDE_CENTRE[0] + SIDE_SIZE[0] / 2 - SLOT_DEPTH
    ys = (np.arange(8) - 3.5) * SLOT_PITCH + SIDE_CENTRE[1]
    return {"bowl": [np.array([x, y]) for y in ys[0::2]], "glass": [np.array([x, y]) for y in ys[1::2]]}


def _kind(name: str) -> str:
    return "bowl" if name.startswith("bowl") else "glass"


class DinnerDomain:
    name = "dinner"
    training_robot = "tiago"
    test_robot = "tiago"
    description = __doc__.splitlines()[0]

    def training_scene(self) -> Scene:
        return _scene(1, 1)

    def training_task(self, rng: np.random.Generator) -> Task:
        scene = self.training_scene()
        side, _ = _tables()
        front = SIDE_CENTRE[0] + SIDE_SIZE[0] / 2
        half = SIDE_SIZE[1] / 2 - BOWL.radius - 0.02
        while True:
            ys = rng.uniform(SIDE_CENTRE[1] - half, SIDE_CENTRE[1] + half, 2)
            if abs(ys[0] - ys[1]) >= MIN_APART:
                break
        xs = front - rng.uniform(*FRONT_STRIP, 2)
        poses = {"bowl1": _on(side, (xs[0], ys[0]), BOWL), "glass1": _on(side, (xs[1], ys[1]), GLASS)}
        lo, hi = START_REGION
        base = (*rng.uniform(lo, hi), float(rng.uniform(-np.pi, np.pi)))
        obj = str(rng.choice(["bowl1", "glass1"]))
        k = int(rng.integers(4))
        _, dining = _tables()
        target = _on(dining, settings()[_kind(obj)][k], BOWL if obj == "bowl1" else GLASS)
        markers = {marker_of(o): (target if o == obj else p) for o, p in poses.items()}
        init = WorldState({**poses, **markers}, (*base, *TIAGO_HOME), {"gripper": None})
        return Task("train", self.name, scene, init, PoseGoal(((obj, target),)),
                    f"put the {_kind(obj)} at place setting {k + 1}")

    def demonstrate(self, demo: ScriptedDemo, task: Task) -> list[Callable[[], None]]:
        (obj, target), = task.goal.targets
        side, dining = (next(f for f in task.scene.fixed if f.name == n) for n in ("side_table", "dining_table"))
        grasp = Grasp.for_cylinder(task.scene.body(obj).shape, GRASPS[_kind(obj)])
        return pick_and_place(demo, obj, side, dining, np.array(target.position[:2]), grasp, park=START_REGION)

    # ------------------------------------------------------------------ test tasks
    LAYOUTS = ((1, 0, 0), (0, 1, 0), (1, 1, 0), (2, 1, 0), (1, 2, 0), (2, 2, 0), (2, 2, 1), (3, 2, 0),
               (2, 3, 0), (3, 3, 0), (4, 3, 0), (3, 4, 0), (4, 4, 0), (4, 4, 1))
    """(bowls, glasses, layout seed) of each test task."""

    def test_tasks(self) -> dict[str, Callable[[], Task]]:
        return {f"dinner_b{nb}g{ng}_l{s}": (lambda nb=nb, ng=ng, s=s: self.test_task(nb, ng, s))
                for nb, ng, s in self.LAYOUTS}

    def test_task(self, n_bowls: int, n_glasses: int, seed: int = 0) -> Task:
        if not (0 <= n_bowls <= 4 and 0 <= n_glasses <= 4 and n_bowls + n_glasses >= 1):
            raise ValueError(f"the table sets 0-4 bowls and 0-4 glasses (at least one object), "
                             f"not {n_bowls} and {n_glasses}")
        scene = _scene(n_bowls, n_glasses)
        side, dining = _tables()
        rng = np.random.default_rng([n_bowls, n_glasses, seed])
        slots, targets = side_slots(), settings()
        poses, goal = {}, []
        for kind, n in (("bowl", n_bowls), ("glass", n_glasses)):
            shape = BOWL if kind == "bowl" else GLASS
            start = rng.permutation(4)[:n]
            where = rng.permutation(4)[:n]
            for i in range(n):
                poses[f"{kind}{i + 1}"] = _on(side, slots[kind][start[i]], shape)
                goal.append((f"{kind}{i + 1}", _on(dining, targets[kind][where[i]], shape)))
        poses.update({marker_of(o): p for o, p in goal})
        init = WorldState(poses, (*TEST_START, *TIAGO_HOME), {"gripper": None})
        return Task(f"dinner_b{n_bowls}g{n_glasses}_l{seed}", self.name, scene, init, PoseGoal(tuple(goal)),
                    f"set the dining table with {n_bowls} bowls and {n_glasses} glasses")

    def goal_state(self, task: Task) -> WorldState:
        """The initial state with every object of the goal at its target (for checking a task)."""
        return WorldState({**task.initial.poses, **dict(task.goal.targets)}, task.initial.joints, {"gripper": None})


DOMAIN = DinnerDomain()
