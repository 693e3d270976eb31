"""The learning pipeline: dataset directory -> :class:`~lamp_pddl.learn.model.LearnedModel`.

A chain of the stage functions (each testable alone)::

    demos -> rest samples (samples) -> regions (regions) -> relations (relations)
          -> abstract traces (relations.Vocabulary.abstract) -> actions (actions) -> model

Only successful demos are learned from: a truncated or aborted demo stops part-way through a
motion, so its last state change is not a completed transition (and the paper, too, learns
from the successful half). The demos used are ``demo_ids`` (default all), then the first
``max_demos`` of those by number, so a run is fully determined by the dataset, the config and
``seed``.
"""
from __future__ import annotations

import shutil
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

from lamp_pddl.dataset import Dataset
from lamp_pddl.errors import InputError
from lamp_pddl.files import write_atomic
from lamp_pddl.learn.actions import ActionConfig, invent_actions, transitions
from lamp_pddl.learn.model import LearnedModel, npz_bytes
from lamp_pddl.learn.objects import MOVABLE, ROBOT, STATIC, held_matrix, learner_objects, trajectory_poses, type_order
from lamp_pddl.learn.regions import RegionConfig, learn_regions
from lamp_pddl.learn.relations import PairVocabulary, Vocabulary, relation_name
from lamp_pddl.learn.relposes import RestConfig
from lamp_pddl.learn.samples import collect, pair_tables

STAGES = ("read demos", "relative poses", "regions", "abstract traces", "actions")


@dataclass(frozen=True)
class LearnConfig:
    seed: int = 0
    max_demos: int | None = None
    demo_ids: tuple[int, ...] | None = None
    """Learn from exactly these demos of the dataset (before ``max_demos``); the evaluation
    draws them from a pool. None: all demos."""
    min_action_fraction: float = 0.03
    """An action needs transitions from at least this fraction of successful demos (and >= 2).
    A demonstrator with a curriculum of many small tasks shows each rarely: Keva's 15 training
    pieces put the cross plank on a pi in 4 of 101 successful demos, and at 5% no action adds
    "plank across two legs", so no pi is reachable. Packing learns the same 6 actions at 3%."""
    rest: RestConfig = field(default_factory=RestConfig)
    regions: RegionConfig = field(default_factory=RegionConfig)
    actions: ActionConfig = field(default_factory=ActionConfig)
    holding_relations: bool = True
    """Invent ``holding_gripper_t`` relations from the recorded grasp channel (see relations)."""
    empty_relations: bool = True
    """Invent ``empty_gripper`` ("holds nothing") for the grippers of those relations."""


