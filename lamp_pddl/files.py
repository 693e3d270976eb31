"""File I/O shared by every stage: safe YAML/JSON reading and atomic writing.

Nothing is ever unpickled. Writes go to a temporary file in the target's folder and are
renamed into place, so a crash or a full disk never leaves a half-written file and never
destroys the previous version.
"""
from __future__ import annotations

import json
import os
import tempfile
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from lamp_pddl.errors import InputError
from lamp_pddl.scene import Scene


def write_atomic(path: str | Path, data: str | bytes) -> Path:
    """Write ``data`` to ``path`` via a temporary sibling and ``os.replace``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data.encode() if isinstance(data, str) else data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def read_mapping(path: str | Path) -> dict[str, Any]:
    """Parse a YAML or JSON file that must hold a mapping; errors name the file and line."""
    path = Path(path)
    if not path.is_file():
        raise InputError("", "file not found", "check the path", str(path))
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise InputError("", "not a text file (binary data where YAML or JSON was expected)",
                         "give the YAML or JSON file here (check the order of the arguments)", str(path)) from None
    try:
        data = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as exc:
        raise InputError("", f"not valid {'JSON' if path.suffix == '.json' else 'YAML'}: {exc}",
                         "fix the syntax at the position given", str(path)) from None
    if not isinstance(data, dict):
        raise InputError("", f"expected a mapping at the top level, got {type(data).__name__}",
                         "the file must start with key: value lines", str(path))
    return data


NPZ_SIGNATURE = b"PK\x03\x04"
"""The zip local-file header every ``.npz`` starts with (numpy reads anything else as a pickle)."""


def read_npz(path: str | Path, fix: str, missing_fix: str = "check the path") -> dict[str, np.ndarray]:
    """Every array of a ``.npz`` file, loaded without pickles; defects raise InputError naming the file.

    numpy takes a file that is neither a zip nor a ``.npy`` for a pickle and refuses it with a
    message about pickled data, which misleads about a truncated or foreign file; the signature is
    checked first so the error says what the file is not. ``fix`` tells the user how to get a good
    file back (which command writes it); ``missing_fix``, what to do when there is none."""
    path = Path(path)
    if not path.is_file():
        raise InputError("", "file not found", missing_fix, str(path))
    with open(path, "rb") as fh:
        head = fh.read(len(NPZ_SIGNATURE))
    if head != NPZ_SIGNATURE:
        what = "empty" if not head else "not an .npz archive (a .npz is a zip of .npy arrays)"
        raise InputError("", what, fix, str(path))
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except (zipfile.BadZipFile, OSError, ValueError, EOFError, KeyError) as exc:
        raise InputError("", f"not a readable .npz ({type(exc).__name__}: {exc})", fix, str(path)) from None


def load_scene(path: str | Path) -> Scene:
    """Read a scene file (YAML or JSON, schema ``lamp_pddl.scene/1``)."""
    return Scene.from_dict(read_mapping(path), source=str(path))


def save_scene(scene: Scene, path: str | Path) -> Path:
    """Write ``scene`` as YAML (or JSON if ``path`` ends in .json), atomically."""
    path = Path(path)
    data = scene.to_dict()
    text = json.dumps(data, indent=2) + "\n" if path.suffix == ".json" else yaml.safe_dump(data, sort_keys=False)
    return write_atomic(path, text)
