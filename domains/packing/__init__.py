"""Box Packing: cans on a table go into an open box that holds at most four.

Sizes follow the paper: cans r 0.0325 m, h 0.15 m; the box's cavity is 0.15 x 0.15 m with
0.1 m walls. Training (free-flying gripper): one can, placed at a random spot on the table,
is picked from the top and put into the box at a random spot of its cavity. Test tasks
(Panda arm): 1-4 cans from assorted table layouts into the box.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene, WorldState
from lamp_pddl.shapes import Box, Cylinder, Tray
from lamp_pddl.task import RegionGoal, Task

from lamp_pddl.domains.base import ScriptedDemo, top_down

CAN_R, CAN_H = 0.0325, 0.15
CAVITY, WALL, WALL_H = 0.15, 0.01, 0.1
TABLE_CENTRE, TABLE_SIZE = (0.55, 0.0), 0.9
BOX_CENTRE = (0.55, -0.25)
GRASP_DEPTH = 0.015
"""The tool point sits this far below the can's top: fingertips grip the upper rim. Shallow
enough (1.5 cm) that the test robot's (Panda) hand clears the can at the demonstrated grasp:
at 3 cm its palm collides, and cross-robot transfer would fail at the first grasp."""
MAX_CANS = 4
PANDA_REACH = 0.72
"""Cans start within this distance (m) of the Panda's base, so test tasks are reachable."""


def _scene(n_cans: int, robot: str) -> Scene:
    table = FixedObject(ObjectSpec("table", "table", Box((TABLE_SIZE, TABLE_SIZE, 0.05))),
                        Pose((*TABLE_CENTRE, -0.025)))
    outer = CAVITY + 2 * WALL
    box = FixedObject(ObjectSpec("box1", "box", Tray((outer, outer, WALL_H + WALL), WALL)),
                      Pose((*BOX_CENTRE, (WALL_H + WALL) / 2)))
    cans = tuple(ObjectSpec(f"can{i}", "can", Cylinder(CAN_R, CAN_H), "z") for i in range(1, n_cans + 1))
    return Scene("packing", ("table", "box", "can"), (table, box), cans, RobotSpec(robot))


def cavity_region() -> tuple[Pose, tuple[float, float, float]]:
    """The box's cavity as a goal volume (for can centres)."""
    return Pose((*BOX_CENTRE, WALL + WALL_H / 2)), (CAVITY, CAVITY, WALL_H + CAN_H)


def _table_spot(rng: np.random.Generator, taken: list[np.ndarray]) -> np.ndarray:
    """A can position on the table, clear of the box and of other cans."""
    for _ in range(1000):
        xy = np.array([rng.uniform(0.3, 0.85), rng.uniform(-0.05, 0.4)])
        if np.linalg.norm(xy) > PANDA_REACH:
            continue
        if all(np.linalg.norm(xy - t) > 2 * CAN_R + 0.04 for t in taken):
            return xy
    raise RuntimeError("no free table spot")


def _initial(scene: Scene, rng: np.random.Generator, home: tuple[float, ...]) -> WorldState:
    taken: list[np.ndarray] = []
    poses = {}
    for m in scene.movable:
        xy = _table_spot(rng, taken)
        taken.append(xy)
        poses[m.name] = Pose((float(xy[0]), float(xy[1]), CAN_H / 2))
    return WorldState(poses, home, {"gripper": None})


FREE_GRIPPER_HOME = (0.55, 0.1, 0.5, 0.0, 0.0, np.pi)
PANDA_HOME = (0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398)


