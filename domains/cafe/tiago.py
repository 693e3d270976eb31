"""Scripted Tiago pick-and-place, shared by the cafe and dinner domains.

**Hand geometry** (Hey5 hand, fingers locked straight, in the ``gripper`` tool frame: z along
the fingers, the tool point at the finger roots). Measured from the backend's collision model:
palm, thumb and fingers all lie at tool ``y <= 0.007`` m; the fingers reach ``z = 0.095`` m and
spread over ``x`` in [-0.078, 0.084] m, the thumb reaches ``x = -0.114`` m. An object is held
against the palm's ``+y`` face, with the tool point within the backend's 3 cm grasp reach:

* ``side`` grasp (cans, glasses; vertical cylinders): tool z horizontal (the approach), tool x
  pointing down, the cylinder's axis along tool x and its centre at tool
  ``(h/2 - 0.07, r + 0.018, 0.03)``: 11 mm clear of the thumb, 23 mm of the fingers, the tool
  point 18 mm from the surface and 7 cm below the top. The hand slides in along z (fingertips
  first, from 12 cm back and 3 cm up) past the object's side, and backs out the same way.
* ``rim`` grasp (bowls: wider than any opening of the hand): tool y pointing down, the flat
  hand lying 18 mm above the rim, the tool point over the rim (the bowl's centre 0.01 m short of
  one radius ahead along z); the hand comes down from 8 cm above and leaves upwards. (The
  fingers cannot close around a rim: the grasp is the backend's kinematic attach.)

**Script** (:func:`pick_and_place`): drive (arm tucked, base joints only, straight legs around
the furniture: :mod:`~lamp_pddl.domains.cafe.route`) to a base placement facing the nearest edge
of the source surface; move the arm (torso + arm, base parked) to the
pre-grasp, approach, grasp, lift, pull the object in to a carry pose inside the base footprint;
drive to the target surface; pre-place, lower to 1 mm above the surface, release, retreat, tuck;
drive back to where robots wait (the domain's start region).
Base placements are sampled and kept only if every arm pose at that placement has a
collision-free IK solution, so a demo rarely fails for lack of reach.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from lamp_pddl.backend import IKConfig
from lamp_pddl.errors import IKFailure
from lamp_pddl.geometry import Pose, matrix_to_quat
from lamp_pddl.scene import FixedObject
from lamp_pddl.shapes import Cylinder

from lamp_pddl.domains.cafe.route import route

BASE_JOINTS = ("base_x", "base_y", "base_yaw")
PALM_GAP = 0.018
"""Distance (m) from the tool point to the held object's surface, across the palm."""
SIDE_ALONG, SIDE_FROM_TOP = 0.03, 0.07
"""Side grasp: the object's centre lies this far ahead of the tool point (along the fingers),
and the tool point this far below the object's top (the little finger then clears a can's
support by 4.6 cm, a glass's by 9.6 cm: above a bowl beside it)."""
PLACE_GAP = 0.001
"""Objects are let go this high (m) above their support (release accepts up to 4 mm)."""
REACH = (0.78, 0.9)
"""Horizontal distance (m) from the base centre to the object, as sampled (reachable band)."""
LATERAL = (-0.18, 0.04)
"""Object's offset (m) to the base's left (+) or right (-), as sampled."""
MIN_STAND = 0.38
"""Least distance (m) from the base centre to the surface edge it faces (base radius 0.25)."""
CLEARANCE = 0.36
"""Drives keep the base centre this far (m) from furniture footprints, where they can."""
APPROACH_YAW = 0.15
"""Largest turn (rad) of the approach direction away from the base's heading."""
CARRY_ARM = {"side": (0.311, 0.142, 0.016, -0.537, 2.356, 1.765, -0.735, 1.968),
             "rim": (0.342, 2.353, 0.469, 0.113, 2.356, 1.514, -1.252, -0.083)}
"""Torso + arm joints holding the object over the base footprint (found offline by IK and
checked collision-free with a can, a glass or a bowl held): side grasp, tool at (0.25, 0, 0.8)
in the base frame pointing left; rim grasp, tool at (0.2, 0.1, 0.85) pointing back-right, the
bowl's bottom at 0.76 m, above every table."""


