"""The demonstration dataset format: what a robot recorded, and nothing more.

A dataset is a directory::

    manifest.json        schema, domain, robot, backend, the scene (every body's name, type,
                         shape and size; fixed poses), joint names and kinds, recorded link
                         frames, grippers, path resolution, seed, generator version
    demos/NNNNN.npz      one trajectory per demonstration (loaded with allow_pickle=False)
    tasks/NNNNN.yaml     the training task of each demo, for validation only

A trajectory (:class:`Trajectory`) holds, per step ``t``: the pose of every movable body
(``poses[t, b]``, ``[x, y, z, qx, qy, qz, qw]``), the pose of every recorded robot link frame
(``link_poses[t, l]``), the joint values (``joints[t]``), the object each gripper holds
(``held[t, g]``, an index into ``bodies`` or -1), and one ``success`` flag. Nothing in it names
segments, actions or predicates: the learner has to invent those.

To convert pose logs of a real robot, build :class:`Trajectory` objects from arrays and write
them with :meth:`Dataset.write_demo`; any reader then treats them like generated demos.
"""
from __future__ import annotations

import io
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, Mapping

import numpy as np

from lamp_pddl.errors import InputError
from lamp_pddl.files import read_npz, write_atomic
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import Scene, WorldState

DATASET_SCHEMA = "lamp_pddl.dataset/1"
DEMO_SCHEMA = "lamp_pddl.demo/1"
QUAT_FILE_TOLERANCE = 1e-5
_DEMO_ID = re.compile(r"^\d{5}$")


@dataclass(frozen=True, eq=False)
class Trajectory:
    """One recorded demonstration or refined plan; see the module docstring for the arrays."""

    bodies: tuple[str, ...]
    links: tuple[str, ...]
    grippers: tuple[str, ...]
    poses: np.ndarray
    link_poses: np.ndarray
    joints: np.ndarray
    held: np.ndarray
    success: bool
    meta: Mapping[str, Any] = field(default_factory=dict)
    """Free-form JSON-serialisable facts (e.g. ``{"truncated_after": 3}``); never read by learners."""

    def __post_init__(self):
        check_trajectory(self)

    @property
    def n_steps(self) -> int:
        return int(self.joints.shape[0])

    def state(self, t: int) -> WorldState:
        poses = {b: Pose.normalized(self.poses[t, i, :3], self.poses[t, i, 3:]) for i, b in enumerate(self.bodies)}
        return WorldState(poses, tuple(self.joints[t]), self._held_at(t))

    def _held_at(self, t: int) -> dict[str, str | None]:
        return {g: (self.bodies[k] if k >= 0 else None) for g, k in zip(self.grippers, self.held[t])}

    def states(self):
        """``state(t)`` for every step, in order, with the poses normalised once for the whole
        array (the same numbers as :meth:`state`; the validator walks tens of thousands)."""
        q = self.poses[..., 3:]
        norm = np.linalg.norm(q, axis=-1, keepdims=True)
        if not (np.all(np.isfinite(self.poses)) and np.all(norm >= 1e-9)):
            yield from (self.state(t) for t in range(self.n_steps))  # let state() name the bad value
            return
        q = q / norm
        q = np.where(q[..., 3:] < 0.0, -q, q)
        pos = self.poses[..., :3].tolist()
        quat = q.tolist()
        for t in range(self.n_steps):
            poses = {b: Pose._checked(tuple(pos[t][i]), tuple(quat[t][i])) for i, b in enumerate(self.bodies)}
            yield WorldState(poses, tuple(self.joints[t]), self._held_at(t))

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Trajectory) and self.bodies == other.bodies and self.links == other.links
                and self.grippers == other.grippers and self.success == other.success
                and dict(self.meta) == dict(other.meta)
                and all(np.array_equal(getattr(self, k), getattr(other, k))
                        for k in ("poses", "link_poses", "joints", "held")))

    @staticmethod
    def from_states(states: list[WorldState], link_poses: list[Mapping[str, Pose]], success: bool,
                    meta: Mapping[str, Any] | None = None) -> "Trajectory":
        """Build from world states and the recorded link frames of each state."""
        if not states:
            raise InputError("states", "a trajectory needs at least one state", "record at least one step")
        bodies = tuple(sorted(states[0].poses))
        links = tuple(sorted(link_poses[0]))
        grippers = tuple(sorted(states[0].held))
        index = {b: i for i, b in enumerate(bodies)}
        poses = np.array([[s.poses[b].to_array() for b in bodies] for s in states]).reshape(len(states), len(bodies), 7)
        lp = np.array([[lk[n].to_array() for n in links] for lk in link_poses]).reshape(len(states), len(links), 7)
        held = np.array([[index[s.held[g]] if s.held.get(g) else -1 for g in grippers] for s in states],
                        dtype=np.int32).reshape(len(states), len(grippers))
        return Trajectory(bodies, links, grippers, poses, lp, np.array([s.joints for s in states]), held,
                          bool(success), dict(meta or {}))

    # ------------------------------------------------------------------ npz
    def to_npz_bytes(self) -> bytes:
        buf = io.BytesIO()
        np.savez_compressed(
            buf, schema=np.array(DEMO_SCHEMA), bodies=np.array(self.bodies, dtype=str),
            links=np.array(self.links, dtype=str), grippers=np.array(self.grippers, dtype=str),
            poses=self.poses, link_poses=self.link_poses, joints=self.joints, held=self.held,
            success=np.array(self.success), meta=np.array(json.dumps(dict(self.meta), sort_keys=True)))
        return buf.getvalue()

    @staticmethod
    def load(path: str | Path) -> "Trajectory":
        """Read a trajectory ``.npz``; any defect raises InputError naming the file and array."""
        path = Path(path)
        arrays = read_npz(path, "the file is truncated or corrupt: delete it and regenerate/re-record it")
        try:
            return _from_arrays(arrays)
        except InputError as err:
            raise err.within(None, str(path)) from None


