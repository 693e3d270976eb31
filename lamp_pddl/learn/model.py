"""The learned world model: invented relations (with their regions) and actions, on disk.

A model directory holds::

    domain.pddl     the typed PDDL domain, written through unified-planning's PDDLWriter
    model.json      schema, domain name, types, type order, relations (type pair, channel,
                    threshold, support), free and holding pairs, empty-gripper types,
                    actions, the learning configuration (a model without ``holding_pairs``
                    or ``empty_types`` has none of those relations)
    regions.npz     every region's mixture parameters and stored samples (allow_pickle=False)
    report.md       what was invented, in words, and how long each stage took

``model.json``, ``regions.npz`` and ``domain.pddl`` depend only on the data and the seed (no
timings, sorted keys), so learning twice gives byte-identical files. :func:`load_model` reads
a directory back into an equal :class:`LearnedModel`.
"""
from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from lamp_pddl.errors import InputError
from lamp_pddl.files import read_mapping, read_npz
from lamp_pddl.learn.actions import InventedAction
from lamp_pddl.learn.objects import LearnerObject
from lamp_pddl.learn.regions import Region
from lamp_pddl.learn.relations import PairVocabulary, Vocabulary, empty_name, free_name, holding_name, relation_name
from lamp_pddl.learn.samples import pair_tables

MODEL_SCHEMA = "lamp_pddl.model/2"
"""/2: a movable box's relative poses are folded keeping the world vertical (relposes); the regions
of a /1 model are in other frames, so it is refused, not misread."""
_REGION_ARRAYS = ("weights", "means", "covariances", "centroid", "samples")


@dataclass(frozen=True, eq=False)
class LearnedModel:
    domain_name: str
    types: tuple[str, ...]
    type_order: tuple[str, ...]
    regions: dict[tuple[str, str], tuple[Region, ...]]
    actions: tuple[InventedAction, ...]
    free_pairs: tuple[tuple[str, str], ...]
    """Type pairs whose regions have free-volume relations."""
    config: dict[str, Any]
    holding_pairs: tuple[tuple[str, str], ...] = ()
    """Gripper type pairs with a ``holding_t1_t2`` relation (the recorded grasp channel)."""
    empty_types: tuple[str, ...] = ()
    """Gripper types with an ``empty_t`` relation (holds nothing, from the same channel)."""

    # ------------------------------------------------------------------ vocabulary
    def vocabulary(self, objects: tuple[LearnerObject, ...], grippers: tuple[str, ...]) -> Vocabulary:
        """The model's relations over the objects of any scene (e.g. a test task)."""
        pvs = [PairVocabulary(t, self.regions[t.types]) for t in pair_tables(objects, grippers)
               if t.types in self.regions]
        return Vocabulary(objects, tuple(pvs), frozenset(self.holding_pairs), frozenset(self.empty_types),
                          frozenset(self.free_pairs))

    def predicate_signatures(self) -> list[tuple[str, tuple[str, ...]]]:
        out = []
        for types in sorted(self.regions):
            out += [(relation_name(types, k), types) for k in range(len(self.regions[types]) + 1)]
        for types in sorted(self.free_pairs):
            out += [(free_name(types, k), (types[0],)) for k in range(1, len(self.regions[types]) + 1)]
        out += [(holding_name(types), types) for types in sorted(self.holding_pairs)]
        out += [(empty_name(t), (t,)) for t in sorted(self.empty_types)]
        return out

    def relation_support(self) -> dict[str, float]:
        """Fraction of successful demos that visit each region relation (for relaxation order)."""
        return {relation_name(t, k): r.support for t, rs in self.regions.items() for k, r in enumerate(rs, 1)}

    # ------------------------------------------------------------------ PDDL
    def to_domain(self):
        from lamp_pddl.pddl.structs import Domain, LiftedAtom, LiftedOperator, Predicate, Reset, Type, Variable

        types = {t: Type(t) for t in self.types}
        preds = {n: Predicate(n, tuple(types[t] for t in ts)) for n, ts in self.predicate_signatures()}
        ops = []
        for a in self.actions:
            var = {v: Variable(v, types[t]) for v, t in a.parameters}

            def atoms(xs):
                return frozenset(LiftedAtom(preds[p], tuple(var[v] for v in args)) for p, args in xs)

            resets = tuple(Reset(preds[p], preds[none], var[v], pos, tuple((preds[h], var[g]) for h, g in unless))
                           for p, none, v, pos, unless in a.resets)
            ops.append(LiftedOperator(a.name, tuple(var[v] for v, _ in a.parameters), atoms(a.preconditions),
                                      atoms(a.add_effects), atoms(a.delete_effects), resets=resets))
        return Domain(self.domain_name, tuple(types.values()), tuple(preds.values()), tuple(ops))

    # ------------------------------------------------------------------ files
    def to_json(self) -> dict[str, Any]:
        rels = []
        for types in sorted(self.regions):
            for k, r in enumerate(self.regions[types], start=1):
                rels.append({"name": relation_name(types, k), "types": list(types), "index": k,
                             "channel": r.channel, "threshold": r.threshold, "support": r.support,
                             "n_samples": r.n_samples, "n_components": int(len(r.weights))})
        acts = [{"name": a.name, "parameters": [list(p) for p in a.parameters],
                 "preconditions": [_atom_json(x) for x in a.preconditions],
                 "add_effects": [_atom_json(x) for x in a.add_effects],
                 "delete_effects": [_atom_json(x) for x in a.delete_effects],
                 "support": a.support, "changed": list(a.changed),
                 **({"resets": [[p, n, v, pos, [list(u) for u in un]] for p, n, v, pos, un in a.resets]}
                    if a.resets else {})} for a in self.actions]
        return {"schema": MODEL_SCHEMA, "domain": self.domain_name, "types": list(self.types),
                "type_order": list(self.type_order), "relations": rels,
                "free_pairs": [list(p) for p in self.free_pairs],
                "holding_pairs": [list(p) for p in sorted(self.holding_pairs)],
                **({"empty_types": sorted(self.empty_types)} if self.empty_types else {}),
                "actions": acts, "config": self.config}

    def region_arrays(self) -> dict[str, np.ndarray]:
        out = {}
        for types in sorted(self.regions):
            for k, r in enumerate(self.regions[types], start=1):
                for key in _REGION_ARRAYS:
                    out[f"{relation_name(types, k)}.{key}"] = np.asarray(getattr(r, key), dtype=np.float64)
        return out

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, LearnedModel) or self.to_json() != other.to_json():
            return False
        a, b = self.region_arrays(), other.region_arrays()
        return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def _atom_json(atom) -> list:
    return [atom[0], list(atom[1])]