def learn(root: str | Path, cfg: LearnConfig = LearnConfig(), quiet: bool = True) -> tuple[LearnedModel, dict]:
    """Learn a model from the dataset at ``root``; returns the model and a statistics dict."""
    from tqdm import tqdm

    times: dict[str, float] = {}
    bar = tqdm(total=len(STAGES), desc="learn", unit="stage", disable=quiet or not sys.stderr.isatty())

    def stage(name: str, t0: float) -> float:
        times[name] = round(time.perf_counter() - t0, 3)
        bar.update(1)
        bar.set_postfix_str(name)
        return time.perf_counter()

    t = time.perf_counter()
    ds = Dataset.open(root)
    m = ds.manifest
    ids = ds.demo_ids()
    if cfg.demo_ids is not None:
        missing = sorted(set(cfg.demo_ids) - set(ids))
        if missing:
            raise InputError("demo_ids", f"demo {missing[0]} is not in the dataset ({len(ids)} demos)",
                             "choose demo numbers the dataset has (`lamp-pddl inspect`)", str(root))
        ids = sorted(set(cfg.demo_ids))
    if cfg.max_demos is not None:
        ids = ids[:cfg.max_demos]
    if not ids:
        raise InputError("demos", "the dataset has no demos", "generate some with `lamp-pddl demos`", str(root))
    demos = [(i, ds.read_demo(i)) for i in ids]
    good = [(i, tr) for i, tr in demos if tr.success]
    if not good:
        raise InputError("demos", f"none of the {len(demos)} demos is successful",
                         "record at least one successful demonstration (success flag set)", str(root))
    objects = learner_objects(m.scene, m.link_frames, str(Path(root) / "manifest.json"))
    tables = pair_tables(objects, m.grippers)
    t = stage("read demos", t)

    samples = collect(objects, tables, m.scene, good, cfg.rest)
    t = stage("relative poses", t)

    rcfg = RegionConfig(**{**asdict(cfg.regions), "seed": cfg.seed})
    pvs = []
    for table in tables:
        feats, dem, ch = samples[table.types].arrays()
        a, b = objects[table.pairs[0][0]], objects[table.pairs[0][1]]
        pvs.append(PairVocabulary(table, tuple(learn_regions(table.types, a, b, feats, dem, ch, len(good), rcfg))))
    holding = frozenset(t.types for t in tables if t.has_channel and objects[t.pairs[0][1]].role == MOVABLE) \
        if cfg.holding_relations else frozenset()
    empty = frozenset(t[0] for t in holding) if cfg.empty_relations else frozenset()
    vocab = Vocabulary(objects, tuple(pvs), holding, empty)
    t = stage("regions", t)

    traces = []
    for i, tr in good:
        steps, states = vocab.abstract(trajectory_poses(objects, m.scene, tr), held_matrix(objects, tr))
        traces.append((i, list(steps), states))
    t = stage("abstract traces", t)

    families = {}
    for pv in vocab.pairs:
        names = tuple(relation_name(pv.table.types, k) for k in range(len(pv.regions) + 1))
        families.update({n: names for n in names})
    trans = transitions(traces)
    acfg = replace(cfg.actions, min_support=max(cfg.actions.min_support,
                                                int(round(cfg.min_action_fraction * len(good)))))
    grasps = frozenset(relation_name(pv.table.types, k) for pv in vocab.pairs if pv.table.has_channel
                       for k, r in enumerate(pv.regions, start=1) if r.channel == 1)
    actions = invent_actions(trans, {o.name: o.type for o in objects}, vocab.none_predicates(),
                             {o.name for o in objects if o.role == ROBOT}, families, acfg,
                             frozenset(o.name for o in objects if o.role == STATIC), grasps, vocab.exclusions())
    t = stage("actions", t)
    bar.close()

    types = tuple(sorted({o.type for o in objects}))
    free_pairs = tuple(pv.table.types for pv in vocab.pairs if objects[pv.table.pairs[0][0]].role != STATIC)
    config = {"seed": cfg.seed, "max_demos": cfg.max_demos,
              "demo_ids": None if cfg.demo_ids is None else sorted(set(cfg.demo_ids)), "min_action_fraction": cfg.min_action_fraction,
              "holding_relations": cfg.holding_relations, "empty_relations": cfg.empty_relations,
              "rest": asdict(cfg.rest), "regions": asdict(rcfg), "actions": asdict(acfg),
              "dataset": {"domain": m.domain, "robot": m.robot, "generator": m.generator, "seed": m.seed,
                          "demos": len(demos), "successful": len(good)}}
    model = LearnedModel(m.domain, types, type_order(objects), {pv.table.types: pv.regions for pv in vocab.pairs},
                         tuple(actions), free_pairs, config, tuple(pv.table.types for pv in vocab.holding),
                         vocab.empty_types)
    stats = {"times": times, "demos": len(demos), "successful": len(good), "transitions": len(trans),
             "steps": sum(tr.n_steps for _, tr in good)}
    return model, stats


def write_model(model: LearnedModel, out: str | Path, report: str) -> Path:
    """Write a model directory atomically: built in a temporary sibling, then renamed into place."""
    import json

    from lamp_pddl.pddl.up_bridge import write_domain_pddl

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.exists() and not (out / "model.json").is_file() and any(out.iterdir()):
        raise InputError("", "exists and is not a model directory", "choose an empty or new output directory",
                         str(out))
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        write_domain_pddl(model.to_domain(), tmp / "domain.pddl")
        write_atomic(tmp / "model.json", json.dumps(model.to_json(), indent=1, sort_keys=True) + "\n")
        write_atomic(tmp / "regions.npz", npz_bytes(model.region_arrays()))
        write_atomic(tmp / "report.md", report)
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old.", dir=out.parent))
            out.rename(old / "m")
            tmp.rename(out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out
