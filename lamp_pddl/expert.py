"""Hand-written expert models (the paper's STAMP baseline), solved by the same engine as learned ones.

An expert model directory holds::

    domain.pddl   a hand-written typed PDDL domain over lamp_pddl's relation vocabulary (STRIPS,
                  plus resets: "a drive takes every other can out of reach" as forall/when,
                  in the form :class:`~lamp_pddl.pddl.structs.Reset` prints)
    expert.yaml   schema lamp_pddl.expert/1: the domain whose bodies it describes, and for every
                  region relation a hand-coded classifier and sampler (a box of relative positions,
                  an orientation and a tolerance, the grasp channel)

Why the same relation names (``box_can_1``, ``gripper_can_0``, ``free_gripper_can_2``) as a
learned model: the solver, the goal transcription and the refiner then run unchanged, so the
baseline measures the *model* (hand-written actions and regions against invented ones) and
nothing else. The comments in ``domain.pddl`` and ``meaning`` in ``expert.yaml`` say what each
relation means; ``t1_t2_0`` is "in none of the pair's regions" and ``free_t1_t2_k`` "region k of
the primary has room for another t2", exactly as for a learned model.

:func:`load_expert` returns a :class:`~lamp_pddl.learn.model.LearnedModel` whose regions are
:class:`BoxRegion`: a relative pose is a member when its position lies in the box and its
orientation is within ``tolerance`` of the stated one; samples are uniform in the box (or in a
tighter ``sample`` box inside it) at exactly that orientation (free turns about a symmetry axis
are drawn by the refiner, as for learned regions).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from lamp_pddl.errors import InputError
from lamp_pddl.geometry import cross3

EXPERT_SCHEMA = "lamp_pddl.expert/1"
_CHANNELS = {None: -1, "none": 0, "holding": 1, "other": 2}
"""``grasp`` of a gripper relation: holding nothing, this body or another; absent for other pairs."""
_NAME = re.compile(r"^(free_)?([a-z][a-z0-9]*)_([a-z][a-z0-9]*)_(\d+)$")


@dataclass(frozen=True, eq=False)
class BoxRegion:
    """A hand-coded region: positions in ``[low, high]`` and one orientation (``rotation`` features)."""

    types: tuple[str, str]
    channel: int
    low: np.ndarray
    high: np.ndarray
    rotation: np.ndarray
    tolerance: float
    samples: np.ndarray
    meaning: str = ""
    support: float = 1.0
    threshold: float = 0.0
    any_turn: bool = False
    """Any turn about the primary's vertical is as good (a goal marker in reach of the base,
    whichever way the marker faces; a plank lying on the table at any yaw): only the direction of
    the primary's vertical in the secondary's frame is compared (up to the secondary's
    symmetries), and samples draw the turn uniformly, so a base stands all around a target, not
    on one side of it."""
    sample_low: np.ndarray | None = None
    sample_high: np.ndarray | None = None
    """Where samples are drawn (inside the box; default the box). A tighter sampler than
    classifier: a structure built by chaining relations (plank on plank on plank) keeps its
    error small, while a pose placed relative to one body still classifies for its neighbours."""
    symmetries: np.ndarray = field(default_factory=lambda: np.eye(3)[None])
    """``(m, 3, 3)`` rotations leaving the secondary unchanged (for the any-turn comparison)."""

    @property
    def centroid(self) -> np.ndarray:
        return np.concatenate([(self.low + self.high) / 2, self.rotation])

    @property
    def n_samples(self) -> int:
        return len(self.samples)

    def score(self, feats: np.ndarray) -> np.ndarray:
        """Smallest margin (m, or rad for the orientation) to the region's boundary; member iff >= 0."""
        feats = np.atleast_2d(feats)
        pos = feats[:, :3]
        half = (self.high - self.low) / 2
        margin = np.min(half - np.abs(pos - (self.low + self.high) / 2), axis=1)
        rot, target = feats[:, 3:], self.rotation
        if self.any_turn and len(target) == 6:
            return np.minimum(margin, self.tolerance - self._tilt(rot))
        return np.minimum(margin, self.tolerance - _angle(rot, target))

    @staticmethod
    def score_many(regions: list["BoxRegion"], feats: np.ndarray) -> np.ndarray:
        """``(rows, regions)``: :meth:`score` of several regions of one pair at once (the Jenga
        expert has 42 slots about its marker; one call per slot was a third of a solve's
        classification)."""
        feats = np.atleast_2d(feats)
        out = np.empty((len(feats), len(regions)))
        turned = [k for k, r in enumerate(regions) if r.any_turn and len(r.rotation) == 6]
        for k in turned:
            out[:, k] = regions[k].score(feats)
        plain = [k for k in range(len(regions)) if k not in set(turned)]
        if plain:
            low = np.stack([regions[k].low for k in plain])
            high = np.stack([regions[k].high for k in plain])
            target = np.stack([regions[k].rotation for k in plain])
            margin = np.min((high - low) / 2 - np.abs(feats[:, None, :3] - (low + high) / 2), axis=2)
            rot = feats[:, 3:]
            if target.shape[1] == 3:
                angle = _angles(rot, target)
            else:
                angle = np.maximum(_angles(rot[:, :3], target[:, :3]), _angles(rot[:, 3:], target[:, 3:]))
            tolerance = np.array([regions[k].tolerance for k in plain])
            out[:, plain] = np.minimum(margin, tolerance - angle)
        return out

    def _tilt(self, rot: np.ndarray) -> np.ndarray:
        """Angle between the primary's vertical seen from the secondary and from the region's
        orientation (the third matrix row: unchanged by turns about the primary's z), the
        nearest of the secondary's equivalent frames."""
        def third_row(r6):  # rows of [x y z] from the two stored columns
            x, y = r6[..., :3], r6[..., 3:]
            return np.stack([x[..., 2], y[..., 2], cross3(x, y)[..., 2]], axis=-1)

        target = third_row(self.rotation)
        rows = np.einsum("ni,mij->nmj", third_row(rot), self.symmetries)  # (n, m, 3): row @ g
        rows /= np.maximum(np.linalg.norm(rows, axis=-1, keepdims=True), 1e-12)
        return np.arccos(np.clip(np.max(rows @ (target / np.linalg.norm(target)), axis=1), -1.0, 1.0))

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        low = self.low if self.sample_low is None else self.sample_low
        high = self.high if self.sample_high is None else self.sample_high
        pos = rng.uniform(low, high, size=(n, 3))
        rot = np.broadcast_to(self.rotation, (n, len(self.rotation))).copy()
        if self.any_turn and len(self.rotation) == 6:
            t = rng.uniform(-np.pi, np.pi, n)
            c, s = np.cos(t), np.sin(t)
            for k in (0, 3):  # turn both frame columns about the primary's z
                x, y = rot[:, k].copy(), rot[:, k + 1].copy()
                rot[:, k], rot[:, k + 1] = c * x - s * y, s * x + c * y
        return np.concatenate([pos, rot], axis=1)


