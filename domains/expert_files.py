"""Pieces shared by the generators of the hand-written slot models (``domains/*/expert_model.py``).

Both the Jenga and the Keva generator print one placement action per slot and write the model's
two files; the action's PDDL layout and the atomic write are the same for both.
"""
from __future__ import annotations

import sys
from pathlib import Path


def action_text(comment: str, name: str, parameters: str, pre: list[str], add: list[str], dele: list[str]) -> str:
    """One STRIPS action as the generators print it: a comment line, then the action."""
    return (f"\n ; {comment}\n"
            f" (:action {name}\n"
            f"  :parameters ({parameters})\n"
            f"  :precondition (and {' '.join(pre)})\n"
            f"  :effect (and {' '.join(add)}\n"
            f"               {' '.join(f'(not {d})' for d in dele)}))\n")


def write_model(directory: Path, expert_yaml: str, domain_pddl: str) -> None:
    """Write ``expert.yaml`` and ``domain.pddl`` into ``directory``, each to a temporary file first."""
    from lamp_pddl.files import write_atomic

    write_atomic(directory / "expert.yaml", expert_yaml)
    write_atomic(directory / "domain.pddl", domain_pddl)


def target(module_file: str) -> Path:
    """The directory a generator run as a script writes: its first argument, else ``expert/`` beside it."""
    return Path(sys.argv[1]) if len(sys.argv) > 1 else Path(module_file).parent / "expert"