@dataclass(frozen=True)
class Grasp:
    """How the hand holds a vertical cylinder: ``kind`` is "side" or "rim"."""

    kind: str
    offset: tuple[float, float, float]
    """The object's centre in the tool frame."""

    @staticmethod
    def for_cylinder(shape: Cylinder, kind: str) -> "Grasp":
        if kind == "side":
            return Grasp("side", (shape.height / 2 - SIDE_FROM_TOP, shape.radius + PALM_GAP, SIDE_ALONG))
        if kind == "rim":
            return Grasp("rim", (0.0, shape.height / 2 + PALM_GAP, shape.radius - 0.01))
        raise ValueError(f"unknown grasp kind {kind!r}")

    def rotation(self, yaw: float) -> np.ndarray:
        """Tool axes (columns x, y, z) in the world for approach direction ``yaw``."""
        z = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        if self.kind == "side":
            x = np.array([0.0, 0.0, -1.0])
            y = np.cross(z, x)
        else:
            y = np.array([0.0, 0.0, -1.0])
            x = np.cross(y, z)
        return np.stack([x, y, z], axis=1)

    def tool_pose(self, centre, yaw: float) -> Pose:
        """World tool pose holding an object whose centre is at ``centre``."""
        R = self.rotation(yaw)
        p = np.asarray(centre, float) - R @ np.array(self.offset)
        return Pose.normalized(p, matrix_to_quat(R))

    def offsets(self, yaw: float) -> dict[str, np.ndarray]:
        """World offsets from the grasp (or place) pose: ``pre`` (pre-grasp), ``lift`` (after
        grasping), ``over`` (before placing) and ``away`` (after releasing)."""
        a = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        up = np.array([0.0, 0.0, 1.0])
        if self.kind == "side":  # slide in along the fingers, slightly from above; back out the same way
            return {"pre": -0.12 * a + 0.03 * up, "lift": 0.05 * up, "over": 0.06 * up, "away": -0.10 * a + 0.04 * up}
        return {"pre": 0.08 * up, "lift": 0.06 * up, "over": 0.06 * up, "away": 0.08 * up}


def surface_top(surface: FixedObject) -> float:
    return float(surface.pose.position[2] + surface.spec.shape.size[2] / 2)


def spot_on(surface: FixedObject, rng: np.random.Generator, margin: float) -> np.ndarray:
    """A random (x, y) on an axis-aligned box top, ``margin`` inside its edges."""
    c = np.array(surface.pose.position[:2])
    half = np.array(surface.spec.shape.size[:2]) / 2 - margin
    return c + rng.uniform(-half, half)


def nearest_edge(surface: FixedObject, xy: np.ndarray) -> tuple[np.ndarray, float]:
    """(outward unit normal, depth of ``xy`` inside that edge) of the edge nearest ``xy``."""
    c = np.array(surface.pose.position[:2])
    half = np.array(surface.spec.shape.size[:2]) / 2
    rel = np.asarray(xy, float) - c
    depths = np.concatenate([half - rel, half + rel])  # +x, +y, -x, -y edges
    k = int(np.argmin(depths))
    normal = np.zeros(2)
    normal[k % 2] = 1.0 if k < 2 else -1.0
    return normal, float(depths[k])