def _angle(rot: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Angle between rotation features: one axis (3 values) or two frame columns (6 values)."""
    def between(a, b):
        a = a / np.maximum(np.linalg.norm(a, axis=1, keepdims=True), 1e-12)
        return np.arccos(np.clip(a @ (b / np.linalg.norm(b)), -1.0, 1.0))

    if len(target) == 3:
        return between(rot, target)
    return np.maximum(between(rot[:, :3], target[:3]), between(rot[:, 3:], target[3:]))


def _angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(rows of a, rows of b)`` angles between directions (``_angle``'s ``between`` for many targets)."""
    a = a / np.maximum(np.linalg.norm(a, axis=1, keepdims=True), 1e-12)
    b = b / np.linalg.norm(b, axis=1, keepdims=True)
    return np.arccos(np.clip(a @ b.T, -1.0, 1.0))


def is_expert_dir(path: str | Path) -> bool:
    return (Path(path) / "expert.yaml").is_file()


def expert_dir(domain: str) -> Path:
    """The expert model shipped with a built-in domain (``domains/<name>/expert``)."""
    from lamp_pddl.domains import get_domain

    module = __import__(type(get_domain(domain)).__module__, fromlist=["_"])
    path = Path(module.__file__).parent / "expert"
    if not is_expert_dir(path):
        raise InputError("domain", f"domain {domain!r} has no hand-written expert model",
                         "write domains/<name>/expert/{domain.pddl,expert.yaml}", str(path))
    return path


def resolve_model_dir(spec: str | Path) -> Path:
    """``expert:<domain>`` -> the built-in expert directory; anything else is a path."""
    s = str(spec)
    return expert_dir(s.split(":", 1)[1]) if s.startswith("expert:") else Path(s)


def load_any_model(spec: str | Path):
    """A learned model directory, a hand-written expert directory, or ``expert:<domain>``."""
    from lamp_pddl.learn.model import load_model

    path = resolve_model_dir(spec)
    return load_expert(path) if is_expert_dir(path) else load_model(path)


def load_expert(directory: str | Path):
    """Read an expert directory into a model the solver runs like a learned one (see module doc)."""
    from lamp_pddl.domains import get_domain
    from lamp_pddl.files import read_mapping
    from lamp_pddl.learn.model import LearnedModel

    directory = Path(directory)
    ypath, dpath = directory / "expert.yaml", directory / "domain.pddl"
    for p in (ypath, dpath):
        if not p.is_file():
            raise InputError("", f"missing {p.name}", "an expert model needs domain.pddl and expert.yaml",
                             str(directory))
    spec = read_mapping(ypath)
    if spec.get("schema") != EXPERT_SCHEMA:
        raise InputError("schema", f"unsupported schema {spec.get('schema')!r}", f"write schema: {EXPERT_SCHEMA}",
                         str(ypath))
    scene = get_domain(_field(spec, "domain", str, ypath)).training_scene()
    domain = _read_domain(dpath)
    types = tuple(t.name for t in domain.types)
    objects = _type_objects(scene, types)
    regions = _regions(_field(spec, "relations", dict, ypath), objects, ypath)
    _check_predicates(domain, regions, objects, dpath)
    from lamp_pddl.learn.objects import type_order

    order = type_order(tuple(objects.values()))
    holding = tuple(sorted((p.types[0].name, p.types[1].name) for p in domain.predicates
                           if p.name.startswith("holding_")))
    return LearnedModel(domain.name, types, order, regions, _actions(domain), _free_pairs(regions, objects, domain),
                        {"expert": str(directory)}, holding)


def _field(spec: dict, key: str, kind: type, path: Path):
    if not isinstance(spec.get(key), kind):
        raise InputError(key, f"missing or not a {kind.__name__}", f"give `{key}` in expert.yaml", str(path))
    return spec[key]


def _read_domain(path: Path):
    from lamp_pddl.pddl.up_bridge import read_pddl

    try:
        return read_pddl(path)[0]
    except Exception as exc:  # noqa: BLE001 - the reader's many exception types all mean "bad file"
        raise InputError("", f"cannot parse the domain ({type(exc).__name__}: {exc})",
                         "write typed STRIPS PDDL (:types, :predicates, :action)", str(path)) from None


def _type_objects(scene, types: tuple[str, ...]) -> dict:
    """One learner object per type: the scene's bodies give shapes and symmetries; other types are robot parts."""
    from lamp_pddl.learn.objects import ROBOT, LearnerObject, learner_objects

    robot_parts = tuple(t for t in types if t not in scene.types)
    out = {}
    for o in learner_objects(scene, robot_parts, "expert scene"):
        out.setdefault(o.type, o)
    for t in types:
        out.setdefault(t, LearnerObject(t, t, ROBOT, (0.0, 0.0, 0.0)))
    return out


def _regions(rels: dict, objects: dict, path: Path) -> dict:
    from lamp_pddl.learn.relposes import rotation_feature, symmetry_group

    by_pair: dict[tuple[str, str], dict[int, BoxRegion]] = {}
    for name in sorted(rels):
        where = f"relations.{name}"
        m = _NAME.match(name)
        if not m or m.group(1) or int(m.group(4)) < 1:
            raise InputError(where, "a region relation is named <primary type>_<secondary type>_<k>, k >= 1",
                             "rename it, e.g. box_can_1", str(path))
        types, k = (m.group(2), m.group(3)), int(m.group(4))
        for t in types:
            if t not in objects:
                raise InputError(where, f"type {t!r} is not a type of domain.pddl", "declare it in :types", str(path))
        r = rels[name]
        try:
            low = np.asarray(r["position"]["low"], float)
            high = np.asarray(r["position"]["high"], float)
            quat = np.asarray(r.get("orientation", [0.0, 0.0, 0.0, 1.0]), float)
            tol = float(r.get("tolerance", 0.1))
            sample = r.get("sample", r["position"])
            s_low, s_high = np.asarray(sample["low"], float), np.asarray(sample["high"], float)
            turn = r.get("turn", "fixed")
            if turn not in ("fixed", "any"):
                raise ValueError(f"turn must be fixed or any, not {turn!r}")
            channel = _CHANNELS[r.get("grasp")]
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(where, f"malformed region ({type(exc).__name__}: {exc})",
                             "give position: {low: [x, y, z], high: [x, y, z]}, orientation: [x, y, z, w], "
                             "tolerance: rad, turn: fixed|any, grasp: none|holding|other (gripper relations only), "
                             "optionally sample: {low: [x, y, z], high: [x, y, z]} inside the position box",
                             str(path)) from None
        if low.shape != (3,) or high.shape != (3,) or quat.shape != (4,) or np.any(high < low) \
                or not np.all(np.isfinite(np.concatenate([low, high, quat]))) or np.linalg.norm(quat) < 1e-9:
            raise InputError(where, "position low/high must be 3 finite numbers with low <= high, orientation a "
                             "nonzero xyzw quaternion", "fix the numbers", str(path))
        if s_low.shape != (3,) or s_high.shape != (3,) or not np.all(np.isfinite(np.concatenate([s_low, s_high]))) \
                or np.any(s_high < s_low) or np.any(s_low < low) or np.any(s_high > high):
            raise InputError(f"{where}.sample", "the sample box must be 3 finite numbers per corner, low <= high, "
                             "inside the position box", "shrink it into position: {low, high}", str(path))
        secondary = objects[types[1]]
        rot = rotation_feature(secondary, quat / np.linalg.norm(quat))
        sym = symmetry_group(secondary) if secondary.symmetry_axis and secondary.symmetry_order else np.eye(3)[None]
        region = BoxRegion(types, channel, low, high, rot, tol, np.empty((0, 3 + len(rot))), str(r.get("meaning", "")),
                           any_turn=turn == "any", sample_low=s_low, sample_high=s_high, symmetries=sym)
        # the stored samples (probes for free relations) are the region's own sampler's
        by_pair.setdefault(types, {})[k] = replace(region, samples=region.sample(64, np.random.default_rng(k)))
    out = {}
    for types, ks in sorted(by_pair.items()):
        if sorted(ks) != list(range(1, len(ks) + 1)):
            raise InputError("relations", f"the regions of {types[0]}-{types[1]} are numbered {sorted(ks)}",
                             "number them 1, 2, ... without gaps", str(path))
        out[types] = tuple(ks[k] for k in sorted(ks))
    return out


def _free_pairs(regions: dict, objects: dict, domain=None) -> tuple:
    """Pairs with ``free_`` relations: those whose primary is a robot part or movable (as a
    learned model's), and those of a goal marker or a static body whose ``free_`` relations
    ``domain`` declares ("slot k of the marker is empty", "the table's staging spot is empty": a
    hand-written model may know a structure's slots, which one-object demonstrations cannot teach)."""
    from lamp_pddl.learn.objects import STATIC

    declared = set()
    for p in (domain.predicates if domain is not None else ()):
        m = _NAME.match(p.name)
        primary = objects.get(m.group(2)) if m else None
        if m and m.group(1) and primary is not None and (primary.marker or primary.role == STATIC):
            declared.add((m.group(2), m.group(3)))
    return tuple(t for t in sorted(regions) if objects[t[0]].role != STATIC or t in declared)


def _check_predicates(domain, regions: dict, objects: dict, path: Path) -> None:
    free = set(_free_pairs(regions, objects, domain))
    for p in domain.predicates:
        if p.name.startswith("holding_"):
            types = tuple(t.name for t in p.types)
            if len(types) != 2 or p.name != f"holding_{types[0]}_{types[1]}" or types not in regions \
                    or any(r.channel < 0 for r in regions[types]):
                raise InputError(f"predicate {p.name}", "a holding relation is holding_t1_t2 over (t1, t2) for a "
                                 "gripper pair with regions in expert.yaml", "rename it or fix its types", str(path))
            continue
        m = _NAME.match(p.name)
        types = (m.group(2), m.group(3)) if m else None
        k = int(m.group(4)) if m else -1
        ok = m is not None and types in regions and k <= len(regions[types])
        if ok and m.group(1):
            ok = types in free and k >= 1 and tuple(t.name for t in p.types) == (types[0],)
        elif ok:
            ok = tuple(t.name for t in p.types) == types
        if not ok:
            raise InputError(f"predicate {p.name}", "not a relation of expert.yaml (t1_t2_k over (t1, t2), "
                             "k = 0 for none, or free_t1_t2_k over (t1) for a robot part or movable t1)",
                             "define the region in expert.yaml or rename the predicate", str(path))


def _actions(domain) -> tuple:
    from lamp_pddl.learn.actions import InventedAction

    def atoms(xs):
        return tuple(sorted((a.predicate.name, tuple(v.name for v in a.args)) for a in xs))

    out = []
    for op in domain.operators:
        if op.negative_preconditions:
            raise InputError(f"action {op.name}", "negative preconditions are not supported",
                             "use the pair's _0 relation (in none of its regions) instead of (not ...)")
        changed = sorted({v for _, args in atoms(op.add_effects | op.delete_effects) for v in args})
        out.append(InventedAction(op.name, tuple((v.name, v.type.name) for v in op.parameters),
                                  atoms(op.preconditions), atoms(op.add_effects), atoms(op.delete_effects), 0,
                                  tuple(changed),
                                  tuple((r.predicate.name, r.none.name, r.parameter.name, r.position,
                                         tuple((h.name, g.name) for h, g in r.unless)) for r in op.resets)))
    return tuple(out)
