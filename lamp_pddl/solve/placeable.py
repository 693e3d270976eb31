"""Placements the task's static bodies rule out, left out of planning before it starts.

An invented placement may say where the moved body ends up relative to several static bodies
at once: a Dinner glass goes "at a place marker" (``loc_glass_1``) and "on a table"
(``table_glass_1``). The model's ``loc`` type holds every marker, so a planner may put a glass at
a bowl's marker, where the region puts the glass's centre at the marker's height (half a bowl
above the table top, so the glass stands 9 cm inside the table), or at a dining-table marker
and "on the side table". No sample realises such a step: a plan through it fails there after
its whole sample budget (a traced reach-first solve of ``dinner_b3g3_l0``, seed 0: four of its
five plans were stuck at such a step, ``docs/results/experiments/reach-first``).

Which static bodies a step may combine is known before planning, from the learned regions and
classifiers alone: sample the moved body relative to one of them, as refinement will, and
classify its relations to the others. A combination no sample satisfies, whichever of its
relations the samples come from, is *unplaceable*. Once a plan has such a step, every
unplaceable ground step is blocked (:mod:`lamp_pddl.solve.blocked`) in the plans and replans
of the rest of the solve. Not before: blocking changes the problem Fast Downward searches, and
so its plan. The hand-written Jenga model's ``place_at_slot_k`` (a block lying flat at a slot)
is unplaceable at ``arch_3``'s marker, which stands on end; its plans never use it, but with it
blocked from the start the first plan took block 2 first, whose approach failed for 30 s (a
solve of 65 s instead of 9).
"""
from __future__ import annotations

import itertools
import zlib
from dataclasses import dataclass, replace

import numpy as np

from lamp_pddl.geometry import Pose
from lamp_pddl.learn.objects import MOVABLE, STATIC
from lamp_pddl.learn.relations import relation_name
from lamp_pddl.learn.relposes import features_to_pose, unfold_primary, vertical_in_frame


@dataclass(frozen=True)
class StaticEffect:
    """An add effect relating a moved body (``moved``: operator variable) to a static one."""

    predicate: str
    args: tuple[str, str]
    """The atom's two variables, in the relation's order (primary first)."""
    moved: str
    static: str


def static_effects(op, roles: dict[str, str], region_of) -> dict[str, list[StaticEffect]]:
    """Per moved variable of ``op``, its add effects that relate it to a static variable through
    a learned region (``region_of(predicate, type_a, type_b)`` not None), when there are two or
    more (one relation alone is what its region samples). ``roles``: type name -> learner role."""
    out: dict[str, list[StaticEffect]] = {}
    for atom in sorted(op.add_effects, key=lambda a: a.pddl()):
        if len(atom.args) != 2:
            continue
        (a, b) = atom.args
        kinds = (roles.get(a.type.name), roles.get(b.type.name))
        if kinds not in ((STATIC, MOVABLE), (MOVABLE, STATIC)):
            continue
        if region_of(atom.predicate.name, a.type.name, b.type.name) is None:
            continue
        moved, static = (b, a) if kinds[0] == STATIC else (a, b)
        out.setdefault(moved.name, []).append(StaticEffect(atom.predicate.name, (a.name, b.name), moved.name,
                                                           static.name))
    return {m: effects for m, effects in out.items() if len(effects) >= 2}


