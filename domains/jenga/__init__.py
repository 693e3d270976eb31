"""Jenga: a mobile manipulator builds towers, arches and walls of 0.152 x 0.051 x 0.030 m blocks.

The table (0.565 x 0.92 m, 0.46 m high) stands away from Tiago's start, so every demo drives:
to a parking pose beside the table for each pick and each place (base joints only, arm as it
is), then moves the arm with the base parked. Tiago's locked hand has all its geometry on one
side of the palm, so blocks are held with the palm over a face: flat over the top face,
fingers pointing ahead; on end against the wide face, fingers pointing down. Training: three
blocks; one is moved from the supply onto 0-2 blocks already standing at a random table pose
(arch pieces, stacks, crossings, tower-layer and wall neighbours, bridges, pyramid steps, a
block on end on a flat one). The supply blocks lie in random cells of the test tasks' supply
grid, and the base parks a little off where it aims (:data:`PARK_NOISE`). Test tasks: towers of
crosswise layers, arches, walls, a stonehenge, ... of 3 to 24 blocks.

Every scene also has one goal-location marker ``goal1`` (type ``goal``, see
:func:`lamp_pddl.domains.base.goal_marker`) at the world pose of the structure's first slot
(``anchor @ slots[0]``: in training the first pre-placed block, or the moved block's target
when there is none). It never moves and nothing collides with it.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene, WorldState
from lamp_pddl.shapes import Box
from lamp_pddl.task import StructureGoal, Task, physical_objects, pose_error

from lamp_pddl.domains.base import GOAL_TYPE, ScriptedDemo, goal_marker
from lamp_pddl.domains.jenga import structures as st
from lamp_pddl.domains.jenga.structures import BH, BL, BW
from lamp_pddl.domains.keva.motion import (PLACE_GAP, Segment, pick_segments, place_segments, raised, tool_frame,
                                           variants)
from lamp_pddl.domains.keva.structures import frame

TABLE_SIZE, TABLE_H = (0.565, 0.92), 0.46
TABLE_X = 1.0
"""The table's centre is (TABLE_X, 0); Tiago starts at the origin facing it."""
NEAR_EDGE = TABLE_X - TABLE_SIZE[0] / 2
PARK_X_MAX = NEAR_EDGE - 0.30
FAR_PARK_X_MIN = TABLE_X + TABLE_SIZE[0] / 2 + 0.30
"""Tiago's base (radius 0.26 m) parks at most / at least here, facing the table."""
REACH = {"down": 0.70, "side": 0.62}
"""Preferred distance (m) from the base to the tool point: palm down, and palm on a side."""
N_TRAIN = 3
STAGING = (1.0, -0.03)
"""Where a block is stood on end to be grasped again from the top."""
TRAIN_ANCHOR_BOX = ((0.98, 1.10), (0.24, 0.29))
CLEAR_Z = TABLE_H + 0.34
"""Tool height for carrying: the held block clears any training structure."""
PALM_GAP = (0.0085, 0.011)
"""Tool point height above the held face: the hand (all of it 7 mm or less on the palm's
object side) then stays 1.5-4 mm off the block."""
UPRIGHT_OFFSET = 0.035
"""A block going on end is held this far towards its upper end, so the fingers (9.5 cm past
the tool point) end above its support."""
RETREAT = (0.0, -0.05, 0.0)
"""After a release the hand moves 5 cm away from the palm's side (up, for a palm-down hold)."""
BASE = ("base_x", "base_y", "base_yaw")
ARM = tuple(f"arm_{i}_joint" for i in range(1, 8))
"""Short moves near the table use the arm alone (see ``keva.motion.descend``)."""

