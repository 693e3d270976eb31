"""Stage 5: abstract traces -> invented lifted actions (LAMP Sec. 3.3, App. D, Alg. 3).

1. Every change of abstract state in a demo is a transition ``s -> s'`` with added atoms
   ``s' - s`` and deleted atoms ``s - s'``.
2. **Lifting.** Objects in changed atoms become typed variables ``?<type>_p<k>``; the numbering
   is the one (over permutations within each type) giving the smallest lifted effect, so the
   same change by different objects lifts identically; ties (an effect symmetric in two
   planks) go to the smallest lifted pre-state, robot relations first, so the held plank is the
   same variable in every transition. Unchanged *context* objects become extra
   parameters ``?<type>_extra_p<k>``: those linked to a changed object by a region relation
   (not a ``_0`` relation) in ``s``, and robot parts linked by any relation (the acting gripper).
   Static bodies are hubs (a table relates to every can on it), so links *from* a changed static
   body bring in nothing: moving one can off a table does not involve the other cans.
3. **Clustering** by the lifted (added, deleted) sets and, when a changed object is held, by
   the grasp it is held in (the holding-region relation of the gripper to it before the
   change); one action per cluster with at least ``min_support`` transitions. A plank stood on
   end from an edge grasp and one laid flat from a top grasp both "put the plank at its goal";
   as one action their intersected preconditions name no grasp, so a plan would stand a plank
   on end from the top grasp, which the demos never did.
   **Robot poses.** When a robot part moves relative to the scenery, the cluster gets one action
   per pose the rest of the robot keeps relative to it (its pair relations to the moving part
   that hold before and after) seen in at least ``min_support`` transitions; each has the whole
   cluster's preconditions plus its pose. The demonstrator drives with the arm tucked when the
   hand is empty and in a carrying pose when it holds a bowl or a glass; as one "drive" action
   the intersection kept none of the three poses, and plans drove with the arm still reaching
   over the table they had just served. The preconditions stay the whole cluster's because a
   sub-cluster's own intersection keeps coincidences (every empty-handed Cafe drive left a can
   just placed in front of the base, so such a drive would need "a can in reach" first).
4. **Effects**: the cluster's sets; an added pair relation also deletes the pair's other
   relations (they are mutually exclusive), so the action is correct from any state.
5. **Preconditions**: the atoms of at least ``precondition_fraction`` of the lifted pre-states
   (1.0 = the paper's intersection; below it, a relation whose classifier missed in a few
   demos -- the base stood 2 cm outside its learned "at the table" region -- is still required,
   where the strict intersection would let the planner place a can on a table it never drove
   to), then the paper's pruning:
   drop atoms that mention no changed object *and* whose predicate never changes in any
   demonstration (static context such as where a table stands).
6. **Exclusions**: an added relation to a piece of scenery (or a marker) also resets the mover's
   relations to every other piece (marker of that type): the vocabulary relates a body to its
   nearest one only (:meth:`~lamp_pddl.learn.relations.Vocabulary.exclusions`), so "the can on
   table 4" means "on no counter", although placing it names no counter. Printed as
   ``forall``/``when`` (:class:`~lamp_pddl.pddl.structs.Reset`).
7. **Parameters** in the order they first appear in the alphanumerically sorted atoms; every
   pair of same-type parameters must be distinct objects.

Atoms are plain ``(predicate, (arg, ...))`` tuples here; :mod:`lamp_pddl.learn.model` turns the
result into the typed PDDL structs.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass

Atom = tuple[str, tuple[str, ...]]
LiftedKey = tuple[tuple[Atom, ...], tuple[Atom, ...]]


@dataclass(frozen=True)
class ActionConfig:
    min_support: int = 2
    """Transitions a cluster needs to become an action (a one-off boundary flicker is noise)."""
    max_permutations: int = 5040
    precondition_fraction: float = 0.8
    """Fraction of a cluster's pre-states an atom must hold in to be a precondition (1.0: all,
    the paper's intersection). 0.8 learns Packing's identical domain and lets Cafe's placements
    require the base at the table (true before 82 of 99 placements)."""
    split_by_grasp: bool = True
    """Cluster by the grasp a changed object is held in, too (see the module docstring)."""
    split_by_robot_pose: bool = True
    """One action per pose the arm keeps relative to a driving base (module docstring, item 3)."""
    exclusions: bool = True
    """Give actions the resets their added scenery relations imply (module docstring, item 6);
    False keeps the domain STRIPS (no conditional effects) for planners without them."""


@dataclass(frozen=True)
class InventedAction:
    name: str
    parameters: tuple[tuple[str, str], ...]
    """(variable name without '?', type), in order."""
    preconditions: tuple[Atom, ...]
    add_effects: tuple[Atom, ...]
    delete_effects: tuple[Atom, ...]
    support: int
    """Number of demonstrated transitions in the cluster."""
    changed: tuple[str, ...]
    """Variables of the objects the action changes."""
    resets: tuple[tuple[str, str, str, int, tuple[tuple[str, str], ...]], ...] = ()
    """Universal side effects ``(predicate, none predicate, variable, position, unless)`` with
    ``unless`` of ``(holding predicate, variable)``, as :class:`~lamp_pddl.pddl.structs.Reset`:
    the learner's come from the vocabulary's exclusions (module docstring, item 6)."""


@dataclass(frozen=True)
class Transition:
    demo: int
    step: int
    before: frozenset[Atom]
    after: frozenset[Atom]


def transitions(traces: list[tuple[int, list[int], list[frozenset[Atom]]]]) -> list[Transition]:
    """All state changes of ``(demo, steps, states)`` traces, in demo and step order."""
    out = []
    for demo, steps, states in traces:
        for k in range(1, len(states)):
            if states[k] != states[k - 1]:
                out.append(Transition(demo, int(steps[k]), states[k - 1], states[k]))
    return out


def _lift(atoms, mapping: dict[str, str]) -> tuple[Atom, ...]:
    return tuple(sorted((p, tuple(mapping[a] for a in args)) for p, args in atoms))


def _pre_signature(before, mapping: dict[str, str], types: dict[str, str], robot: set[str]) -> tuple:
    """The pre-state as seen from the changed objects, to break ties between numberings.

    Atoms mention a changed object; other arguments are written as their type. Atoms with a
    robot part (holding, grasp relations) come first, then the other relations, the free
    ones last: which of two planks was held decides the numbering before any noisy free atom.
    """
    atoms = []
    for p, args in before:
        if not any(a in mapping for a in args):
            continue
        rank = 0 if any(a in robot for a in args) else (2 if p.startswith("free_") else 1)
        atoms.append((rank, p, tuple(mapping.get(a, "*" + types[a]) for a in args)))
    return tuple(sorted(atoms))


def _canonical_changed(add, dele, types: dict[str, str], cfg: ActionConfig, before=frozenset(),
                       robot: set[str] = frozenset()) -> dict[str, str]:
    """The numbering of the changed objects giving the smallest lifted effect.

    Effects symmetric in two objects (two planks side by side) tie; the tie is broken by the
    lifted pre-state, so the held plank gets the same variable in every transition of the
    cluster. Broken by name order instead, the held plank is ``plank_p1`` in some transitions
    and ``plank_p2`` in others, and the intersected preconditions lose "holding" (the learned
    Keva "stand a leg beside the other" needed no robot and could not be refined).
    """
    changed = sorted({a for _, args in list(add) + list(dele) for a in args})
    by_type: dict[str, list[str]] = {}
    for o in changed:
        by_type.setdefault(types[o], []).append(o)
    groups = sorted(by_type.items())
    options = [list(itertools.permutations(objs)) for _, objs in groups]
    total = 1
    for o in options:
        total *= len(o)
    if total > cfg.max_permutations:  # too many same-type objects: fall back to name order
        options = [[tuple(objs)] for _, objs in groups]
    tied: list[dict[str, str]] = []
    best_key = None
    for combo in itertools.product(*options):
        mapping = {}
        for (t, _), perm in zip(groups, combo):
            for k, o in enumerate(perm, start=1):
                mapping[o] = f"{t}_p{k}"
        key = (_lift(add, mapping), _lift(dele, mapping))
        if best_key is None or key < best_key:
            best_key, tied = key, [mapping]
        elif key == best_key:
            tied.append(mapping)
    if len(tied) > 1:
        return min(tied, key=lambda mp: _pre_signature(before, mp, types, robot))
    return tied[0] if tied else {}


def lift_transition(tr: Transition, types: dict[str, str], none_preds: set[str], robot: set[str],
                    cfg: ActionConfig, static: frozenset[str] = frozenset()) -> tuple[LiftedKey, tuple[Atom, ...], dict[str, str]]:
    """Lifted (add, delete) key, lifted pre-state and the object -> variable mapping."""
    add, dele = tr.after - tr.before, tr.before - tr.after
    mapping = _canonical_changed(add, dele, types, cfg, tr.before, robot)
    changed = set(mapping)
    links: dict[str, list[str]] = {}
    for p, args in sorted(tr.before):
        touched = set(args) & changed
        if not touched:
            continue
        for o in args:
            if o in changed:
                continue
            if o not in robot and (p in none_preds or not (touched - static)):
                continue
            pattern = "%s(%s)" % (p, ",".join(mapping.get(a, "*") for a in args))
            links.setdefault(o, []).append(pattern)
    extras = sorted(links, key=lambda o: (types[o], sorted(links[o]), o))
    counters: dict[str, int] = {}
    full = dict(mapping)
    for o in extras:
        counters[types[o]] = counters.get(types[o], 0) + 1
        full[o] = f"{types[o]}_extra_p{counters[types[o]]}"
    pre = tuple(sorted((p, tuple(full[a] for a in args)) for p, args in tr.before if all(a in full for a in args)))
    return (_lift(add, mapping), _lift(dele, mapping)), pre, full


def invent_actions(trans: list[Transition], types: dict[str, str], none_preds: set[str], robot: set[str],
                   families: dict[str, tuple[str, ...]], cfg: ActionConfig = ActionConfig(),
                   static: frozenset[str] = frozenset(), grasps: frozenset[str] = frozenset(),
                   exclusions: dict[str, tuple[int, tuple[tuple[str, str, int], ...]]] | None = None
                   ) -> list[InventedAction]:
    """Cluster, intersect, prune and name actions (see the module docstring). ``grasps``: the
    relations of holding regions (a gripper holding an object in one particular grasp);
    ``exclusions``: :meth:`~lamp_pddl.learn.relations.Vocabulary.exclusions`."""
    clusters: dict[tuple, list[tuple[tuple[Atom, ...], tuple[Atom, ...]]]] = {}  # key -> (pose, pre-state)
    var_types: dict[str, str] = {}
    changing_preds: set[str] = set()
    for tr in trans:
        key, pre, mapping = lift_transition(tr, types, none_preds, robot, cfg, frozenset(static))
        if cfg.split_by_grasp and grasps:
            moved = {v for _, args in key[0] + key[1] for v in args}
            key = key + (tuple(a for a in pre if a[0] in grasps and a[1][-1] in moved),)
        pose = _robot_pose(key, pre, {mapping[o] for o in robot if o in mapping},
                           {mapping[o] for o in static if o in mapping}) if cfg.split_by_robot_pose else ()
        clusters.setdefault(key, []).append((pose, pre))
        for o, v in mapping.items():
            var_types[v] = types[o]
        changing_preds |= {p for p, _ in tr.after ^ tr.before}
    actions = []
    for key in sorted(clusters):
        members = [m for _, m in clusters[key]]
        if len(members) < cfg.min_support:
            continue
        add, dele = key[:2]
        changed_vars = sorted({v for _, args in add + dele for v in args})
        counts: dict[Atom, int] = {}
        for m in members:
            for a in set(m):
                counts[a] = counts.get(a, 0) + 1
        need = cfg.precondition_fraction * len(members) - 1e-9
        shared = {a for a, c in counts.items() if c >= need}
        shared = {a for a in shared if (set(a[1]) & set(changed_vars)) or a[0] in changing_preds}
        poses: dict[tuple, int] = {}
        for pose, _ in clusters[key]:
            poses[pose] = poses.get(pose, 0) + 1
        kept = sorted(p for p, c in poses.items() if p and c >= cfg.min_support)
        for pose in kept or [()]:
            support = poses[pose] if kept else len(members)
            rivals = {(q, args) for p, args in pose for q in families.get(p, (p,))}
            actions.append(_action(add, dele, (shared - rivals) | set(pose), support, changed_vars, var_types,
                                   families, implied_resets(add, exclusions or {}) if cfg.exclusions else ()))
    return [InventedAction(f"a{k}", a.parameters, a.preconditions, a.add_effects, a.delete_effects, a.support,
                           a.changed, a.resets) for k, a in enumerate(actions, start=1)]


def _action(add, dele, pre: set, support: int, changed_vars: list[str], var_types: dict[str, str],
            families: dict[str, tuple[str, ...]], resets: tuple) -> InventedAction:
    """One unnamed action: preconditions ``pre``, the cluster's effects plus the deletes of the
    added relations' mutually exclusive siblings, parameters in first-appearance order."""
    delete = set(dele)
    for p, args in add:
        delete |= {(q, args) for q in families.get(p, ()) if q != p}
    delete -= set(add)
    atoms = sorted(pre | set(add) | delete, key=_pddl)
    params: list[str] = []
    for _, args in atoms:
        for v in args:
            if v not in params:
                params.append(v)
    return InventedAction("", tuple((v, var_types[v]) for v in params), tuple(sorted(pre, key=_pddl)),
                          tuple(sorted(add, key=_pddl)), tuple(sorted(delete, key=_pddl)),
                          support, tuple(changed_vars), resets)


