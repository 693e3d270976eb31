"""Refinement: a task plan of learned actions -> a recorded, collision-free robot trajectory.

For each plan step (paper App. F, STAMP-style):

* an added gripper relation that **changes the grasp channel** (or an added / deleted
  ``holding`` relation) is a grasp or a release: the backend attaches or releases (a release
  must be supported); a grasp from where the gripper is not at a grasp pose first moves it to
  one sampled from the pair's holding regions, one keeping what later steps need of the hand's
  relation to the body first (:mod:`lamp_pddl.solve.grasps`);
* otherwise an added **region relation** between a body the robot moves (the gripper, or the
  object it holds) and a body that stays put is the target: relative poses are sampled from
  the region's mixture, composed with the reference body's current pose (keeping the grasp
  transform while holding), solved by IK and reached by a planned motion. Candidate placements
  are tried in order of the room they leave in the region for further objects of that type
  (the paper's free-volume idea), so a box is filled from its sides, not its centre;
* a step that only *leaves* regions (adds ``_0`` relations) moves the gripper to sampled nearby
  poses, lifted off the support, until it is out of them;
* on a mobile robot, a drive followed by an arm move tries first the base poses from which the
  arm reaches that move's targets, and an arm move whose targets the arm cannot reach from
  where the base stands drives the base first, to where whole-body IK (seeded from the learned
  base-object region) puts it, then moves the arm (:mod:`lamp_pddl.solve.reach`).

A step is accepted when the learned abstraction of the new state contains the step's add effects and
none of its delete effects (:mod:`lamp_pddl.solve.acceptance`). Each step gets ``samples_per_step``
tries; when they run out the refiner backtracks to the previous step's next sample; ``None`` means
the plan has no refinement within the budget. A step whose tries are all used while bodies earlier
steps moved stand close to what it handles first offers the same steps in another order, for the
solver to refine from there (:mod:`lamp_pddl.solve.crowding`). When a refined step leaves the world
where the *rest of the plan* no longer applies (the learned effects missed a side effect), the step
is sampled again up to ``divergence_retries`` times (another base pose of a whole-body reach may
keep it); then refinement stops and reports the divergence, so the solver can replan from the
abstraction of the real state. A drive must keep what later steps need from the base; when no base
pose does and what it loses lifts to a reset of the action (:mod:`lamp_pddl.solve.repair`), the
drive is taken and reported for the solver to repair the action and replan. Candidate targets come
from :mod:`lamp_pddl.solve.targets`. Every motion comes from the backend's motion planner.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from lamp_pddl.errors import BackendError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.abstraction import TaskView
from lamp_pddl.solve.acceptance import StepAcceptance
from lamp_pddl.solve.crowding import CrowdedPicks
from lamp_pddl.solve.goalposes import GoalPoses
from lamp_pddl.solve.grasps import Grasping
from lamp_pddl.solve.motions import Motions, Segment
from lamp_pddl.solve.parking import COLLIDED, ParkingCheck
from lamp_pddl.solve.predict import EffectPredictor
from lamp_pddl.solve.reach import MobileReach
from lamp_pddl.solve.regrasp import RegraspReach
from lamp_pddl.solve.sideeffects import SideEffects
from lamp_pddl.solve.targets import TargetSampler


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
    motion_clip_retry: float = 4.0
    """An attempt whose path clipped an obstacle is followed by one with edges checked this many
    times finer (:attr:`lamp_pddl.backend.MotionConfig.clip_retry`): another candidate pose
    would meet the same narrow passage."""
    base_reach_candidates: int = 16
    """Targets an arm move may try with a base drive first, when the arm alone reaches none."""
    lookahead_candidates: int = 24
    """Drive poses per try checked for reaching the next arm move (:mod:`~lamp_pddl.solve.reach`);
    also the window of an arm move's first targets within which those keeping what later steps
    need go first."""
    lookahead_scan: int = 48
    lookahead_targets: int = 3
    """Of the next move's targets (``lookahead_scan`` looked at), how many IK tries per drive pose."""
    lookahead_restarts: int = 2
    divergence_retries: int = 2
    """Fresh tries of a step whose result leaves the rest of the plan inapplicable, before the
    divergence goes to the solver to replan: where the base stands after a whole-body placement
    is a sample too, and another one often keeps what later steps need."""
    regrasp_cell: float = 0.01
    """Placements leaving the body within this (m) of each other share one regrasp check
    (:mod:`~lamp_pddl.solve.regrasp`)."""
    crowd_radius: float = 0.25
    """Bodies an earlier step moved to within this (m, centre to centre) of a body a failing step
    handles crowd it: the steps are tried in another order first (:mod:`~lamp_pddl.solve.crowding`).
    A mobile arm's elbow swings 0.2-0.3 m to the side of the hand: the Jenga stonehenge's legs
    stand 0.205 m from the supply block nearest them, which no palm grasp then reaches (0.2 m
    left that order to backtracking, and the solve timed out)."""
    max_reorders: int = 12
    """Other orders offered per solve at most."""
    goal_lift: float = 0.001
    """Height (m) above a goal pose at which a goal object is offered it (:mod:`~lamp_pddl.solve.goalposes`)."""
    deadline: float | None = None
    """``time.monotonic()`` after which refinement gives up (set by the solver)."""
    seed: int = 0


