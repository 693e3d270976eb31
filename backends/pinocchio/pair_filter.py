"""Self-collision pairs that never collide, found by sampling (as MoveIt's setup assistant does).

Tiago has no SRDF; after removing adjacent links it still has ~1000 self pairs, 60% of which
never touch anywhere in the joint space. Checking them costs more than half of every
collision query, so they are listed once, offline, in ``data/<robot>_never_pairs.json`` and
skipped at load. Regenerate (deterministic for a given seed and sample count) with::

    python -m lamp_pddl.backends.pinocchio.pair_filter tiago --samples 20000

A pair is listed only if it collided in none of the samples; pairs colliding even once stay.
"""
from __future__ import annotations

import argparse
import json
import os
import tempfile
from pathlib import Path

import numpy as np
import pinocchio as pin

DATA = Path(__file__).with_name("data")
SCHEMA = "lamp_pddl.never_pairs/1"


def never_pairs_path(robot: str) -> Path:
    return DATA / f"{robot}_never_pairs.json"


def load_never_pairs(robot: str) -> set[frozenset[str]]:
    path = never_pairs_path(robot)
    if not path.is_file():
        return set()
    data = json.loads(path.read_text())
    if data.get("schema") != SCHEMA:
        raise ValueError(f"{path}: schema {data.get('schema')!r} is not {SCHEMA}; regenerate it")
    return {frozenset(p) for p in data["pairs"]}


def sample_never_pairs(robot_name: str, samples: int, seed: int) -> list[list[str]]:
    from lamp_pddl.backends.pinocchio.robots import ROBOT_BUILDERS
    from lamp_pddl.geometry import Pose

    robot = ROBOT_BUILDERS[robot_name](Pose.identity(), use_never_pairs=False)
    model, cmodel = robot.model, robot.collision
    probe = pin.GeometryModel()
    for g in cmodel.geometryObjects:
        probe.addGeometryObject(g)
    for i, j in robot.self_pairs:
        probe.addCollisionPair(pin.CollisionPair(i, j))
    data, pdata = model.createData(), probe.createData()
    hits = np.zeros(len(robot.self_pairs), dtype=np.int64)
    rng = np.random.default_rng(seed)
    lower, upper = robot.lower.copy(), robot.upper.copy()
    for _ in range(samples):
        pin.computeCollisions(model, data, probe, pdata, robot.to_pin(rng.uniform(lower, upper)), False)
        hits += np.fromiter((r.isCollision() for r in pdata.collisionResults), bool, len(hits))
    names = [g.name for g in cmodel.geometryObjects]
    return sorted(sorted((names[i], names[j])) for (i, j), h in zip(robot.self_pairs, hits) if h == 0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("robot")
    parser.add_argument("--samples", type=int, default=20000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    pairs = sample_never_pairs(args.robot, args.samples, args.seed)
    DATA.mkdir(exist_ok=True)
    out = never_pairs_path(args.robot)
    payload = {"schema": SCHEMA, "robot": args.robot, "samples": args.samples, "seed": args.seed, "pairs": pairs}
    fd, tmp = tempfile.mkstemp(dir=DATA, suffix=".tmp")
    with os.fdopen(fd, "w") as fh:
        json.dump(payload, fh, indent=1)
        fh.write("\n")
    os.replace(tmp, out)
    print(f"{out}: {len(pairs)} never-colliding pairs from {args.samples} samples")


if __name__ == "__main__":
    main()
