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
within the budget. When a refined step leaves the world where the *next* step's preconditions do
not hold (the learned effects missed a side effect), refinement stops and reports the
divergence, so the solver can replan from the abstraction of the real state. Every motion comes
from the backend's motion planner.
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
    placements: int = 16
    """Best-ranked placements tried per sample round (each in ``spins`` turns if symmetric)."""
    spins: int = 12
    ik_restarts: int = 10
    """IK restarts per candidate pose: many candidates are tried, so each gets a short search."""
    motion_timeout: float = 3.0
    motion_attempts: int = 1
    """One short OMPL attempt per candidate: another sampled pose is usually cheaper than a
    hard query (the refiner has many candidates; a demonstrator has one target)."""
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
        self.divergence: tuple[int, list[Segment], WorldState] | None = None

    # ------------------------------------------------------------------ search
    def refine(self, plan: list, start: WorldState, deadline: float | None = None) -> list[Segment] | None:
        """Segments (one per step) realising ``plan`` from ``start``, or None (also at ``deadline``)."""
        self._deadline = deadline if deadline is not None else self.cfg.deadline
        self.divergence = None
        n = len(plan)
        states = [start]
        segments: list[Segment] = []
        tries = [0] * n
        budget = self.cfg.samples_per_plan_step * n
        later = self._needed_later(plan)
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
            seg = self._attempt(plan[i], states[i], later[i])
            if seg is None:
                continue
            if i + 1 < n and not self.rest_applicable(plan[i + 1:], seg.states[-1]):
                # the world moved on differently from the model (driving to one can leaves the
                # model believing another is still in reach, which a later step relies on):
                # resampling cannot mend a wrong prediction, so stop here and let the solver
                # replan from what is really there
                self.divergence = (sum(len(x.states) for x in segments) + len(seg.states), segments + [seg],
                                   seg.states[-1])
                self.stats.fail("next step's preconditions false in the refined state")
                return None
            segments.append(seg)
            states.append(seg.states[-1])
            i += 1
        return segments

    def _out_of_time(self) -> bool:
        deadline = getattr(self, "_deadline", self.cfg.deadline)
        return deadline is not None and time.monotonic() > deadline

    def _links(self, state: WorldState) -> dict[str, Pose]:
        return self.backend.forward_kinematics(np.array(state.joints))

    def rest_applicable(self, steps: list, state: WorldState) -> bool:
        """Is the rest of the plan applicable, step after step, from the learned abstraction of
        ``state``? (Not only the next step: a drive that leaves a can out of reach breaks the
        pick three steps later, and refining the steps in between would be wasted.)"""
        atoms = set(self.view.abstract(state, self._links(state)))
        body = {v: k for k, v in self.view.pddl_names().items()}

        def named(xs):
            return {(a.predicate.name, tuple(body[o.name] for o in a.objects)) for a in xs}

        for step in steps:
            if not named(step.preconditions) <= atoms:
                return False
            atoms = (atoms - named(step.delete_effects)) | named(step.add_effects)
        return True

    def _named(self, atoms) -> set:
        body = {v: k for k, v in self.view.pddl_names().items()}
        return {(a.predicate.name, tuple(body[o.name] for o in a.objects)) for a in atoms}

    def _needed_later(self, plan: list) -> list[set]:
        """Per step, the atoms later steps rely on that no step in between establishes."""
        out: list[set] = [set() for _ in plan]
        need: set = set()
        for i in range(len(plan) - 1, -1, -1):
            out[i] = set(need)
            need = (need - self._named(plan[i].add_effects)) | self._named(plan[i].preconditions)
        return out

    def accepted(self, step, state: WorldState, keep: set = frozenset()) -> bool:
        """The step's add effects hold, none of its deletes, and ``keep`` (atoms later steps
        rely on, true before the step) still holds."""
        atoms = self.view.abstract(state, self._links(state))
        return (self._named(step.add_effects) | set(keep)) <= atoms and not (self._named(step.delete_effects) & atoms)

    # ------------------------------------------------------------------ one try
    def _attempt(self, step, state: WorldState, later: set = frozenset()) -> Segment | None:
        self.backend.set_state(state)
        # what the model predicts a drive leaves alone and a later step needs must survive it (a
        # drive to the table that loses the can from reach would break the pick after it). Only
        # for drives: an arm move carrying a can off its table changes relations the model keeps
        # in separate steps, and a junk tail of a forbid-iterative plan may still name them.
        keep = (later & self.view.abstract(state, self._links(state))) - self._named(step.delete_effects)
        try:
            kind, target = self._plan_step(step, state, keep)
            if kind != "drive":
                keep = set()
            if kind == "grasp":
                self.backend.grasp(self.gripper, target)
                seg = self._snapshot()
            elif kind == "release":
                self.backend.release(self.gripper)
                seg = self._snapshot()
            else:
                seg = None
                for pose in target:
                    if self._out_of_time():
                        return None
                    if not self._predicted(step, state, pose, kind, keep):
                        continue
                    seg = self._drive(pose) if kind == "drive" else self._move(pose)
                    if seg is not None and self.accepted(step, seg.states[-1], keep):
                        return seg
                    self.backend.set_state(state)
                self.stats.fail("no sampled pose realised the step")
                return None
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        if not self.accepted(step, seg.states[-1], keep):
            self.stats.fail("abstraction after the step misses its effects")
            return None
        return seg

    def _predicted(self, step, state: WorldState, pose: Pose, kind: str, keep: set = frozenset()) -> bool:
        """Would the step's effects on the moved bodies hold with the gripper (or base) at ``pose``?

        The paper's interpreter for an action is the intersection of its effect relations'
        regions; sampling one region and checking the others on the predicted poses (no IK, no
        motion) keeps only candidates in that intersection.
        """
        links = dict(self._links(state))
        held = state.held.get(self.gripper)
        poses = dict(state.poses)
        grasp = links[self.gripper].inverse() @ poses[held] if held else None
        if kind == "drive":
            base = next(n for n in links if n != self.gripper and n in self.view.vocabulary.index)
            arm = links[base].inverse() @ links[self.gripper]
            links[base] = pose
            links[self.gripper] = pose @ arm
        else:
            links[self.gripper] = pose
        if held:
            poses[held] = links[self.gripper] @ grasp
        moved = {n for n in links if n in self.view.vocabulary.index} | ({held} if held else set())
        atoms = self.view.abstract(WorldState(poses, state.joints, state.held), links)
        body = {v: k for k, v in self.view.pddl_names().items()}

        def relevant(a):
            return {body[o.name] for o in a.objects} & moved

        add = {(a.predicate.name, tuple(body[o.name] for o in a.objects)) for a in step.add_effects if relevant(a)}
        dele = {(a.predicate.name, tuple(body[o.name] for o in a.objects)) for a in step.delete_effects
                if relevant(a)}
        kept = {a for a in keep if set(a[1]) & moved}
        return (add | kept) <= atoms and not (dele & atoms)

    def _snapshot(self) -> Segment:
        s = self.backend.get_state()
        return Segment([s], [self._links(s)])

    def _move(self, gripper_pose: Pose) -> Segment | None:
        """The gripper to ``gripper_pose`` with the arm only (a mobile base stays where it is)."""
        b = self.backend
        q0 = np.array(b.get_state().joints)
        seed = int(self.rng.integers(0, 2**31 - 1))
        arm = tuple(b.arm_joints)
        try:
            q = b.inverse_kinematics(self.gripper, gripper_pose, q_seed=q0,
                                     config=IKConfig(seed=seed, restarts=self.cfg.ik_restarts, active_joints=arm))
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        return self._follow(q, arm, seed)

    def _drive(self, base_pose: Pose) -> Segment | None:
        """The mobile base to ``base_pose`` (x, y, yaw), the arm keeping its configuration."""
        b = self.backend
        names = list(b.joint_names)
        base = tuple(n for n in names if n not in b.arm_joints)
        if len(base) != 3:
            self.stats.fail("robot has no planar base")
            return None
        q = np.array(b.get_state().joints, dtype=float)
        yaw = float(np.arctan2(2 * (base_pose.quaternion[3] * base_pose.quaternion[2]),
                               1 - 2 * base_pose.quaternion[2] ** 2))
        lo, hi = b.joint_limits
        for name, value in zip(base, (base_pose.position[0], base_pose.position[1], yaw)):
            i = names.index(name)
            if not lo[i] <= value <= hi[i]:
                self.stats.fail("base pose outside the joint limits")
                return None
            q[i] = value
        if b.config_collides(q):
            self.stats.fail("base pose in collision")
            return None
        return self._follow(q, base, int(self.rng.integers(0, 2**31 - 1)))

    def _follow(self, q: np.ndarray, active: tuple[str, ...], seed: int) -> Segment | None:
        b = self.backend
        try:
            path = b.plan_motion(q, config=MotionConfig(seed=seed, timeout=self.cfg.motion_timeout,
                                                        attempts=self.cfg.motion_attempts, active_joints=active))
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        states = b.path_states(path)[1:] or [b.get_state()]
        b.move_to(path[-1])
        return Segment(states, [self._links(s) for s in states])

    # ------------------------------------------------------------------ targets
    def _region_atom(self, name: str, a: str, b: str):
        """The learned region of relation ``name`` between bodies ``a`` and ``b`` (None for ``_0``/free)."""
        if name.startswith("free_") or name.endswith("_0"):
            return None
        objs = self.view.objects
        types = (objs[self.view.index(a)].type, objs[self.view.index(b)].type)
        k = int(name.rsplit("_", 1)[1])
        regions = self.view.model.regions.get(types, ())
        if not (1 <= k <= len(regions)) or relation_name(types, k) != name:
            return None
        return regions[k - 1]

    def _plan_step(self, step, state: WorldState, keep: set = frozenset()):
        """What the step does: grasp, release, a drive or an arm move, with candidate targets.

        Candidates come from every region the step must reach (and, for a drive, every base
        region it must keep, such as "the can is still in reach"), interleaved so that each
        region's samples are tried early; :meth:`_predicted` keeps those in the intersection.
        """
        held = state.held.get(self.gripper)
        body = {v: k for k, v in self.view.pddl_names().items()}
        region_atoms = []
        for atom in sorted(step.add_effects, key=lambda a: a.pddl()):
            if len(atom.objects) != 2:
                continue
            a, b = (body[o.name] for o in atom.objects)
            region = self._region_atom(atom.predicate.name, a, b)
            if region is None:
                continue
            if a == self.gripper and region.channel == 1 and held is None:
                return "grasp", b
            if a == self.gripper and region.channel == 0 and held == b:
                return "release", b
            region_atoms.append((a, b, region))
        drives = [(a, b, r) for a, b, r in region_atoms if self._is_base(a) and b not in (self.gripper, held)]
        if drives:
            for name, args in sorted(keep):
                if len(args) != 2:
                    continue
                a, b = args
                if self._is_base(a) and b not in (self.gripper, held):
                    region = self._region_atom(name, a, b)
                    if region is not None and (a, b, region) not in drives:
                        drives.append((a, b, region))
            poses = _interleave([self._base_targets(a, b, r, state) for a, b, r in drives])
            if poses:
                return "drive", poses
        moves = [self._region_targets(a, b, r, state, held) for a, b, r in region_atoms
                 if not (self._is_base(a) and b not in (self.gripper, held))]
        if region_atoms:  # the step must reach a region (no usable sample: an empty list)
            return "move", _interleave(moves)
        return "move", self._leave_targets(state)

    def _is_base(self, name: str) -> bool:
        o = self.view.objects[self.view.index(name)]
        return o.role == ROBOT and name != self.gripper

    def _base_targets(self, a: str, b: str, region, state: WorldState) -> list[Pose]:
        """Base poses putting ``b`` in the base's region (the arm keeps its configuration)."""
        world = {**state.poses, **{f.name: f.pose for f in self.view.scene.fixed}}
        return [world[b] @ rel.inverse() for rel in self._sample_relative(a, b, region, self.cfg.candidates)]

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
        if self._is_base(a) and b == self.gripper:  # e.g. the arm tucked relative to the base
            return [world[a] @ rel for rel in self._sample_relative(a, b, region, n)]
        if self._is_base(a) and held is not None and b == held:  # the held object carried relative to the base
            grasp = g.inverse() @ world[held]
            return [world[a] @ rel @ grasp.inverse() for rel in self._spins(b, self._sample_relative(a, b, region, n))]
        if a == self.gripper and b != held:
            return [world[b] @ rel.inverse() for rel in self._sample_relative(a, b, region, n)][: self.cfg.candidates]
        if held is not None and b == held and self._stays(a, held):
            grasp = g.inverse() @ world[held]
            rels = self._rank_by_room(a, b, region, self._sample_relative(a, b, region, 8 * n), world)
            rels = [rel for rel in rels if not self._overlaps(a, b, rel, world)][: self.cfg.placements]
            return [world[a] @ rel @ grasp.inverse() for rel in self._spins(b, rels)]
        if held is not None and a == held and self._stays(b, held):
            grasp = g.inverse() @ world[held]
            return [world[b] @ rel.inverse() @ grasp.inverse() for rel in self._sample_relative(a, b, region, n)]
        return []

    def _stays(self, name: str, held: str | None) -> bool:
        o = self.view.objects[self.view.index(name)]
        return o.role != ROBOT and name != held

    def _spins(self, b: str, rels: list[Pose]) -> list[Pose]:
        """Each placement turned about ``b``'s symmetry axis (a can looks the same at any turn, but
        the hand holding it does not: in a full box only some turns leave room for the fingers)."""
        ob = self.view.objects[self.view.index(b)]
        if ob.symmetry_axis is None:
            return rels
        n = ob.symmetry_order or self.cfg.spins
        axis = np.zeros(3)
        axis["xyz".index(ob.symmetry_axis)] = 1.0
        turns = [Pose((0, 0, 0), tuple(np.append(axis * np.sin(np.pi * k / n), np.cos(np.pi * k / n))))
                 for k in range(n)]
        return [rel @ t for rel in rels for t in turns]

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

    def _rank_by_room(self, a: str, b: str, region, rels: list[Pose], world: dict[str, Pose]) -> list[Pose]:
        """Placements of ``b`` relative to ``a``, most room left for further ``b``-type bodies first.

        Room = how many more bodies fit after the placement: the region's own samples (probes)
        farther than two radii from every body already there and from the candidate, packed
        greedily from the region's rim inwards. Ties go to candidates nearer the rim.
        """
        ob = self.view.objects[self.view.index(b)]
        ta_inv = world[a].inverse()
        occupied = np.array([(ta_inv @ world[o.name]).position for o in self.view.objects
                             if o.type == ob.type and o.name != b and o.name in world]).reshape(-1, 3)
        probes = np.array([r.position for r in self._sample_relative(a, b, region, 192)])
        centre = probes.mean(axis=0)
        probes = probes[np.argsort(-np.linalg.norm(probes[:, :2] - centre[:2], axis=1))]
        clear, tall = 2.0 * ob.radius, 2.0 * ob.half_extents[2]

        def apart(p, q):  # (P,), True where p[i] and q do not overlap
            return (np.linalg.norm(p[:, :2] - q[None, :2], axis=1) >= clear) | (np.abs(p[:, 2] - q[2]) >= tall)

        base_free = np.ones(len(probes), dtype=bool)
        for o in occupied:
            base_free &= apart(probes, o)
        scores = []
        for r in rels:
            c = np.array(r.position)
            free = base_free & apart(probes, c)
            count = 0
            for i in np.flatnonzero(free):
                if free[i]:
                    count += 1
                    free &= apart(probes, probes[i])
            scores.append((count, float(np.linalg.norm(c[:2] - centre[:2]))))
        order = sorted(range(len(rels)), key=lambda i: (-scores[i][0], -scores[i][1], i))
        return [rels[i] for i in order]

    def _leave_targets(self, state: WorldState) -> list[Pose]:
        g = self._links(state)[self.gripper]
        out = []
        for _ in range(self.cfg.candidates):
            d = np.array([self.rng.uniform(-0.08, 0.08), self.rng.uniform(-0.08, 0.08), self.rng.uniform(0.03, 0.15)])
            out.append(Pose(tuple(np.array(g.position) + d), g.quaternion))
        return out


def _interleave(lists: list[list]) -> list:
    """Round-robin merge: the first of each list, then the second of each, ..."""
    out = []
    for i in range(max((len(x) for x in lists), default=0)):
        out += [x[i] for x in lists if i < len(x)]
    return out
