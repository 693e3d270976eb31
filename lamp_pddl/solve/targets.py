"""Candidate targets of a plan step: which body goes where, sampled from the learned regions.

:class:`TargetSampler` is the half of the refiner that turns a ground action into a kind of
motion (grasp, release, drive, arm move) and candidate poses, best first: region samples
composed with the reference body's pose (the grasp transform kept while holding), spins of
symmetric held objects, placements ranked by the room they leave (:mod:`~lamp_pddl.solve.room`),
and "leave" targets for steps that only exit regions, and where a mobile base should stand to
reach a target. It
needs ``view``, ``cfg``, ``rng``, ``gripper``, ``backend``, ``_body``, ``_links``,
``_base_joints`` and ``_base_leave_targets`` from the class it is mixed into
(:class:`~lamp_pddl.solve.refine.Refiner`).
"""
from __future__ import annotations

import numpy as np

from lamp_pddl.geometry import Pose, matrix_to_quat, quat_angle
from lamp_pddl.learn.objects import MOVABLE, ROBOT
from lamp_pddl.learn.relations import relation_name
from lamp_pddl.learn.relposes import features_to_pose, symmetry_group, unfold_primary, vertical_in_frame
from lamp_pddl.scene import WorldState
from lamp_pddl.solve.room import RoomRanking