def _robot_pose(key: LiftedKey, pre: tuple[Atom, ...], robot_vars: set[str], static_vars: set[str]) -> tuple[Atom, ...]:
    """When a robot part moves relative to the scenery (a changed relation to a static body, as
    when the base drives to a table), the lifted pre-state atoms relating another robot part to
    it that the transition does not delete: the arm's pose relative to the driving base. Nothing
    for the arm moving relative to a base that stays (its pose relative to the base is what the
    move changes, within a region or not), nor when only other bodies move (a block off a tower
    in front of the robot)."""
    add, dele = key[0], key[1]
    movers = {v for _, args in add + dele if set(args) & static_vars for v in args if v in robot_vars}
    return tuple(a for a in pre if len(a[1]) == 2 and set(a[1]) <= robot_vars and a[1][0] in movers
                 and a not in dele)


def implied_resets(add, exclusions: dict[str, tuple[int, tuple[tuple[str, str, int], ...]]]) -> tuple:
    """The resets (``InventedAction.resets`` entries) the added atoms imply: for an added
    ``table_can_2(?table_p1, ?can_p1)``, every ``counter_can_k`` and ``table_can_k`` of
    ``?can_p1`` to an object that is not a parameter becomes the none relation."""
    out = set()
    for p, args in add:
        if p not in exclusions:
            continue
        where, ruled = exclusions[p]
        out |= {(q, none, args[where], pos, ()) for q, none, pos in ruled}
    return tuple(sorted(out))


def _pddl(atom: Atom) -> str:
    return "(%s %s)" % (atom[0], " ".join("?" + a for a in atom[1]))