@dataclass
class RefineStats:
    samples: int = 0
    backtracks: int = 0
    failures: dict[str, int] = field(default_factory=dict)

    def fail(self, why: str) -> None:
        self.failures[why] = self.failures.get(why, 0) + 1


class Refiner(StepAcceptance, TargetSampler, GoalPoses, Grasping, Motions, MobileReach, RegraspReach, SideEffects,
              EffectPredictor, CrowdedPicks, ParkingCheck):
    def __init__(self, backend, view: TaskView, cfg: RefineConfig = RefineConfig(),
                 goal_poses: dict[str, Pose] | None = None):
        self.backend = backend
        self.view = view
        self.cfg = cfg
        self.stats = RefineStats()
        self.goal_poses = dict(goal_poses or {})
        """Goal object -> its pose in the task's goal configuration (:mod:`~lamp_pddl.solve.goalposes`)."""
        self._goal_offered: dict = {}
        self.rng = np.random.default_rng(cfg.seed)
        self._ahead_rng = np.random.default_rng([cfg.seed, 1])  # the regrasp look-ahead's own stream
        self.gripper = backend.grippers[0]
        self.divergence: tuple[int, list[Segment], WorldState] | None = None
        self.observed: tuple | None = None
        """(plan step, lifted lost atoms) of the drive that diverged, when it lost relations
        later steps needed (see :meth:`_drive_losing`)."""
        self.first_failed = False
        """The last refinement failed at its first step, every try of it failing for its own
        sake (not out of time, and no later step reached)."""
        self.at = (0, 0)
        """(index, plan length) of the step being refined, for a progress display."""
        self.furthest = 0
        """The furthest step the last refinement reached (steps before it were refined at least once)."""
        self.reorder: tuple[int, list, list[Segment], WorldState] | None = None
        """``(p, steps, segments, state)``: the last refinement stopped to offer ``plan[p:]`` in
        another order (``steps``), to be refined from ``state`` after the refined ``segments``
        of ``plan[:p]`` (:mod:`~lamp_pddl.solve.crowding`)."""
        self._reordered: set = set()
        self.blocked = None
        """The plan step that cannot follow its predecessor (:mod:`lamp_pddl.solve.blocked`):
        every try of the predecessor had samples with its own effects, none with this step's;
        or a drive no base pose realises from any state (:mod:`~lamp_pddl.solve.parking`)."""
        self._samples_nothing = False
        """Whether the try just made had nothing to sample (a release)."""
        self._parked_out, self._unparkable = {}, False
        """Drives whose every base pose met the scenery (:mod:`~lamp_pddl.solve.parking`)."""
        self._then = [0, 0]
        """Candidates of the current try with their own predicted effects, and with the
        following release's too (see :meth:`_predicted_many`)."""
        self._body = {v: k for k, v in view.pddl_names().items()}
        """PDDL object name -> body name (plan steps name PDDL objects, abstractions bodies)."""

    # ------------------------------------------------------------------ search
    def refine(self, plan: list, start: WorldState, deadline: float | None = None,
               stall: float | None = None, end_check=None) -> list[Segment] | None:
        """Segments (one per step) realising ``plan`` from ``start``, or None: at ``deadline``, or
        when ``stall`` seconds pass without the refinement reaching a step it had not reached.

        Why a stall limit rather than a time share per plan: a long plan that keeps advancing
        (a 16-can Cafe plan has 130 steps) would be cut off mid-way by a fixed share and its
        successor would resample the same prefix; a plan stuck on one step is dropped as soon.

        ``end_check(state)``, if given, judges the refined end: a list of
        :class:`~lamp_pddl.task.GoalGap` (empty: accepted). A refined plan can hold every
        learned relation of the goal and still miss it geometrically (a Keva pi's second leg
        "beside the first" on the mirrored side, the cross then over both): the search backs up
        to the step that last moved a body the gaps name (:func:`backjump_step`) and samples on
        from there. A plan that cannot mend a gap (it never moves the bodies) fails at once."""
        self._deadline = deadline if deadline is not None else self.cfg.deadline
        self._stall, self._progress_at = stall, time.monotonic()
        furthest = self.furthest = 0
        self.divergence = None
        self.observed = None
        self.blocked = None
        self.reorder = None
        self._goal_offered = {}
        self.first_failed = False
        n = len(plan)
        states = [start]
        segments: list[Segment] = []
        tries = [0] * n
        diverged = [0] * n
        blocked = [0] * n
        budget = self.cfg.samples_per_plan_step * n
        later = self._needed_later(plan)
        i = 0
        while True:
            if i == n:  # the end (a replan from a state the model deems done starts there)
                gaps = end_check(states[-1]) if end_check is not None else None
                if not gaps:
                    return segments
                self.stats.fail("goal missed geometrically in the refined final state")
                back = backjump_step(gaps, states)
                if back is None:  # no sample of these steps can mend it
                    return None
                for j in range(back + 1, n):
                    tries[j] = diverged[j] = blocked[j] = 0
                del states[back + 1:], segments[back:]
                self.stats.backtracks += 1
                i = back
                continue
            if self._out_of_time() or budget <= 0:
                return None
            budget -= 1
            if tries[i] >= self.cfg.samples_per_step:
                if blocked[i] == tries[i] and i + 1 < n:
                    # no sample failed for its own sake: the next step is what cannot follow
                    self.blocked = plan[i + 1]
                    self.divergence = (sum(len(x.states) for x in segments), list(segments), states[i])
                    return None
                order = self._reorder(plan, i, states) if i > 0 and not self._out_of_time() else None
                if order is not None:  # crowded by bodies moved there first: another order first
                    self.reorder = (order[0], order[1], list(segments[:order[0]]), states[order[0]])
                    return None
                tries[i] = diverged[i] = blocked[i] = 0
                if i == 0:
                    self.first_failed = furthest == 0
                    return None
                self.stats.backtracks += 1
                i -= 1
                states.pop()
                segments.pop()
                continue
            tries[i] += 1
            self.stats.samples += 1
            self.at = (i, n)
            self._then = [0, 0]
            self._samples_nothing = self._unparkable = False
            seg = self._attempt(plan[i], states[i], later[i],
                                self._release_adds(plan[i + 1], states[i]) if i + 1 < n else None,
                                self._look_ahead(plan, i, states[i]), self._regrasp_after(plan, i, states[i]))
            if seg is None and self._unparkable:  # no base pose can realise it, from any state
                self.blocked = plan[i]
                self.divergence = (sum(len(x.states) for x in segments), list(segments), states[i])
                return None
            if seg is None:
                blocked[i] += self._then[0] > 0 and self._then[1] == 0
                if self._samples_nothing:  # a failed release fails alike on every try: back up now
                    tries[i] = self.cfg.samples_per_step
                continue
            if i + 1 < n and not self.rest_applicable(plan[i + 1:], seg.states[-1]):
                # the world moved on differently from the model (driving to one can leaves the
                # model believing another is still in reach, which a later step relies on).
                # Another sample of the step may not (the base parked elsewhere by a whole-body
                # placement), so the step is tried again a few times; a drive that showed a
                # side effect for the solver to repair (``observed``) or a step that keeps
                # diverging goes to the solver, to replan from what is really there
                self.stats.fail("next step's preconditions false in the refined state")
                if self.observed is None and diverged[i] < self.cfg.divergence_retries \
                        and tries[i] < self.cfg.samples_per_step:
                    diverged[i] += 1
                    continue
                if self.observed is None:
                    self.observed = self._hand_left(plan[i], states[i], seg, later[i])
                self.divergence = (sum(len(x.states) for x in segments) + len(seg.states), segments + [seg],
                                   seg.states[-1])
                return None
            self.observed = None  # what the step lost was not needed after all
            segments.append(seg)
            states.append(seg.states[-1])
            i += 1
            if i > furthest:
                furthest, self._progress_at = i, time.monotonic()
                self.furthest = furthest

    def _out_of_time(self) -> bool:
        deadline, now = getattr(self, "_deadline", self.cfg.deadline), time.monotonic()
        stall = getattr(self, "_stall", None)
        return (deadline is not None and now > deadline) or (stall is not None and now - self._progress_at > stall)

    def _links(self, state: WorldState) -> dict[str, Pose]:
        return self.backend.forward_kinematics(np.array(state.joints))

    # ------------------------------------------------------------------ one try
    def _attempt(self, step, state: WorldState, later: set = frozenset(), then: set | None = None,
                 after=None, regrasp=None) -> Segment | None:
        """One try at ``step``; ``then``: what a release right after it must add (see
        :meth:`_predicted_many`); ``after``: the later step a drive looks ahead to
        (:meth:`~lamp_pddl.solve.reach.MobileReach._look_ahead`); ``regrasp``: the later grasp of
        the body a placement puts down (:mod:`~lamp_pddl.solve.regrasp`)."""
        self.backend.set_state(state)
        # what the model predicts a drive leaves alone and a later step needs must survive it (a
        # drive to the table that loses the can from reach would break the pick after it). Only
        # for drives: an arm move carrying a can off its table changes relations the model keeps
        # in separate steps, and a junk tail of a forbid-iterative plan may still name them.
        keep = (later & self.view.abstract(state, self._links(state))) - self._named(step.delete_effects)
        held = state.held.get(self.gripper)
        keep = self._carried_aside(keep, held)
        # a whole-body reach drives the base too: it must keep where the base stands relative to
        # other bodies, if a later step relies on it (the glass placed at the dining table, then
        # released there: the release needs the base still at the table), and what the model
        # says is not near the base ("no can in reach", which the next approach relies on)
        base_keep = {a for a in keep if self._is_base(a[1][0]) and (
            len(a[1]) == 1 or (len(a[1]) == 2 and a[1][1] not in (self.gripper, held)))}
        try:
            kind, target = self._plan_step(step, state, keep, goal_first=self._goal_offer(step, state))
            # an arm move need not keep them (see above), but a pose that does is tried first:
            # an approach to the can that leaves the hand "at the table" spares the grasp after
            # it, which needs that, a replan (Cafe: every sample of one approach lost it)
            prefer = keep if kind == "move" else set()
            grasp_keep = keep if kind == "grasp" else set()  # the hand's relation to what it grasps
            if kind != "drive":
                keep = set()
            if kind == "grasp":
                seg = self._grasp(step, state, target, grasp_keep)
                if seg is None:
                    return None
            elif kind == "release":
                self._samples_nothing = True
                self.backend.release(self.gripper)
                seg = self._snapshot()
            else:
                seg = None
                poses = self._ordered(step, state, target, kind, keep, then, after, prefer)
                if kind == "move" and regrasp is not None:
                    poses = self._regrasp_first(poses, state, regrasp)
                collided, tried = self.stats.failures.get(COLLIDED, 0), 0
                for tried, pose in enumerate(poses, start=1):
                    if self._out_of_time():
                        return None
                    seg = self._drive(pose) if kind == "drive" else self._move(pose)
                    if seg is not None and self.accepted(step, seg.states[-1], keep):
                        return seg
                    self.backend.set_state(state)
                if kind == "drive" and not self._keeps_base_region(keep, held):
                    collided = self.stats.failures.get(COLLIDED, 0) - collided
                    self._unparkable = self._parked_out_now(step, tried, collided)
                if kind == "move" and self._base_joints():
                    # keeping where the base stands first; else anywhere (the rest-of-plan
                    # check then replans from what the world is, as before)
                    seg = self._reach_with_base(step, state, target, base_keep, then, limit=4) if base_keep else None
                    seg = seg or self._reach_with_base(step, state, target, set(), then)
                    if seg is not None:
                        return seg
                if kind == "drive" and keep:
                    seg = self._drive_losing(step, state, target, keep, after)
                    if seg is not None:
                        return seg
                self.stats.fail("no sampled pose realised the step")
                return None
        except BackendError as exc:
            self.stats.fail(type(exc).__name__)
            return None
        if not self.accepted(step, seg.states[-1], keep):
            self.stats.fail("abstraction after the step misses its effects")
            return None
        return seg


def backjump_step(gaps, states: list[WorldState]) -> int | None:
    """The latest step worth sampling again when the refined end misses the goal: ``states[j]``
    is the state before step ``j``, ``states[-1]`` the end. For each gap the steps after the
    one that last moved its ``needed``-th latest-moved body cannot mend it (they leave those
    bodies where they are), so the search goes back to the earliest such step over all gaps;
    None when a gap names fewer moved bodies than it needs (this plan cannot mend it)."""
    back = None
    for gap in gaps:
        moved = []
        for body in gap.bodies:
            last = next((j for j in range(len(states) - 2, -1, -1)
                         if _moved(states[j].poses.get(body), states[j + 1].poses.get(body))), None)
            if last is not None:
                moved.append(last)
        if len(moved) < gap.needed:
            return None
        step = sorted(moved, reverse=True)[gap.needed - 1]
        back = step if back is None else min(back, step)
    return back


def _moved(before: Pose | None, after: Pose | None) -> bool:
    if before is None or after is None:
        return False
    return (float(np.max(np.abs(np.subtract(before.position, after.position)))) > 1e-6
            or float(np.max(np.abs(np.subtract(before.quaternion, after.quaternion)))) > 1e-6)