TEST_ANCHOR = frame(TABLE_X, 0.22)
SUPPLY_COLUMNS = (0.815, 1.0, 1.185)
SUPPLY_ROWS = tuple(-0.43 + 0.056 * k for k in range(8))
"""The supply grid: 24 blocks along x, 5 mm apart, on the table's -y half."""
TRAIN_SUPPLY = tuple((x, y) for y in SUPPLY_ROWS for x in SUPPLY_COLUMNS
                     if abs(x - STAGING[0]) > BL / 2 or abs(y - STAGING[1]) > 0.06)
"""Cells of the supply grid a training block may lie in (each demo draws its own): picks in the
demos then come from all over the supply, as in the test tasks. The cell beside
:data:`STAGING` is left out, so the demonstrator can stand a block there."""
TIAGO_HOME = (0.0, 0.0, 0.0, 0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0)


def block_specs(n: int) -> tuple[ObjectSpec, ...]:
    return tuple(ObjectSpec(f"block{i}", "block", Box((BL, BW, BH))) for i in range(1, n + 1))


GOAL_MARKER = "goal1"
"""The marker at the structure's first slot."""


def _scene(n: int) -> Scene:
    table = FixedObject(ObjectSpec("table", "table", Box((*TABLE_SIZE, TABLE_H))), Pose((TABLE_X, 0.0, TABLE_H / 2)))
    return Scene("jenga", ("table", "block", GOAL_TYPE), (table,), block_specs(n) + (goal_marker(GOAL_MARKER),),
                 RobotSpec("tiago"))


def block_names(scene: Scene) -> list[str]:
    return [m.name for m in physical_objects(scene)]


# ---------------------------------------------------------------------------- training pieces
def _pieces() -> dict[str, Callable[[np.random.Generator], tuple[list[Pose], Pose]]]:
    f = Pose()
    base = st.flat(0.0, 0.0, 0.0)

    def leg_on_flat(rng, n_pre):
        side = float(rng.choice([-1.0, 1.0]))
        legs = [st.on_end(s * st.LEG_X, 0.0, BH, 0.0 if s > 0 else np.pi) for s in (side, -side)]
        return [st.flat(0.0, 0.0, 0.0)] + legs[:n_pre], legs[n_pre]

    arch = st.arch(f)
    layer = st.layer(f)
    wall = st.wall(f, 2)  # two end to end, one over the joint
    return {
        "flat_on_table": lambda rng: ([], base),
        "end_on_table": lambda rng: ([], st.on_end(0.0, 0.0, 0.0)),
        "arch_second_leg": lambda rng: (arch[:1], arch[1]),
        "arch_cross": lambda rng: (arch[:2], arch[2]),
        "flat_on_flat": lambda rng: ([base], st.flat(0.0, 0.0, BH)),
        "cross_on_flat": lambda rng: ([base], st.flat(0.0, 0.0, BH, np.pi / 2)),
        "side_by_side": lambda rng: ([layer[1]], layer[2]),
        "end_to_end": lambda rng: (wall[:1], wall[1]),
        "bridge": lambda rng: ([layer[0], layer[2]], st.flat(0.0, 0.0, BH, np.pi / 2)),
        "running_bond": lambda rng: (wall[:2], wall[2]),
        "pyramid_step": lambda rng: (st.pyramid(f, 2)[:2], st.pyramid(f, 2)[2]),
        "leg_on_flat": lambda rng: leg_on_flat(rng, 0),
        "second_leg_on_flat": lambda rng: leg_on_flat(rng, 1),
    }


PIECES = _pieces()


def _flat_at(xy, yaw: float) -> Pose:
    return Pose((float(xy[0]), float(xy[1]), TABLE_H + BH / 2), frame(yaw=yaw).quaternion)