def _from_arrays(a: dict[str, np.ndarray]) -> Trajectory:
    required = ("schema", "bodies", "links", "grippers", "poses", "link_poses", "joints", "held", "success")
    for key in required:
        if key not in a:
            raise InputError(key, "missing array", f"write the trajectory with lamp_pddl ({DEMO_SCHEMA})")
    schema = str(a["schema"])
    if schema != DEMO_SCHEMA:
        raise InputError("schema", f"unsupported trajectory schema {schema!r}",
                         f"convert it to {DEMO_SCHEMA} or use the lamp_pddl version that wrote it")
    meta = json.loads(str(a["meta"])) if "meta" in a else {}
    return Trajectory(tuple(str(x) for x in a["bodies"]), tuple(str(x) for x in a["links"]),
                      tuple(str(x) for x in a["grippers"]), a["poses"], a["link_poses"], a["joints"],
                      a["held"], bool(a["success"]), meta)


def _check_pose_array(arr: np.ndarray, name: str, shape: tuple[int, ...]) -> np.ndarray:
    arr = np.asarray(arr)
    if arr.dtype.kind not in "fi" or arr.shape != shape:
        raise InputError(name, f"expected a float array of shape {shape}, got {arr.dtype} {arr.shape}",
                         "write poses as [x, y, z, qx, qy, qz, qw] per body and step")
    arr = arr.astype(float)
    bad = ~np.isfinite(arr)
    if bad.any():
        t, *rest = np.argwhere(bad)[0]
        raise InputError(f"{name}[{t}]", f"non-finite value at step {t}", "replace NaN/inf poses")
    if arr.size:
        norms = np.linalg.norm(arr[..., 3:], axis=-1)
        off = np.abs(norms - 1.0) > QUAT_FILE_TOLERANCE
        if off.any():
            t = np.argwhere(off)[0][0]
            raise InputError(f"{name}[{t}]", f"quaternion norm {norms[tuple(np.argwhere(off)[0])]:.6f} at step {t}",
                             "normalise the quaternions before writing")
    return arr


def check_trajectory(tr: Trajectory) -> None:
    """Validate shapes, finiteness, quaternions and held indices (called on construction)."""
    joints = np.asarray(tr.joints)
    if joints.ndim != 2 or joints.dtype.kind not in "fi":
        raise InputError("joints", f"expected a (steps, dof) float array, got {joints.dtype} {joints.shape}",
                         "write one joint vector per step")
    T = joints.shape[0]
    if T == 0:
        raise InputError("joints", "the trajectory has no steps", "record at least one step")
    if not np.all(np.isfinite(joints)):
        t = int(np.argwhere(~np.isfinite(joints))[0][0])
        raise InputError(f"joints[{t}]", f"non-finite joint value at step {t}", "replace NaN/inf values")
    object.__setattr__(tr, "joints", joints.astype(float))
    object.__setattr__(tr, "poses", _check_pose_array(tr.poses, "poses", (T, len(tr.bodies), 7)))
    object.__setattr__(tr, "link_poses", _check_pose_array(tr.link_poses, "link_poses", (T, len(tr.links), 7)))
    held = np.asarray(tr.held)
    if held.shape != (T, len(tr.grippers)) or held.dtype.kind not in "iu":
        raise InputError("held", f"expected an int array of shape {(T, len(tr.grippers))}, got {held.dtype} {held.shape}",
                         "store per step and gripper the held body's index, or -1")
    if held.size and (held.min() < -1 or held.max() >= len(tr.bodies)):
        t = int(np.argwhere((held < -1) | (held >= len(tr.bodies)))[0][0])
        raise InputError(f"held[{t}]", f"body index out of range at step {t}", f"use -1 or 0..{len(tr.bodies) - 1}")
    object.__setattr__(tr, "held", held.astype(np.int32))
    for name, names in (("bodies", tr.bodies), ("links", tr.links), ("grippers", tr.grippers)):
        if len(set(names)) != len(names):
            raise InputError(name, f"duplicate names in {list(names)}", "name every body/link/gripper once")