class TargetSampler(RoomRanking):
    def _region_atom(self, name: str, a: str, b: str):
        """The learned region of relation ``name`` between bodies ``a`` and ``b`` (None for ``_0``/free/holding)."""
        if name.startswith(("free_", "holding_")) or name.endswith("_0"):
            return None
        objs = self.view.objects
        types = (objs[self.view.index(a)].type, objs[self.view.index(b)].type)
        k = int(name.rsplit("_", 1)[1])
        regions = self.view.model.regions.get(types, ())
        if not (1 <= k <= len(regions)) or relation_name(types, k) != name:
            return None
        return regions[k - 1]

    def _plan_step(self, step, state: WorldState, keep: set = frozenset(), goal_first: bool = False):
        """What the step does: grasp, release, a drive or an arm move, with candidate targets.

        Candidates come from every region the step must reach (and, for a drive, every base
        region it must keep, such as "the can is still in reach"), interleaved so that each
        region's samples are tried early; :meth:`_predicted_many` keeps those in the intersection.
        ``goal_first``: a placement of a goal object tries its goal pose first (:mod:`~lamp_pddl.solve.goalposes`).
        """
        held = state.held.get(self.gripper)
        body = self._body
        for atom, kind in sorted([(a, "grasp") for a in step.add_effects] + [(a, "release") for a in step.delete_effects],
                                 key=lambda x: x[0].pddl()):
            if atom.predicate.name.startswith("holding_") and body[atom.objects[0].name] == self.gripper:
                b = body[atom.objects[1].name]
                if (kind == "grasp" and held is None) or (kind == "release" and held == b):
                    return kind, b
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
        leaves = not region_atoms and any(
            len(a.objects) == 2 and a.predicate.name.endswith("_0") and self._is_base(body[a.objects[0].name])
            and body[a.objects[1].name] not in (self.gripper, held) for a in step.add_effects)
        # a step that only makes room in a region of the base ("room in front for another
        # bowl") is the first bit of a drive in the demos: the base backs off a little, the bowl
        # just placed slides to the region's edge. Moving the arm cannot make that room, and a
        # whole-body reach doing it by accident loses the tucked arm the next drive needs
        nudges = bool(step.add_effects) and all(
            a.predicate.name.startswith("free_") and self._is_base(body[a.objects[0].name]) for a in step.add_effects)
        if nudges:
            return "drive", self._base_leave_targets(state, (0.05, 0.4), np.pi / 6)
        if drives or leaves:  # the base reaches a region, or leaves a surface
            kept = []
            for name, args in sorted(keep):
                if len(args) != 2:
                    continue
                a, b = args
                if self._is_base(a) and b not in (self.gripper, held):
                    region = self._region_atom(name, a, b)
                    if region is not None and (a, b, region) not in drives:
                        kept.append((a, b, region))
            poses = _interleave([self._base_targets(a, b, r, state) for a, b, r in drives + kept]
                                + ([self._base_leave_targets(state)] if leaves else []))
            if poses:
                return "drive", poses
        moves = [self._region_targets(a, b, r, state, held, goal_first) for a, b, r in region_atoms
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
        out, turns = [], self._symmetries(b)
        for rel in self._sample_relative(a, b, region, self.cfg.candidates):
            # every equivalent orientation of a symmetric b puts the base on another side of it
            # (a table's far side is as good as its near side); a planar base stays upright
            poses = [world[b] @ h @ rel.inverse() for h in turns]
            out += [q for q in poses if _upright(q)]
        return out

    def _sample_relative(self, a: str, b: str, region, n: int, rng=None, frame: Pose | None = None) -> list[Pose]:
        """``b``'s poses relative to ``a`` drawn from ``region``; ``frame``: ``a``'s world pose when
        ``a`` stays put and ``b`` is placed relative to it (a box's upright frames, see
        :func:`~lamp_pddl.learn.relposes.unfold_primary`)."""
        rng = self.rng if rng is None else rng
        oa, ob = self.view.objects[self.view.index(a)], self.view.objects[self.view.index(b)]
        pos, quat = features_to_pose(ob, region.sample(n, rng), rng)
        up = vertical_in_frame(np.array(frame.quaternion)) if frame is not None and oa.flip else None
        pos, quat = unfold_primary(oa, pos, quat, rng, up)
        return [Pose.normalized(p, q) for p, q in zip(pos, quat)]

    def _region_targets(self, a: str, b: str, region, state: WorldState, held: str | None,
                        goal_first: bool = False) -> list[Pose]:
        """Gripper poses realising ``b``'s pose relative to ``a`` in ``region``, best first."""
        links = self._links(state)
        world = {**state.poses, **links, **{f.name: f.pose for f in self.view.scene.fixed}}
        g = links[self.gripper]
        n = self.cfg.candidates
        if self._is_base(a) and b == self.gripper:  # e.g. the arm tucked relative to the base
            return [world[a] @ rel for rel in self._sample_relative(a, b, region, n)]
        if self._is_base(a) and held is not None and b == held:  # the held object carried relative to the base
            grasp = g.inverse() @ world[held]
            return self._placements(b, [world[a] @ rel for rel in self._sample_relative(a, b, region, n)], grasp, g)
        if a == self.gripper and b != held:
            turns = self._symmetries(b)
            return self._nearest_turn_first(self._tool_clear([[world[b] @ h @ rel.inverse() for h in turns]
                                                              for rel in self._sample_relative(a, b, region, n)],
                                                             world, (b, held)), g)
        if held is not None and b == held and self._stays(a, held):
            grasp = g.inverse() @ world[held]
            rels = self._rank_by_room(a, b, region, self._sample_relative(a, b, region, 8 * n, frame=world[a]), world)
            poses = [world[a] @ rel for rel in rels]
            inside = self._overlapping(b, poses, world)
            first = self._goal_candidates(b, a, world) if goal_first else []
            return self._placements(b, first, grasp, g) + \
                self._placements(b, [p for p, bad in zip(poses, inside) if not bad][: self.cfg.placements], grasp, g)
        if held is not None and a == held and self._stays(b, held):
            # b's frame in a sample is one of b's equivalent frames: each of them puts the held
            # body elsewhere around b (a leg on a cross plank's top, or under it). Those inside
            # another body are left out, as for placements relative to the held body: a Jenga
            # block "on top of" block 3 turned over is under it, where block 2 is, and every
            # candidate a flip-symmetric region gave there was in collision (40 of 40)
            grasp = g.inverse() @ world[held]
            turns = self._symmetries(b)
            poses = [world[b] @ h @ rel.inverse() for rel in self._sample_relative(a, b, region, n) for h in turns]
            inside = self._overlapping(a, poses, world)
            first = self._goal_candidates(a, b, world) if goal_first else []
            return self._placements(a, first, grasp, g) + \
                self._placements(a, [p for p, bad in zip(poses, inside) if not bad], grasp, g)
        return []

    def _grasp_targets(self, step, obj: str, state: WorldState) -> list[Pose]:
        """Gripper poses holding ``obj`` as the demos held it: samples of the step's own holding
        regions, or of every holding region of the gripper-``obj`` type pair if it names none."""
        named = [self._region_atom(a.predicate.name, *(self._body[o.name] for o in a.objects))
                 for a in sorted(step.add_effects, key=lambda a: a.pddl()) if len(a.objects) == 2
                 and self._body[a.objects[0].name] == self.gripper and self._body[a.objects[1].name] == obj]
        regions = [r for r in named if r is not None and r.channel == 1]
        if not regions:
            types = (self.view.objects[self.view.index(self.gripper)].type, self.view.objects[self.view.index(obj)].type)
            regions = [r for r in self.view.model.regions.get(types, ()) if r.channel == 1]
        world = {**state.poses, **{f.name: f.pose for f in self.view.scene.fixed}}
        n, g = self.cfg.candidates, self._links(state)[self.gripper]
        turns = self._symmetries(obj)
        per_region = [self._tool_clear([[world[obj] @ h @ rel.inverse() for h in turns]
                                        for rel in self._sample_relative(self.gripper, obj, r, n)], world, (obj,))
                      for r in regions]
        return self._nearest_turn_first(_interleave(per_region), g)

    def _tool_clear(self, groups: list[list[Pose]], world: dict[str, Pose], skip) -> list[list[Pose]]:
        """``groups`` of gripper poses without those whose tool point is inside a body other
        than ``skip`` (:meth:`~lamp_pddl.solve.room.RoomRanking._tool_inside`); empty groups go."""
        flat = [p for grp in groups for p in grp]
        inside = iter(self._tool_inside(flat, world, tuple(s for s in skip if s)))
        kept = [[p for p in grp if not next(inside)] for grp in groups]
        return [grp for grp in kept if grp]

    def _base_seed(self, state: WorldState, gripper_pose: Pose, step=None) -> np.ndarray:
        """Joints with the base where the demos stood relative to the body the hand brings or
        reaches (a learned base-body region of the right height: the can 85 cm in front at
        table height), so whole-body IK starts near a standing pose, not metres away. If
        ``step`` adds a relation of the base to that body, its region is the one sampled (a can
        put on the counter: where the demos stood putting cans there). If it adds a relation of
        the base to the hand (an arm pose: a learned Cafe placement ending with the arm stretched
        83 cm ahead, spread 3 cm), the base stands where that holds for ``gripper_pose``."""
        q = np.array(state.joints, dtype=float)
        links = self._links(state)
        base = next((n for n in links if n != self.gripper and n in self.view.vocabulary.index), None)
        arm = [self._region_atom(a.predicate.name, base, self.gripper) for a in (step.add_effects if step else ())
               if base is not None and [self._body[o.name] for o in a.objects] == [base, self.gripper]]
        arm = [r for r in arm if r is not None]
        if arm:
            return self._with_base(q, gripper_pose @ self._sample_relative(base, self.gripper, arm[0], 1)[0].inverse())
        held = state.held.get(self.gripper)
        world = {**state.poses, **{f.name: f.pose for f in self.view.scene.fixed}}
        if held:
            body, target = held, gripper_pose @ (links[self.gripper].inverse() @ world[held])
        else:
            movable = [o.name for o in self.view.objects if o.role == MOVABLE and o.name in world]
            if not movable:
                return q
            body = min(movable, key=lambda n: np.linalg.norm(np.subtract(world[n].position, gripper_pose.position)))
            target = world[body]
        if base is None:
            return q
        types = (self.view.objects[self.view.index(base)].type, self.view.objects[self.view.index(body)].type)
        regions = [r for r in self.view.model.regions.get(types, ()) if r.channel < 0]
        named = [self._region_atom(a.predicate.name, base, body) for a in (step.add_effects if step else ())
                 if [self._body[o.name] for o in a.objects] == [base, body]]
        named = [r for r in named if r is not None]
        if not regions and not named:
            return q
        region = named[0] if named else min(regions, key=lambda r: abs(float(r.centroid[2]) - target.position[2]))
        return self._with_base(q, target @ self._sample_relative(base, body, region, 1)[0].inverse())

    def _with_base(self, q: np.ndarray, pose: Pose) -> np.ndarray:
        """``q`` with the base joints (x, y, yaw) of a planar base standing at ``pose``."""
        q = np.array(q, dtype=float)
        x, y, z, w = pose.quaternion
        names = list(self.backend.joint_names)
        for name, value in zip(self._base_joints(), (pose.position[0], pose.position[1],
                                                     float(np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))))):
            q[names.index(name)] = value
        return q

    def _kept_base_seed(self, state: WorldState, keep: set, near: np.ndarray) -> np.ndarray | None:
        """Joints with the base at a collision-free pose of ``keep``'s base regions (sampled like
        a drive's targets) nearest the base of ``near`` (where the demos stood for the target),
        or None if ``keep`` names no base region or no sample is free."""
        regions = [(a, b, self._region_atom(name, a, b)) for name, (a, b) in sorted(x for x in keep if len(x[1]) == 2)]
        poses = _interleave([self._base_targets(a, b, r, state) for a, b, r in regions if r is not None])
        names = list(self.backend.joint_names)
        index = [names.index(n) for n in self._base_joints()]
        links, keep = self._links(state), set(keep)
        poses = poses[: 4 * self.cfg.candidates]
        qs = [self._with_base(state.joints, pose) for pose in poses]
        # one classifier pass for all candidates (one each cost 10 ms on a Dinner scene), then
        # the nearest that keeps ``keep`` and is free (the first of equally near ones)
        atoms = self.view.abstract_many([(state, self._base_moved(links, pose)) for pose in poses])
        dist = [float(np.hypot(*(q[index[:2]] - near[index[:2]]))) for q in qs]
        for i in sorted(range(len(qs)), key=dist.__getitem__):
            if keep <= atoms[i] and not self.backend.config_collides(qs[i]):
                return qs[i]
        return None

    def _base_moved(self, links: dict[str, Pose], pose: Pose) -> dict[str, Pose]:
        """``links`` with the base at ``pose`` and the gripper carried along (the arm as it is)."""
        links = dict(links)
        base = next(n for n in links if n != self.gripper and n in self.view.vocabulary.index)
        arm = links[base].inverse() @ links[self.gripper]
        links[base], links[self.gripper] = pose, pose @ arm
        return links

    def _stays(self, name: str, held: str | None) -> bool:
        o = self.view.objects[self.view.index(name)]
        return o.role != ROBOT and name != held

    def _symmetries(self, b: str) -> list[Pose]:
        """Turns that leave ``b`` looking the same, identity first (just the identity if none or
        a continuous symmetry: a sampled can orientation is already one of many)."""
        ob = self.view.objects[self.view.index(b)]
        if ob.symmetry_axis is None or not ob.symmetry_order:
            return [Pose()]
        return [Pose.normalized((0.0, 0.0, 0.0), matrix_to_quat(m)) for m in symmetry_group(ob)]

    def _placements(self, b: str, targets: list[Pose], grasp: Pose, gripper: Pose) -> list[Pose]:
        """Gripper poses putting the held ``b`` at each world target, in each equivalent turn.

        A box that may lie either way up (``flip``) has turns that put the hand under it; its
        turns are ordered by how far the wrist must turn, nearest first, so those come last.
        """
        ob = self.view.objects[self.view.index(b)]
        if not ob.flip:
            return [t @ grasp.inverse() for t in self._spins(b, targets)]
        turns = self._symmetries(b)
        return self._nearest_turn_first([[t @ h @ grasp.inverse() for h in turns] for t in targets], gripper)

    @staticmethod
    def _nearest_turn_first(groups: list[list[Pose]], gripper: Pose) -> list[Pose]:
        """Gripper poses of each sample's equivalent turns, least wrist turn from ``gripper`` first.

        Every sample's best turn comes before any sample's second best (one sample's turns must
        not crowd out the next sample), and within a rank the smaller turns go first: a plank
        lying on the table is picked from above before the hand tries to come in sideways at
        table height. Samples without equivalent turns keep their order.
        """
        if all(len(g) <= 1 for g in groups):
            return [p for g in groups for p in g]

        def turn(p: Pose) -> float:
            return float(quat_angle(np.array(p.quaternion), np.array(gripper.quaternion)))

        ranked = [sorted(g, key=turn) for g in groups]
        out: list[Pose] = []
        for r in range(max(len(g) for g in ranked)):
            out += sorted((g[r] for g in ranked if r < len(g)), key=turn)
        return out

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

    def _release_adds(self, step, state: WorldState) -> set | None:
        """The named add effects of ``step`` if it releases what the gripper holds in ``state``
        (None if it does not)."""
        held = state.held.get(self.gripper)
        if held is None:
            return None
        body = self._body
        for atom in step.delete_effects:  # a learned release: "holding" goes
            if atom.predicate.name.startswith("holding_") and [body[o.name] for o in atom.objects] == [self.gripper,
                                                                                                     held]:
                return self._named(step.add_effects)
        for atom in step.add_effects:  # or the hand's relation to the object changes to "holds nothing"
            args = [body[o.name] for o in atom.objects]
            if args == [self.gripper, held]:
                region = self._region_atom(atom.predicate.name, *args)
                if region is not None and region.channel == 0:
                    return self._named(step.add_effects)
        return None

    def _leave_targets(self, state: WorldState) -> list[Pose]:
        """The hand 3-15 cm up, a little aside, then 3-15 cm any way. Holding something, the
        highest lifts come first: what the robot carries off must clear the furniture it may
        drive up to next (a Dinner glass lifted a few cm off the side table hit the higher dining
        table's edge at most base poses the drive there sampled, try after try), whatever the
        next step is."""
        g = self._links(state)[self.gripper]
        lifts = [np.array([self.rng.uniform(-0.08, 0.08), self.rng.uniform(-0.08, 0.08), self.rng.uniform(0.03, 0.15)])
                 for _ in range(self.cfg.candidates)]
        if state.held.get(self.gripper) is not None:
            lifts.sort(key=lambda d: -d[2])
        # then 3-15 cm in any direction: from a carrying pose close to the body the arm may
        # reach no higher (the Dinner bowl carried 85 cm above the base), and whole-body IK,
        # the only other way out, moves the base off the table the next placement needs
        ways = self.rng.normal(size=(self.cfg.candidates, 3))
        ways *= self.rng.uniform(0.03, 0.15, size=(self.cfg.candidates, 1)) / np.linalg.norm(ways, axis=1, keepdims=True)
        return [Pose(tuple(np.array(g.position) + d), g.quaternion) for d in [*lifts, *ways]]


def _upright(pose: Pose, tolerance: float = 0.1) -> bool:
    """Is the pose's z axis near the world's (a planar base can only stand so; the drive keeps
    x, y and yaw, so a sampled tilt of a few degrees is harmless, a turned-over pose is not)?"""
    x, y, _, _ = pose.quaternion
    return 1.0 - 2.0 * (x * x + y * y) > 1.0 - tolerance


def _interleave(lists: list[list]) -> list:
    """Round-robin merge: the first of each list, then the second of each, ..."""
    out = []
    for i in range(max((len(x) for x in lists), default=0)):
        out += [x[i] for x in lists if i < len(x)]
    return out