class JengaDomain:
    name = "jenga"
    training_robot = "tiago"
    test_robot = "tiago"
    description = __doc__.splitlines()[0]

    def training_scene(self) -> Scene:
        return _scene(N_TRAIN)

    def training_task(self, rng: np.random.Generator) -> Task:
        scene = self.training_scene()
        kind = str(rng.choice(sorted(PIECES)))
        pre, moved = PIECES[kind](rng)
        (x0, x1), (y0, y1) = TRAIN_ANCHOR_BOX
        anchor = frame(rng.uniform(x0, x1), rng.uniform(y0, y1), TABLE_H, rng.uniform(-np.pi, np.pi))
        names = [str(n) for n in rng.permutation(block_names(scene))]
        poses = {n: anchor @ p for n, p in zip(names, pre)}
        poses[GOAL_MARKER] = anchor @ (pre + [moved])[0]
        spots = list(rng.permutation(len(TRAIN_SUPPLY)))
        for n in names[len(pre):]:
            xy = np.array(TRAIN_SUPPLY[spots.pop()]) + rng.uniform((-0.01, -0.002), (0.01, 0.002))
            poses[n] = _flat_at(xy, rng.uniform(-0.08, 0.08) + np.pi * rng.integers(0, 2))
        goal = StructureGoal(anchor, tuple(("block", p) for p in pre + [moved]))
        return Task("train", self.name, scene, WorldState(poses, TIAGO_HOME, {"gripper": None}), goal,
                    f"{kind}: add one block to a structure of {len(pre)}")

    def demonstrate(self, demo: ScriptedDemo, task: Task) -> list[Callable[[], None]]:
        rng = demo.rng
        goal = task.goal
        blocks = physical_objects(task.scene)
        spec = blocks[0]
        poses = {m.name: task.initial.poses[m.name] for m in blocks}  # markers are not blocks to move

        def at(p: Pose, s: Pose) -> bool:
            return max(np.array(pose_error(spec, p, s)) / (0.005, 0.05)) <= 1

        slot = next(s for _, s in goal.world_slots() if not any(at(p, s) for p in poses.values()))
        free = sorted(n for n, p in poses.items() if not any(at(p, s) for _, s in goal.world_slots()))
        obj = str(rng.choice(free))
        outward = np.array(slot.position[:2]) - np.array(goal.anchor.position[:2])
        others = [p for p in poses.values() if any(at(p, s) for _, s in goal.world_slots())]
        return block_segments(demo, obj, poses[obj], slot, others, outward)

    def test_tasks(self) -> dict[str, Callable[[], Task]]:
        return {name: (lambda name=name: self.test_task(name)) for name in st.TEST_STRUCTURES}

    def test_task(self, name: str) -> Task:
        build, what = st.TEST_STRUCTURES[name]
        slots = build(Pose())
        grid = [(x, y) for y in SUPPLY_ROWS for x in SUPPLY_COLUMNS]
        if len(slots) > len(grid):
            raise ValueError(f"{name} needs {len(slots)} blocks; the supply grid holds {len(grid)}")
        scene = _scene(len(slots))
        poses = {m: _flat_at(xy, 0.0) for m, xy in zip(block_names(scene), grid)}
        goal = StructureGoal(TEST_ANCHOR @ frame(z=TABLE_H), tuple(("block", p) for p in slots))
        poses[GOAL_MARKER] = goal.anchor @ slots[0]
        return Task(name, self.name, scene, WorldState(poses, TIAGO_HOME, {"gripper": None}), goal,
                    f"build {what} ({len(slots)} blocks)")


# ---------------------------------------------------------------------------- grasps
def palm_grasp(u: float, a: float, gap: float) -> Pose:
    """Palm over the block's top face (local +z), ``u`` along its length, fingers pointing
    along the face at angle ``a`` from the block's length."""
    return tool_frame((u, 0.0, BH / 2 + gap), (np.cos(a), np.sin(a), 0.0), (0.0, 0.0, -1.0))


def end_grasp(sign: float, a: float, gap: float) -> Pose:
    """Palm over the block's end face (local ``sign`` * x), fingers along the face at angle
    ``a`` (the top grasp of a block on end)."""
    return tool_frame((sign * (BL / 2 + gap), 0.0, 0.0), (0.0, np.cos(a), np.sin(a)), (-sign, 0.0, 0.0))