# ---------------------------------------------------------------------- dataset directory
@dataclass(frozen=True)
class Manifest:
    domain: str
    robot: str
    backend: str
    scene: Scene
    joint_names: tuple[str, ...]
    joint_kinds: tuple[str, ...]
    link_frames: tuple[str, ...]
    grippers: tuple[str, ...]
    resolution: Mapping[str, float]
    seed: int
    generator: str

    def to_dict(self) -> dict[str, Any]:
        return {"schema": DATASET_SCHEMA, "domain": self.domain, "robot": self.robot, "backend": self.backend,
                "scene": self.scene.to_dict(), "joint_names": list(self.joint_names),
                "joint_kinds": list(self.joint_kinds), "link_frames": list(self.link_frames),
                "grippers": list(self.grippers), "resolution": dict(self.resolution), "seed": self.seed,
                "generator": self.generator}

    @staticmethod
    def from_dict(d: Any, source: str) -> "Manifest":
        if not isinstance(d, dict):
            raise InputError("", "manifest must be a JSON object", "regenerate the dataset", source)
        if d.get("schema") != DATASET_SCHEMA:
            raise InputError("schema", f"unsupported dataset schema {d.get('schema')!r}",
                             f"this lamp_pddl reads {DATASET_SCHEMA}", source)
        keys = ("domain", "robot", "backend", "scene", "joint_names", "joint_kinds", "link_frames", "grippers",
                "resolution", "seed", "generator")
        for k in keys:
            if k not in d:
                raise InputError(k, "missing", f"add '{k}' (see lamp_pddl.dataset)", source)
        try:
            scene = Scene.from_dict(d["scene"])
        except InputError as err:
            raise err.within("scene", source) from None
        return Manifest(d["domain"], d["robot"], d["backend"], scene, tuple(d["joint_names"]),
                        tuple(d["joint_kinds"]), tuple(d["link_frames"]), tuple(d["grippers"]),
                        dict(d["resolution"]), int(d["seed"]), str(d["generator"]))


class Dataset:
    """Read and write a dataset directory (see the module docstring)."""

    def __init__(self, root: str | Path, manifest: Manifest):
        self.root = Path(root)
        self.manifest = manifest

    @staticmethod
    def create(root: str | Path, manifest: Manifest) -> "Dataset":
        """Create (or re-open, if the manifest is identical) a dataset directory."""
        root = Path(root)
        path = root / "manifest.json"
        text = json.dumps(manifest.to_dict(), indent=2, sort_keys=True) + "\n"
        if path.exists():
            if path.read_text() != text:
                raise InputError("", "a different dataset already exists here",
                                 "choose another output directory or delete this one", str(path))
        else:
            write_atomic(path, text)
        (root / "demos").mkdir(parents=True, exist_ok=True)
        (root / "tasks").mkdir(exist_ok=True)
        return Dataset(root, manifest)

    @staticmethod
    def open(root: str | Path) -> "Dataset":
        root = Path(root)
        path = root / "manifest.json"
        if not path.is_file():
            raise InputError("", "no manifest.json", "point at a dataset directory made by `lamp-pddl demos`", str(root))
        try:
            data = json.loads(path.read_text())
        except json.JSONDecodeError as exc:
            raise InputError("", f"not valid JSON: {exc}", "regenerate the dataset", str(path)) from None
        return Dataset(root, Manifest.from_dict(data, str(path)))

    def demo_path(self, index: int) -> Path:
        return self.root / "demos" / f"{index:05d}.npz"

    def task_path(self, index: int) -> Path:
        return self.root / "tasks" / f"{index:05d}.yaml"

    def demo_ids(self) -> list[int]:
        """Indices of the complete demos present, sorted (temporary files are ignored)."""
        return sorted(int(p.stem) for p in (self.root / "demos").glob("*.npz") if _DEMO_ID.match(p.stem))

    def write_demo(self, index: int, traj: Trajectory) -> Path:
        m = self.manifest
        if traj.links != tuple(sorted(m.link_frames)) or traj.grippers != tuple(sorted(m.grippers)):
            raise InputError("links", f"trajectory frames {traj.links}/{traj.grippers} differ from the manifest's",
                             "record exactly the manifest's link frames and grippers")
        if set(traj.bodies) != set(m.scene.movable_names()):
            raise InputError("bodies", "trajectory bodies differ from the scene's movable objects",
                             "record a pose for every movable object, and only those")
        if traj.joints.shape[1] != len(m.joint_names):
            raise InputError("joints", f"{traj.joints.shape[1]} joint values per step, manifest has "
                             f"{len(m.joint_names)}", "record the manifest's joints")
        return write_atomic(self.demo_path(index), traj.to_npz_bytes())

    def read_demo(self, index: int) -> Trajectory:
        traj = Trajectory.load(self.demo_path(index))
        if set(traj.bodies) != set(self.manifest.scene.movable_names()):
            unknown = sorted(set(traj.bodies) - set(self.manifest.scene.movable_names()))
            raise InputError("bodies", f"unknown or missing bodies (unknown: {unknown})",
                             "the demo does not belong to this dataset's scene", str(self.demo_path(index)))
        return traj

    def __iter__(self) -> Iterator[tuple[int, Trajectory]]:
        for i in self.demo_ids():
            yield i, self.read_demo(i)
