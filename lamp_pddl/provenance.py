"""Which code made a result: a digest of lamp_pddl's own source, recorded with every evaluation row.

An evaluation row is only comparable with another made by the same learner and solver, and a
results directory is often extended over weeks (more demo counts, more seeds) while the code
changes. A row that names its code settles which rows belong together, without trusting notes
or commit messages. The digest covers what decides a result: every ``.py``, ``.pddl`` and
``.yaml`` file of the ``lamp_pddl`` package and of the packages it ships under it
(``lamp_pddl.backends``, ``lamp_pddl.domains``, with the hand-written expert models), by path
relative to its package and content. It does not need git: a source archive or an installed
wheel of the same code gives the same digest. It excludes data (pools, models), which results
name separately (``config.json``'s pool, each row's demo count and seed).
"""
from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path

SOURCE_SUFFIXES = (".py", ".pddl", ".yaml")
PACKAGES = ("lamp_pddl", "lamp_pddl.backends", "lamp_pddl.domains")
DIGEST_LENGTH = 12
"""Hex digits kept: 48 bits. Among a few thousand code states the odds that any two share a
digest are about 1e-8 (birthday bound), and the digest still fits a table column."""


def source_files(root: Path, skip: tuple[Path, ...] = ()) -> list[Path]:
    """The source files under ``root`` (not under a ``skip`` directory) that a digest covers,
    sorted by relative path."""
    files = [p for p in root.rglob("*") if p.is_file() and p.suffix in SOURCE_SUFFIXES
             and "__pycache__" not in p.relative_to(root).parts and not any(d in p.parents for d in skip)]
    return sorted(files, key=lambda p: p.relative_to(root).as_posix())


def tree_digest(roots: dict[str, Path], skip: dict[str, tuple[Path, ...]] | None = None) -> str:
    """SHA-256 (first :data:`DIGEST_LENGTH` hex digits) of the named trees' source files.

    Each file enters as its tree name, relative path, length and bytes, so moving, renaming or
    editing any file changes the digest, and no two trees' files can be confused. ``skip``: per
    tree, directories left out (a subpackage hashed as a tree of its own).
    """
    h = hashlib.sha256()
    for name in sorted(roots):
        root = roots[name]
        for path in source_files(root, (skip or {}).get(name, ())):
            data = path.read_bytes()
            h.update(f"{name}\0{path.relative_to(root).as_posix()}\0{len(data)}\0".encode())
            h.update(data)
    return h.hexdigest()[:DIGEST_LENGTH]


def package_roots() -> dict[str, Path]:
    """Directory of each package in :data:`PACKAGES`, as this interpreter imports them."""
    import importlib

    return {name: Path(importlib.import_module(name).__file__).resolve().parent for name in PACKAGES}


@lru_cache(maxsize=1)
def code_digest() -> str:
    """The digest of the lamp_pddl code this process runs (computed once per process).

    A source checkout keeps ``backends/`` and ``domains/`` beside ``lamp_pddl/``; an installed
    wheel puts them inside it. Either way each file is hashed once, in its own package's tree,
    so both layouts of the same code give the same digest.
    """
    roots = package_roots()
    own = roots["lamp_pddl"]
    nested = tuple(r for n, r in roots.items() if n != "lamp_pddl" and own in r.parents)
    return tree_digest(roots, {"lamp_pddl": nested})
