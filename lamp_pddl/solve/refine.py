"""Refinement: a task plan of learned actions -> a recorded, collision-free robot trajectory.

For each plan step (paper App. F, STAMP-style):

* an added gripper relation that **changes the grasp channel** is a grasp (holding channel) or
  a release (empty channel): the backend attaches or releases (a release must be supported);
* otherwise an added **region relation** between a body the robot moves (the gripper, or the
  object it holds) and a body that stays put is the target: relative poses are sampled from
  the region's mixture, composed with the reference body's current pose (keeping the grasp
  transform while holding), solved by IK and reached by a planned motion. Candidate placements
  are tried in order of the room they leave in the region for further objects of that type
  (the paper's free-volume idea), so a box is filled from its sides, not its centre;
* a step that only *leaves* regions (adds ``_0`` relations) moves the gripper to sampled nearby
  poses, lifted off the support, until it is out of them.

A step is accepted when the learned abstraction of the new state contains the step's add effects
and none of its delete effects. Each step gets ``samples_per_step`` tries; when they run out the
refiner backtracks to the previous step's next sample; ``None`` means the plan has no refinement
within the budget. Every motion comes from the backend's motion planner.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from lamp_pddl.backend import IKConfig, MotionConfig
from lamp_pddl.errors import BackendError
from lamp_pddl.geometry import Pose
from lamp_pddl.learn.objects import ROBOT
from lamp_pddl.learn.relations import relation_name
from lamp_pddl.learn.relposes import features_to_pose, unfold_primary
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.abstraction import TaskView


@dataclass(frozen=True)
class RefineConfig:
    samples_per_step: int = 12
    samples_per_plan_step: int = 6
    """Budget for one plan: this many tries per plan step in total, backtracking included."""
    candidates: int = 32
    """Region samples drawn per try; the one leaving the most room is tried first."""
    motion_timeout: float = 5.0
    deadline: float | None = None
    """``time.monotonic()`` after which refinement gives up (set by the solver)."""
    seed: int = 0


@dataclass
class Segment:
    states: list[WorldState]
    links: list[dict[str, Pose]]


@dataclass
class RefineStats:
    samples: int = 0
    backtracks: int = 0
    failures: dict[str, int] = field(default_factory=dict)

    def fail(self, why: str) -> None:
        self.failures[why] = self.failures.get(why, 0) + 1


class Refiner:
    def __init__(self, backend, view: TaskView, cfg: RefineConfig = RefineConfig()):
        self.backend = backend
        self.view = view
        self.cfg = cfg
        self.stats = RefineStats()
        self.rng = np.random.default_rng(cfg.seed)
        self.gripper = backend.grippers[0]

    # ------------------------------------------------------------------ search
    def refine(self, plan: list, start: WorldState) -> list[Segment] | None:
        """Segments (one per step) realising ``plan`` from ``start``, or None."""
        n = len(plan)
        states = [start]
        segments: list[Segment] = []
        tries = [0] * n
        budget = self.cfg.samples_per_plan_step * n
        i = 0
        while i < n:
            if self._out_of_time() or budget <= 0:
                return None
            budget -= 1
            if tries[i] >= self.cfg.samples_per_step:
                tries[i] = 0
                if i == 0:
                    return None
                self.stats.backtracks += 1
                i -= 1
                states.pop()
                segments.pop()
                continue
            tries[i] += 1
            self.stats.samples += 1
            seg = self._attempt(plan[i], states[i])
            if seg is None:
                continue
            segments.append(seg)
            states.append(seg.states[-1])
            i += 1
        return segments

    def _out_of_time(self) -> bool:
        return self.cfg.deadline is not None and time.monotonic() > self.cfg.deadline

    def _links(self, state: WorldState) -> dict[str, Pose]:
        return self.backend.forward_kinematics(np.array(state.joints))

    def accepted(self, step, state: WorldState) -> bool:
        atoms = self.view.abstract(state, self._links(state))
        body = {v: k for k, v in self.view.pddl_names().items()}
        add = {(a.predicate.name, tuple(body[o.name] for o in a.objects)) for a in step.add_effects}
        dele = {(a.predicate.name, tuple(body[o.name] for o in a.objects)) for a in step.delete_effects}
        return add <= atoms and not (dele & atoms)

    # ------------------------------------------------------------------ one try
    def _attempt(self, step, state: WorldState) -> Segment | None:
        self.backend.set_state(state)
        try:
            kind, target = self._plan_step(step, state)
            if kind == "grasp":
                self.backend.grasp(self.gripper, target)
                seg = self._snapshot()
            elif kind == "release":
                self.backend.release(self.gripper)
                seg = self._snapshot()
            else:
                seg = None
                for pose in target:
                    seg = self._move(pose)
                    if seg is not None and self.accepted(step, seg.states[-1]):
                        return seg
                    self.backend.set_state(state)
                self.stats.fail("no sampled pose realised the step")
                return None
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        if not self.accepted(step, seg.states[-1]):
            self.stats.fail("abstraction after the step misses its effects")
            return None
        return seg

    def _snapshot(self) -> Segment:
        s = self.backend.get_state()
        return Segment([s], [self._links(s)])

    def _move(self, gripper_pose: Pose) -> Segment | None:
        b = self.backend
        q0 = np.array(b.get_state().joints)
        seed = int(self.rng.integers(0, 2**31 - 1))
        try:
            q = b.inverse_kinematics(self.gripper, gripper_pose, q_seed=q0, config=IKConfig(seed=seed))
            path = b.plan_motion(q, config=MotionConfig(seed=seed, timeout=self.cfg.motion_timeout))
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        states = b.path_states(path)[1:] or [b.get_state()]
        b.move_to(path[-1])
        return Segment(states, [self._links(s) for s in states])

    # ------------------------------------------------------------------ targets
    def _plan_step(self, step, state: WorldState):
        held = state.held.get(self.gripper)
        objs = self.view.objects
        body = {v: k for k, v in self.view.pddl_names().items()}
        region_atoms = []
        for atom in sorted(step.add_effects, key=lambda a: a.pddl()):
            name = atom.predicate.name
            if name.startswith("free_") or name.endswith("_0") or len(atom.objects) != 2:
                continue
            a, b = (body[o.name] for o in atom.objects)
            types = (objs[self.view.index(a)].type, objs[self.view.index(b)].type)
            k = int(name.rsplit("_", 1)[1])
            regions = self.view.model.regions.get(types, ())
            if not (1 <= k <= len(regions)) or relation_name(types, k) != name:
                continue
            region = regions[k - 1]
            if a == self.gripper and region.channel == 1 and held is None:
                return "grasp", b
            if a == self.gripper and region.channel == 0 and held == b:
                return "release", b
            region_atoms.append((a, b, region))
        for a, b, region in region_atoms:
            poses = self._region_targets(a, b, region, state, held)
            if poses:
                return "move", poses
        return "move", self._leave_targets(state)

    def _sample_relative(self, a: str, b: str, region, n: int) -> list[Pose]:
        oa, ob = self.view.objects[self.view.index(a)], self.view.objects[self.view.index(b)]
        pos, quat = features_to_pose(ob, region.sample(n, self.rng), self.rng)
        pos, quat = unfold_primary(oa, pos, quat, self.rng)
        return [Pose.normalized(p, q) for p, q in zip(pos, quat)]

    def _region_targets(self, a: str, b: str, region, state: WorldState, held: str | None) -> list[Pose]:
        """Gripper poses realising ``b``'s pose relative to ``a`` in ``region``, best first."""
        links = self._links(state)
        world = {**state.poses, **links, **{f.name: f.pose for f in self.view.scene.fixed}}
        g = links[self.gripper]
        n = self.cfg.candidates
        if a == self.gripper and b != held:
            return [world[b] @ rel.inverse() for rel in self._sample_relative(a, b, region, n)][: self.cfg.candidates]
        if held is not None and b == held and self._stays(a, held):
            grasp = g.inverse() @ world[held]
            rels = self._rank_by_room(a, b, self._sample_relative(a, b, region, n), world)
            return [world[a] @ rel @ grasp.inverse() for rel in rels if not self._overlaps(a, b, rel, world)]
        if held is not None and a == held and self._stays(b, held):
            grasp = g.inverse() @ world[held]
            return [world[b] @ rel.inverse() @ grasp.inverse() for rel in self._sample_relative(a, b, region, n)]
        return []

    def _stays(self, name: str, held: str | None) -> bool:
        o = self.view.objects[self.view.index(name)]
        return o.role != ROBOT and name != held

    def _overlaps(self, a: str, b: str, rel: Pose, world: dict[str, Pose]) -> bool:
        """Would ``b`` at ``rel`` (in ``a``'s frame) overlap a body of its own type? (skips hopeless IK)"""
        ob = self.view.objects[self.view.index(b)]
        p = (world[a] @ rel).position
        for o in self.view.objects:
            if o.type == ob.type and o.name != b and o.name in world:
                q = world[o.name].position
                if np.hypot(p[0] - q[0], p[1] - q[1]) < 2 * ob.radius - 1e-3 and abs(p[2] - q[2]) < 2 * ob.half_extents[2]:
                    return True
        return False

    def _rank_by_room(self, a: str, b: str, rels: list[Pose], world: dict[str, Pose]) -> list[Pose]:
        """Placements of ``b`` relative to ``a``, sorted by the room each leaves for one more ``b``-type body.

        Room = how many of the other candidate spots stay free (two radii from every body of
        that type already there and from the candidate); ties go to the spot farthest from the
        bodies already placed.
        """
        ob = self.view.objects[self.view.index(b)]
        ta_inv = world[a].inverse()
        occupied = np.array([(ta_inv @ world[o.name]).position for o in self.view.objects
                             if o.type == ob.type and o.name != b and o.name in world]).reshape(-1, 3)
        cand = np.array([r.position for r in rels])
        clear, tall = 2.0 * ob.radius, 2.0 * ob.half_extents[2]
        scores = []
        for c in cand:
            taken = np.vstack([occupied, c[None]])
            d = np.linalg.norm(cand[:, None, :2] - taken[None, :, :2], axis=-1)
            blocked = ((d < clear) & (np.abs(cand[:, None, 2] - taken[None, :, 2]) < tall)).any(axis=1)
            gap = np.linalg.norm(occupied[:, :2] - c[None, :2], axis=-1).min() if len(occupied) else np.inf
            scores.append((int((~blocked).sum()), float(gap)))
        order = sorted(range(len(rels)), key=lambda i: (-scores[i][0], -scores[i][1], i))
        return [rels[i] for i in order]

    def _leave_targets(self, state: WorldState) -> list[Pose]:
        g = self._links(state)[self.gripper]
        out = []
        for _ in range(self.cfg.candidates):
            d = np.array([self.rng.uniform(-0.08, 0.08), self.rng.uniform(-0.08, 0.08), self.rng.uniform(0.03, 0.15)])
            out.append(Pose(tuple(np.array(g.position) + d), g.quaternion))
        return out