def _yaw(pose: Pose, axis: int) -> float:
    v = pose.rotation()[:, axis]
    return float(np.arctan2(v[1], v[0]))


def _tool_yaw(tool: Pose) -> float:
    """Heading of the fingers (tool z) of a palm-down tool pose."""
    return _yaw(tool, 2)


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def _best_angle(cost: Callable[[float], float], rng: np.random.Generator) -> float:
    grid = np.linspace(-np.pi, np.pi, 72, endpoint=False)
    return float(grid[int(np.argmin([cost(a) for a in grid]))] + rng.normal(0.0, 0.08))


def _heading(side: int) -> float:
    """Base yaw when parked on a side of the table: +1 the near side (facing +x), -1 the far one."""
    return 0.0 if side > 0 else np.pi


PARK_NOISE = (0.015, 0.01, 0.04)
"""How far a parked base may be from where it aims (m back from the table, m sideways, rad of
heading; on the far side only below pi). A real base never parks exactly; a demonstrator that
does teaches regions with no spread in heading, which no base pose sampled relative to a block
(whose yaw varies) can meet."""


def park(tool: Pose, reach: float, side: int, rng: np.random.Generator | None = None) -> np.ndarray:
    """A base pose on ``side`` of the table facing it, the tool point ``reach`` ahead (or as
    near as the table allows), off by up to :data:`PARK_NOISE` when ``rng`` is given."""
    x, y = tool.position[:2]
    back, across, turn = (rng.uniform((0.0, -1.0, -1.0), (1.0, 1.0, 1.0)) * PARK_NOISE if rng is not None
                          else (0.0, 0.0, 0.0))
    bx = min(PARK_X_MAX, x - reach) - back if side > 0 else max(FAR_PARK_X_MIN, x + reach) + back
    # facing -x the heading is pi, the yaw joint's limit: it may only turn below pi (a heading
    # of pi + 0.01 wraps to -pi + 0.01, and the drive to it would spin the base round)
    return np.array([bx, y + across, _heading(side) + (turn if side > 0 else -abs(turn))])


def free_side(target: Pose, others: list[Pose]) -> int:
    """The side of the table from which the arm reaching ``target`` passes over no other block
    (the forearm hangs below the palm, 15-30 cm behind the tool point); the near side if both."""
    p = np.array(target.position[:2])
    for side in (1, -1):
        rel = [np.array(o.position[:2]) - p for o in others]
        if not any(0.03 < -side * r[0] < 0.4 and abs(r[1]) < 0.15 for r in rel):
            return side
    return 1


def drive(demo: ScriptedDemo, base: np.ndarray) -> None:
    q = np.array(demo.backend.get_state().joints)
    if np.max(np.abs(q[:3] - base)) < 1e-9:
        return
    q[:3] = base
    demo.move_joints(q, BASE)


def _manipulate(demo, segments: list[Segment], base: np.ndarray) -> list[Segment]:
    return [lambda: drive(demo, base)] + segments


