"""Grasps: attach the body, first moving the hand to a grasp pose, one that keeps what later steps need.

A learned grasp names the relation the hand ends in (``gripper_plank_11``: the centred grasp)
or, when the demonstrators grasped in one of many ways none of which was frequent enough to
be a region, only ``holding``: the hand's relation to the body stays what it was, the none
relation ``_0``, and the steps after it rely on that (a learned Keva "second leg beside the
first" placement needs the plank held in none of the grasp regions). The hand goes to a pose
sampled from the pair's holding regions, and each of those is a region, so such a grasp always
ended "in region 11": the rest of the plan no longer applied, the solver replanned release,
retreat and the same grasp from the same state, and a learned ``pi_tower_9`` solve spent 17
replans (3-5 s of Fast Downward each) in that loop until its timeout.

So candidate grasps are checked on the abstraction before any motion (the hand there, the body
held, one classifier pass): those keeping the step's kept relations come first. When no region
sample keeps them, copies of the samples slid sideways across the body (the hand's orientation
and depth kept) are drawn and those the classifiers put where the step must stay are tried: a
grasp off the centre, as the demonstrators' rare grasps were. The others come last (the old
behaviour: the divergence then replans from what the grasp gave).

Mixed into :class:`~lamp_pddl.solve.refine.Refiner` (uses ``backend``, ``view``, ``gripper``,
``cfg``, ``rng``, ``stats``, ``_links``, ``_move``, ``_snapshot``, ``_grasp_targets`` and
``_out_of_time``).
"""
from __future__ import annotations

import numpy as np

from lamp_pddl.errors import GraspError
from lamp_pddl.geometry import Pose, quat_to_matrix
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.motions import Segment

DISPLACED_PER_SAMPLE = 4
"""Displaced copies drawn per holding-region sample when none of the samples keeps the step's relations."""


class Grasping:
    def _grasp(self, step, state: WorldState, obj: str, keep: set = frozenset()) -> Segment | None:
        """Attach ``obj``, first moving to a learned grasp pose if the gripper is not at one.

        ``keep``: abstraction atoms the grasp must leave true (what later steps need and the step
        does not delete); only those of the hand and ``obj`` can change. The grasp poses the
        demos held the object in are the pair's holding regions, so the gripper moves to one, one
        that keeps them first (see the module docstring)."""
        keep = {a for a in keep if a[1] == (self.gripper, obj)}
        direct = False
        try:
            self.backend.grasp(self.gripper, obj)
            here = self._snapshot()
            if not keep or keep <= self.view.abstract(here.states[-1], here.links[-1]):
                return here
            direct = True  # it grasps, but loses what later steps need: after the poses that keep it
            self.backend.set_state(state)
        except GraspError:
            pass
        poses = self._grasp_targets(step, obj, state)
        rest: list[Pose] = []
        if keep:
            poses, rest = self._keeping_grasps(poses, state, obj, keep)
        for pose in [*poses, *([None] if direct else []), *rest]:
            if self._out_of_time():
                return None
            if pose is None:
                self.backend.grasp(self.gripper, obj)
                return self._snapshot()
            seg = self._move(pose)
            if seg is not None:
                try:
                    self.backend.grasp(self.gripper, obj)
                    end = self._snapshot()
                    return Segment(seg.states + end.states, seg.links + end.links)
                except GraspError as exc:
                    self.stats.fail(type(exc).__name__)
            self.backend.set_state(state)
        self.stats.fail("no grasp pose reached")
        return None

    def _keeping_grasps(self, poses: list[Pose], state: WorldState, obj: str, keep: set
                        ) -> tuple[list[Pose], list[Pose]]:
        """``(keeping, others)``: the grasp ``poses`` whose predicted abstraction (the hand
        there, ``obj`` held where it stands) has ``keep``, in order, then the others. If none
        does, the keeping ones are those of the poses' sideways copies (:meth:`_displaced`) that do."""
        keeps = self._grasps_keep(poses, state, obj, keep)
        keeping = [p for p, k in zip(poses, keeps) if k]
        others = [p for p, k in zip(poses, keeps) if not k]
        if not keeping and poses:
            displaced = self._displaced(poses, state, obj)
            keeping = [p for p, k in zip(displaced, self._grasps_keep(displaced, state, obj, keep)) if k]
        return keeping, others

    def _grasps_keep(self, poses: list[Pose], state: WorldState, obj: str, keep: set) -> list[bool]:
        links = self._links(state)
        held = WorldState(state.poses, state.joints, {**state.held, self.gripper: obj})
        worlds = [(held, {**links, self.gripper: p}) for p in poses]
        return [keep <= atoms for atoms in self.view.abstract_many(worlds)] if worlds else []

    def _displaced(self, poses: list[Pose], state: WorldState, obj: str) -> list[Pose]:
        """Copies of the grasp ``poses`` slid across ``obj``: the hand keeps its orientation and
        its depth along its approach axis and moves sideways by an offset drawn uniformly within
        the body's extents, kept where the approach line still meets the body. Grasps the
        holding regions do not cover, as the demonstrators' rare ones."""
        shape = self.view.scene.body(obj).shape
        world = state.poses[obj]
        half = np.asarray(shape.half_extents, float)
        local = [world.inverse() @ pose for pose in poses]  # the hand in the body's frame
        if not local:
            return []
        pos = np.array([p.position for p in local])  # (P, 3)
        approach = quat_to_matrix(np.array([p.quaternion for p in local]))[:, :, 2]  # (P, 3)
        d = self.rng.uniform(-half, half, size=(len(local), DISPLACED_PER_SAMPLE, 3))
        d -= np.einsum("pkj,pj->pk", d, approach)[..., None] * approach[:, None, :]  # sideways only
        slid = pos[:, None, :] + d  # (P, K, 3)
        depth = np.linspace(-1.0, 1.0, 21) * float(np.linalg.norm(half))
        line = slid[:, :, None, :] + depth[None, None, :, None] * approach[:, None, None, :]
        meets = shape.contains(line.reshape(-1, 3)).reshape(line.shape[:3]).any(axis=2)  # (P, K)
        return [world @ Pose(tuple(slid[i, k]), local[i].quaternion)
                for i, k in zip(*np.nonzero(meets))]