def base_candidate(surface: FixedObject, xy: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A base pose (x, y, yaw) facing the edge nearest ``xy``, with ``xy`` within reach."""
    normal, depth = nearest_edge(surface, xy)
    reach = max(float(rng.uniform(*REACH)), depth + MIN_STAND)
    lateral = float(rng.uniform(*LATERAL))
    fwd = -normal
    left = np.array([-fwd[1], fwd[0]])
    base = np.asarray(xy, float) - reach * fwd - lateral * left
    return np.array([base[0], base[1], float(np.arctan2(fwd[1], fwd[0]))])


class TiagoScript:
    """Motion primitives for Tiago on top of :class:`~lamp_pddl.domains.base.ScriptedDemo`."""

    def __init__(self, demo, attempts: int = 12):
        self.demo = demo
        self.backend = demo.backend
        self.rng = demo.rng
        self.attempts = attempts
        self.arm = tuple(self.backend.arm_joints)

    # ------------------------------------------------------------------ helpers
    def q(self) -> np.ndarray:
        return np.array(self.backend.get_state().joints)

    def ik(self, pose: Pose, seed_q: np.ndarray, restarts: int = 20) -> np.ndarray:
        """Arm-only IK (the base stays at ``seed_q``'s), collision-free with what is held."""
        cfg = IKConfig(seed=int(self.rng.integers(0, 2**31 - 1)), active_joints=self.arm, restarts=restarts)
        return self.backend.inverse_kinematics("gripper", pose, q_seed=seed_q, config=cfg)

    def with_base(self, q: np.ndarray, base: np.ndarray) -> np.ndarray:
        out = np.array(q, float)
        out[:3] = base
        return out

    def plan_poses(self, surface: FixedObject, xy: np.ndarray, poses: Callable[[float], list[Pose]],
                   ) -> tuple[np.ndarray, list[np.ndarray]]:
        """A base placement near ``xy`` and arm solutions for ``poses(base_yaw)`` there.

        Candidates are drawn until the base (with the current arm and load) is clear and each
        pose has a collision-free IK solution, each seeded from the previous one.
        """
        b = self.backend
        q_now = self.q()
        last: Exception | None = None
        for _ in range(self.attempts):
            base = base_candidate(surface, xy, self.rng)
            q_base = self.with_base(q_now, base)
            if b.config_collides(q_base):
                continue
            yaw = float(base[2] + self.rng.uniform(-APPROACH_YAW, APPROACH_YAW))
            try:
                sols, seed = [], q_base
                for pose in poses(yaw):
                    seed = self.ik(pose, seed, restarts=8)
                    sols.append(seed)
                return q_base, sols
            except IKFailure as exc:
                last = exc
        raise IKFailure(f"no base placement reaches {np.round(xy, 3).tolist()} "
                        f"in {self.attempts} tries ({last})")

    def carry(self, kind: str) -> None:
        """Pull the held object in over the base (base unchanged)."""
        q = self.q()
        q[3:] = CARRY_ARM[kind]
        self.arm_to(q)

    # ------------------------------------------------------------------ motions
    def drive(self, base: np.ndarray) -> None:
        """Drive (base joints only) along straight legs around the furniture, turning on the way."""
        q = self.q()
        lo, hi = self.backend.joint_limits
        boxes = [(np.array(f.pose.position[:2]), np.array(f.spec.shape.size[:2]) / 2) for f in self.backend.scene.fixed]
        legs = route(q[:2], base[:2], boxes, CLEARANCE, (lo[:2], hi[:2]))
        lengths = np.cumsum([float(np.linalg.norm(b - a)) for a, b in zip(legs[:-1], legs[1:])])
        done = lengths / lengths[-1] if lengths[-1] > 1e-9 else np.ones(len(lengths))
        for xy, s in zip(legs[1:], done):  # the heading turns in proportion to the distance covered
            yaw = (1 - s) * q[2] + s * base[2]
            self.demo.move_joints(self.with_base(self.q(), np.array([xy[0], xy[1], yaw])), BASE_JOINTS)

    def arm_to(self, q: np.ndarray) -> None:
        self.demo.move_joints(q, self.arm)

    def tuck(self) -> None:
        q = self.q()
        home = self.backend.home()
        q[3:] = home[3:]
        self.arm_to(q)


def _shifted(at: Pose, *shifts) -> list[Pose]:
    return [Pose(tuple(np.add(at.position, d)), at.quaternion) for d in shifts]


def pick_poses(grasp: Grasp, centre) -> Callable[[float], list[Pose]]:
    """Tool poses picking an object centred at ``centre``: pre-grasp, grasp, lifted."""
    def poses(yaw: float) -> list[Pose]:
        d = grasp.offsets(yaw)
        return _shifted(grasp.tool_pose(centre, yaw), d["pre"], 0.0, d["lift"])
    return poses


def place_poses(grasp: Grasp, centre) -> Callable[[float], list[Pose]]:
    """Tool poses placing the held object centred at ``centre``: over, placed, retreated."""
    def poses(yaw: float) -> list[Pose]:
        d = grasp.offsets(yaw)
        return _shifted(grasp.tool_pose(centre, yaw), d["over"], 0.0, d["away"])
    return poses


def pick_and_place(demo, obj: str, source: FixedObject, target: FixedObject, target_xy: np.ndarray,
                   grasp: Grasp, park=None) -> list[Callable[[], None]]:
    """The scripted segments moving ``obj`` from ``source`` to ``target_xy`` on ``target``.

    ``park`` ((x_lo, y_lo), (x_hi, y_hi)): after tucking, drive back to a random pose in this
    region (where the robot started), as a robot does when the delivery is done. Without it a
    demo never shows the base leaving a surface empty-handed, and a learned model cannot fetch
    a second object from anywhere but where it stands.
    """
    script = TiagoScript(demo)
    b = demo.backend
    height = b.scene.body(obj).shape.height
    goal = (float(target_xy[0]), float(target_xy[1]), surface_top(target) + height / 2 + PLACE_GAP)
    plan: dict = {}

    def drive_to_pick():
        centre = b.get_state().poses[obj].position
        q_base, plan["pick_q"] = script.plan_poses(source, np.array(centre[:2]), pick_poses(grasp, centre))
        script.drive(q_base[:3])

    def drive_to_place():
        q_base, plan["place_q"] = script.plan_poses(target, np.array(goal[:2]), place_poses(grasp, goal))
        script.drive(q_base[:3])

    return [
        drive_to_pick,
        lambda: script.arm_to(plan["pick_q"][0]),  # pre-grasp
        lambda: script.arm_to(plan["pick_q"][1]),  # hand around the object
        lambda: demo.grasp(obj),
        lambda: script.arm_to(plan["pick_q"][2]),  # lift
        lambda: script.carry(grasp.kind),  # pull in over the base
        drive_to_place,
        lambda: script.arm_to(plan["place_q"][0]),  # over the target
        lambda: script.arm_to(plan["place_q"][1]),  # down to 1 mm above it
        lambda: demo.release(),
        lambda: script.arm_to(plan["place_q"][2]),  # retreat
        script.tuck,
    ] + ([lambda: script.drive(np.array([*demo.rng.uniform(*park), demo.rng.uniform(-np.pi, np.pi)]))]
         if park is not None else [])


__all__ = ["BASE_JOINTS", "CARRY_ARM", "Grasp", "TiagoScript", "base_candidate", "nearest_edge", "pick_and_place",
           "pick_poses", "place_poses", "spot_on", "surface_top"]