class PackingDomain:
    name = "packing"
    training_robot = "free_gripper"
    test_robot = "panda"
    description = __doc__.splitlines()[0]

    def training_scene(self) -> Scene:
        return _scene(1, self.training_robot)

    def training_task(self, rng: np.random.Generator) -> Task:
        scene = self.training_scene()
        init = _initial(scene, rng, FREE_GRIPPER_HOME)
        region, size = cavity_region()
        goal = RegionGoal(on=(("can1", "box1"),), inside=(("can1", region, size),))
        return Task("train", self.name, scene, init, goal, "put the can into the box")

    def demonstrate(self, demo: ScriptedDemo, task: Task) -> list[Callable[[], None]]:
        rng = demo.rng
        can = task.initial.poses["can1"]
        yaw = float(rng.uniform(-np.pi, np.pi))
        grip_z = CAN_H / 2 - GRASP_DEPTH  # tool point above the can centre
        lim = CAVITY / 2 - CAN_R - 0.006
        target_xy = np.array(BOX_CENTRE) + rng.uniform(-lim, lim, 2)
        place_yaw = float(rng.uniform(-np.pi, np.pi))
        floor = WALL
        carry_z = WALL_H + WALL + 0.03 + CAN_H / 2 + grip_z  # can bottom 3 cm above the walls

        def at(xy, z, yaw_):
            return Pose((float(xy[0]), float(xy[1]), float(z)), top_down(yaw_))

        cxy = np.array(can.position[:2])
        return [
            lambda: demo.move_gripper(at(cxy, can.position[2] + grip_z + 0.08, yaw)),  # above the can
            lambda: demo.move_gripper(at(cxy, can.position[2] + grip_z, yaw)),  # fingers around it
            lambda: demo.grasp("can1"),
            lambda: demo.move_gripper(at(cxy, carry_z, yaw)),  # lift
            lambda: demo.move_gripper(at(target_xy, carry_z, place_yaw)),  # over the box
            lambda: demo.move_gripper(at(target_xy, floor + CAN_H / 2 + grip_z + 0.001, place_yaw)),  # lower
            lambda: demo.release(),
            lambda: demo.move_gripper(at(target_xy, carry_z, place_yaw)),  # retreat
        ]

    def test_tasks(self) -> dict[str, Callable[[], Task]]:
        tasks: dict[str, Callable[[], Task]] = {}
        for n in range(1, MAX_CANS + 1):
            for layout in range(4 if n < 4 else 1):
                tasks[f"pack{n}_layout{layout}"] = (lambda n=n, layout=layout: self.test_task(n, layout))
        return tasks

    def test_task(self, n_cans: int, layout: int) -> Task:
        if not 1 <= n_cans <= MAX_CANS:
            raise ValueError(f"the box holds 1 to {MAX_CANS} cans, not {n_cans}")
        return self._pack_task(n_cans, layout)

    def impossible_task(self, n_cans: int = MAX_CANS + 1) -> Task:
        """More cans than the box holds (not a test task): a solver must give up, not loop."""
        if n_cans <= MAX_CANS:
            raise ValueError(f"{n_cans} cans fit; an impossible task needs more than {MAX_CANS}")
        return self._pack_task(n_cans, 0)

    def _pack_task(self, n_cans: int, layout: int) -> Task:
        scene = _scene(n_cans, self.test_robot)
        init = _initial(scene, np.random.default_rng([n_cans, layout]), PANDA_HOME)
        region, size = cavity_region()
        names = scene.movable_names()
        goal = RegionGoal(on=tuple((c, "box1") for c in names), inside=tuple((c, region, size) for c in names))
        return Task(f"pack{n_cans}_layout{layout}", self.name, scene, init, goal,
                    f"put all {n_cans} cans into the box")


def goal_configuration(task: Task) -> WorldState:
    """A state meeting a packing test task's goal: cans in the cavity's quadrants (2 x 2).

    It shows that every goal is geometrically feasible; planners find their own placements.
    """
    offset = CAVITY / 4
    slots = [(sx * offset, sy * offset) for sx in (-1, 1) for sy in (-1, 1)]
    poses = dict(task.initial.poses)
    for name, (dx, dy) in zip(task.scene.movable_names(), slots):
        poses[name] = Pose((BOX_CENTRE[0] + dx, BOX_CENTRE[1] + dy, WALL + CAN_H / 2 + 0.0005))
    return WorldState(poses, task.initial.joints, {"gripper": None})


DOMAIN = PackingDomain()