def npz_bytes(arrays: dict[str, np.ndarray]) -> bytes:
    """Deterministic ``.npz`` bytes (fixed entry order and timestamps, no pickles)."""
    import zipfile

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name in sorted(arrays):
            arr = io.BytesIO()
            np.lib.format.write_array(arr, np.ascontiguousarray(arrays[name]), allow_pickle=False)
            info = zipfile.ZipInfo(name + ".npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            zf.writestr(info, arr.getvalue())
    return buf.getvalue()


def load_model(directory: str | Path) -> LearnedModel:
    """Read a model directory written by ``lamp-pddl learn``; defects raise InputError."""
    directory = Path(directory)
    path = directory / "model.json"
    if not path.is_file():
        raise InputError("", "no model.json", "point at a directory written by `lamp-pddl learn`", str(directory))
    d = read_mapping(path)
    if d.get("schema") != MODEL_SCHEMA:
        raise InputError("schema", f"unsupported model schema {d.get('schema')!r}",
                         f"this lamp_pddl reads {MODEL_SCHEMA}; re-run `lamp-pddl learn`", str(path))
    npz = directory / "regions.npz"
    relearn = "re-run `lamp-pddl learn` to write the region arrays again"
    arrays = read_npz(npz, relearn, relearn)
    try:
        regions: dict[tuple[str, str], list[Region]] = {}
        for rel in d["relations"]:
            types = (rel["types"][0], rel["types"][1])
            name = rel["name"]
            a = {k: arrays[f"{name}.{k}"] for k in _REGION_ARRAYS}
            regions.setdefault(types, []).append(Region(
                types, int(rel["channel"]), a["weights"], a["means"], a["covariances"], float(rel["threshold"]),
                float(rel["support"]), int(rel["n_samples"]), a["centroid"], a["samples"]))
        actions = tuple(InventedAction(
            x["name"], tuple((p[0], p[1]) for p in x["parameters"]),
            tuple((p, tuple(args)) for p, args in x["preconditions"]),
            tuple((p, tuple(args)) for p, args in x["add_effects"]),
            tuple((p, tuple(args)) for p, args in x["delete_effects"]), int(x["support"]), tuple(x["changed"]),
            tuple((p, n, v, int(pos), tuple((h, g) for h, g in un)) for p, n, v, pos, un in x.get("resets", [])))
            for x in d["actions"])
        return LearnedModel(d["domain"], tuple(d["types"]), tuple(d["type_order"]),
                            {t: tuple(rs) for t, rs in regions.items()}, actions,
                            tuple((p[0], p[1]) for p in d["free_pairs"]), dict(d["config"]),
                            tuple((p[0], p[1]) for p in d.get("holding_pairs", [])),
                            tuple(str(t) for t in d.get("empty_types", [])))
    except (KeyError, TypeError, IndexError, ValueError) as exc:
        raise InputError("", f"malformed model ({type(exc).__name__}: {exc})", "re-run `lamp-pddl learn`",
                         str(path)) from None
