"""The evaluation's record file ``runs.jsonl``: one JSON line per solve, appended as solves finish.

A line is a flat mapping with ``schema`` ``lamp_pddl.eval/1``. Lines are appended with a flush
and an fsync, so an interrupted evaluation loses at most the line being written; reading drops
such a torn last line (and :func:`repair` rewrites the file without it before appending again),
while a bad line anywhere else is an error naming the file and line, since it means the file was
edited or mixed up with another.
"""
from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Iterable

from lamp_pddl.errors import InputError
from lamp_pddl.files import write_atomic

SCHEMA = "lamp_pddl.eval/1"
REQUIRED = ("domain", "model", "demos", "seed", "task", "n_objects", "status", "success", "times")
MODELS = ("learned", "expert")


def run_key(row: dict[str, Any]) -> tuple:
    """What identifies a solve: the model (kind, demo count, seed) and the task."""
    return (row["model"], row["demos"], row["seed"], row["task"])


def model_label(model: str, demos: int | None, seed: int) -> str:
    """Directory name of a model's solves: ``learned/n40_s0`` or ``expert/s0``."""
    return f"learned/n{demos}_s{seed}" if model == "learned" else f"expert/s{seed}"


def _check(row: Any, path: Path, line: int) -> dict[str, Any]:
    where = f"line {line}"
    if not isinstance(row, dict):
        raise InputError(where, f"expected a JSON object, got {type(row).__name__}",
                         "keep runs.jsonl as written by `lamp-pddl evaluate`", str(path))
    if row.get("schema") != SCHEMA:
        raise InputError(f"{where}.schema", f"is {row.get('schema')!r}, expected {SCHEMA!r}",
                         "evaluate into a new results directory", str(path))
    missing = [k for k in REQUIRED if k not in row]
    if missing:
        raise InputError(f"{where}.{missing[0]}", "missing", "keep runs.jsonl as written by `lamp-pddl evaluate`",
                         str(path))
    if row["model"] not in MODELS:
        raise InputError(f"{where}.model", f"is {row['model']!r}, expected one of {', '.join(MODELS)}",
                         "keep runs.jsonl as written by `lamp-pddl evaluate`", str(path))
    return row


def _parse(path: Path) -> tuple[list[dict[str, Any]], bool]:
    """The rows, and whether a torn last line was dropped."""
    if not path.is_file():
        return [], False
    lines = path.read_text().split("\n")
    torn = bool(lines and lines[-1])  # every complete line ends with a newline
    if not torn:
        lines = lines[:-1]
    rows = []
    for i, text in enumerate(lines, start=1):
        last = i == len(lines)
        try:
            rows.append(_check(json.loads(text), path, i))
        except json.JSONDecodeError as exc:
            if last and torn:
                return rows, True
            raise InputError(f"line {i}", f"not valid JSON: {exc}",
                             "delete the line (its solve is redone on the next run)", str(path)) from None
    if torn:  # a complete JSON object without its newline: keep it, the newline is restored on repair
        return rows, True
    return rows, False


def read_runs(path: str | Path) -> list[dict[str, Any]]:
    """Every complete row of ``path`` (none if the file does not exist)."""
    return _parse(Path(path))[0]


def repair(path: str | Path) -> list[dict[str, Any]]:
    """Read ``path``, rewriting it atomically without a torn last line; returns its rows."""
    path = Path(path)
    rows, torn = _parse(path)
    if torn:
        write_atomic(path, "".join(dumps(r) + "\n" for r in rows))
    return rows


def dumps(row: dict[str, Any]) -> str:
    return json.dumps(row, sort_keys=True)


def append(path: str | Path, rows: Iterable[dict[str, Any]]) -> None:
    """Append rows, each a full line, flushed to disk before returning."""
    with open(path, "a") as fh:
        for row in rows:
            fh.write(dumps(dict(row, schema=SCHEMA)) + "\n")
        fh.flush()
        os.fsync(fh.fileno())