class Placeability:
    """Which ground steps of ``domain`` in ``problem`` put a moved body where no sample of the
    learned regions satisfies all of the step's relations to static bodies. ``state``, ``links``:
    the world the static bodies' poses come from (they never move). Each operator and binding of
    its static variables is sampled once, when first asked about."""

    def __init__(self, view, domain, problem, state, links, seed: int = 0, samples: int = 32):
        self.view, self.domain, self.state, self.links = view, domain, state, links
        self.seed, self.samples = seed, samples
        self.world = {**state.poses, **links, **{f.name: f.pose for f in view.scene.fixed}}
        names = view.pddl_names()
        self.body = {names[o.name]: o.name for o in view.objects if o.name in names}
        self.by_type: dict[str, list] = {}
        for o in sorted(problem.all_objects, key=lambda o: o.name):
            self.by_type.setdefault(o.type.name, []).append(o)
        roles = {o.type: o.role for o in view.objects}
        self.effects = {op.name: static_effects(op, roles, self._region) for op in domain.operators}
        self._known: dict[tuple, bool] = {}

    def _region(self, pred: str, ta: str, tb: str):
        regions = self.view.model.regions.get((ta, tb), ())
        k = pred.rsplit("_", 1)[-1]
        if not k.isdigit() or not 1 <= int(k) <= len(regions) or relation_name((ta, tb), int(k)) != pred:
            return None
        return regions[int(k) - 1]

    def placeable(self, step) -> bool:
        """Is there, for each moved body of the ground ``step``, a sample satisfying all of its
        relations to the step's static bodies?"""
        sub = {v.name: o for v, o in zip(step.operator.parameters, step.objects)}
        return all(self._binding_ok(step.operator.name, moved, tuple((s, sub[s].name) for s in
                                                                     sorted({e.static for e in effects})))
                   for moved, effects in sorted(self.effects.get(step.operator.name, {}).items()))

    def _binding_ok(self, op_name: str, moved: str, binding: tuple[tuple[str, str], ...]) -> bool:
        key = (op_name, moved, binding)
        if key not in self._known:
            op = self.domain.operator_named(op_name)
            stand_in = self.by_type.get(next(v for v in op.parameters if v.name == moved).type.name, [])
            # its own random stream: the answer does not depend on what was asked before
            rng = np.random.default_rng([self.seed, zlib.crc32(repr(key).encode())])
            self._known[key] = not stand_in or _placeable(
                self.view, self.effects[op_name][moved], {s: self.body[o] for s, o in binding},
                self.body[stand_in[0].name], self.world, self.state, self.links, self._region, rng,
                self.samples)  # every body of a type has the type's shape: the first stands in
        return self._known[key]

    def unplaceable_steps(self) -> tuple[list, tuple[str, ...]]:
        """``(steps, names)``: every unplaceable ground step, and each such operator with its
        static bodies in the order of its variable names (``"a22 goal_bowl1 dining_table"``), sorted."""
        out, named = [], []
        for op in sorted(self.domain.operators, key=lambda o: o.name):
            params = {v.name: v for v in op.parameters}
            for moved, effects in sorted(self.effects[op.name].items()):
                statics = sorted({e.static for e in effects})
                bad = []
                for combo in itertools.product(*(self.by_type.get(params[s].type.name, []) for s in statics)):
                    if not self._binding_ok(op.name, moved, tuple((s, o.name) for s, o in zip(statics, combo))):
                        bad.append(dict(zip(statics, combo)))
                        named.append(" ".join([op.name] + [o.name for o in combo]))
                out += _ground_all(op, bad, self.by_type, self.domain)
        return out, tuple(named)


def _placeable(view, effects, binding, probe, world, state, links, region_of, rng, samples) -> bool:
    """Does a sample of ``probe`` from one effect's region (relative to its static body) satisfy
    every effect, for some effect as the source?"""
    wanted = [(e.predicate, tuple(probe if v == e.moved else binding[v] for v in e.args)) for e in effects]
    for e in effects:
        a, b = (probe if v == e.moved else binding[v] for v in e.args)
        oa, ob = view.objects[view.index(a)], view.objects[view.index(b)]
        region = region_of(e.predicate, oa.type, ob.type)
        pos, quat = features_to_pose(ob, region.sample(samples, rng), rng)
        up = vertical_in_frame(np.array(world[a].quaternion)) if b == probe and oa.flip else None
        pos, quat = unfold_primary(oa, pos, quat, rng, up)
        rels = [Pose.normalized(p, q) for p, q in zip(pos, quat)]
        # the moved body's world pose: static @ rel when it is the secondary, static @ rel^-1 when primary
        poses = [world[a] @ r for r in rels] if b == probe else [world[b] @ r.inverse() for r in rels]
        states = [(replace(state, poses={**state.poses, probe: p}), links) for p in poses]
        for atoms in view.abstract_many(states):
            if all(w in atoms for w in wanted):
                return True
    return False


def _ground_all(op, bad: list[dict], by_type: dict, domain) -> list:
    """Every ground step of ``op`` with one of the ``bad`` static bindings (distinct objects for
    the variables ``op`` requires to differ)."""
    if not bad:
        return []
    differ = {frozenset((a.name, b.name)) for a, b in op.inequalities}
    steps = []
    for fixed in bad:
        free = [v for v in op.parameters if v.name not in fixed]
        for combo in itertools.product(*(by_type.get(v.type.name, []) for v in free)):
            chosen = {**fixed, **dict(zip((v.name for v in free), combo))}
            if any(chosen[x] == chosen[y] for x, y in (tuple(p) for p in differ)):
                continue
            steps.append(op.ground([chosen[v.name] for v in op.parameters], domain.types))
    return steps