def block_segments(demo: ScriptedDemo, obj: str, start: Pose, target: Pose, others: list[Pose],
                   outward: np.ndarray) -> list[Segment]:
    """Drive, pick ``obj`` lying flat at ``start``, drive, place it at ``target``.

    ``others`` are the blocks standing in the structure. Each pick and place is done from the
    side of the table where the arm passes over none of them. Flat targets: one palm-down
    grasp, its fingers pointing ahead of the base at the pick and at the place. On end: held by
    the top face near one end and turned, palm against the wide face, fingers down; placed
    directly when that face looks at the parked robot from outside the structure, else stood on
    end at :data:`STAGING` and grasped again from the top.
    """
    rng = demo.rng
    arm = tuple(demo.backend.arm_joints)
    gap = lambda: float(rng.uniform(*PALM_GAP))  # noqa: E731
    pick_yaw = _yaw(start, 0)  # the block's length direction
    s_pick, s_place = 1, free_side(target, others)
    if abs(target.rotation()[2, 0]) <= 0.5:  # flat
        goals = variants(target, lambda r: r[2, 2] > 0.5)
        h_pick, h_place = _heading(s_pick), _heading(s_place)
        a = _best_angle(lambda a: max(abs(_wrap(pick_yaw + a - h_pick)),
                                      min(abs(_wrap(_yaw(v, 0) + a - h_place)) for v in goals)), rng)
        grasp = palm_grasp(float(rng.uniform(-0.01, 0.01)), a, gap())
        tool = min((raised(v, PLACE_GAP) @ grasp for v in goals), key=lambda t: abs(_wrap(_tool_yaw(t) - h_place)))
        return (_manipulate(demo, pick_segments(demo, obj, start @ grasp, CLEAR_Z, arm, ARM),
                            park(start @ grasp, REACH["down"], s_pick, rng))
                + _manipulate(demo, place_segments(demo, grasp, goals, CLEAR_Z, arm, RETREAT, ARM),
                              park(tool, REACH["down"], s_place, rng)))
    # the end at ``sign`` * x goes up; the fingers point to the other end, ahead of the base at the pick
    sign = 1.0 if abs(_wrap(pick_yaw + np.pi)) < np.pi / 2 else -1.0
    side = palm_grasp(sign * UPRIGHT_OFFSET, 0.0 if sign < 0 else np.pi, gap())
    segments = _manipulate(demo, pick_segments(demo, obj, start @ side, CLEAR_Z, arm, ARM),
                           park(start @ side, REACH["down"], s_pick, rng))

    def facing(s: int) -> Callable[[np.ndarray], bool]:  # grasped end up, the palm's face looking at side s
        return lambda r: sign * r[2, 0] > 0.5 and np.dot(r[:2, 2], [-s, 0.0]) > np.cos(np.pi / 4)

    out = outward / np.linalg.norm(outward) if np.linalg.norm(outward) > 1e-3 else None
    for s in (1, -1):
        direct = [v for v in variants(target, facing(s)) if out is None or np.dot(v.rotation()[:2, 2], out) > 0.3]
        if direct and rng.random() < 0.7:
            return segments + _manipulate(demo, place_segments(demo, side, direct, CLEAR_Z, arm, RETREAT, ARM),
                                          park(raised(direct[0], PLACE_GAP) @ side, REACH["side"], s, rng))
    stand = next(v for v in variants(st.on_end(STAGING[0], STAGING[1], TABLE_H, np.pi)) if facing(1)(v.rotation()))
    stood = raised(stand, PLACE_GAP)
    segments += _manipulate(demo, place_segments(demo, side, [stand], CLEAR_Z, arm, RETREAT, ARM),
                            park(stood @ side, REACH["side"], 1, rng))
    up = float(np.sign(stood.rotation()[2, 0]))  # which end of the stood block is on top
    goals = variants(target, lambda r: up * r[2, 0] > 0.5)
    h_place = _heading(s_place)
    a = _best_angle(lambda a: max(abs(_tool_yaw(stood @ end_grasp(up, a, 0.01))),
                                  min(abs(_wrap(_tool_yaw(v @ end_grasp(up, a, 0.01)) - h_place)) for v in goals)), rng)
    top = end_grasp(up, a, gap())
    tool = min((raised(v, PLACE_GAP) @ top for v in goals), key=lambda t: abs(_wrap(_tool_yaw(t) - h_place)))
    return (segments
            + _manipulate(demo, pick_segments(demo, obj, stood @ top, CLEAR_Z, arm, ARM),
                          park(stood @ top, REACH["down"], 1, rng))
            + _manipulate(demo, place_segments(demo, top, goals, CLEAR_Z, arm, RETREAT, ARM),
                          park(tool, REACH["down"], s_place, rng)))


DOMAIN = JengaDomain()
