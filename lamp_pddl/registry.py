"""Name -> implementation registries with lazy imports and Python entry points.

Importing lamp_pddl never imports a simulator: a registry stores ``"module:attr"`` strings and
imports on first use. Third-party packages add entries through the entry-point group of the
registry (``lamp_pddl.backends`` for backends), or at run time with :meth:`Registry.register`.
"""
from __future__ import annotations

import importlib
from importlib.metadata import entry_points
from typing import Any, Callable

from lamp_pddl.errors import UnknownBackendError


class Registry:
    """A lazily importing name registry over one entry-point group."""

    def __init__(self, group: str, builtin: dict[str, str], kind: str):
        self.group = group
        self.kind = kind
        self._specs: dict[str, str | Callable[..., Any]] = dict(builtin)
        self._loaded_entry_points = False

    def _load_entry_points(self) -> None:
        if self._loaded_entry_points:
            return
        self._loaded_entry_points = True
        for ep in entry_points(group=self.group):
            self._specs.setdefault(ep.name, ep.value)

    def register(self, name: str, target: str | Callable[..., Any], *, replace: bool = False) -> None:
        """Register ``target`` (a class/factory or ``"module:attr"``) under ``name``."""
        self._load_entry_points()
        if name in self._specs and not replace:
            raise ValueError(f"{self.kind} {name!r} is already registered; pass replace=True to override")
        self._specs[name] = target

    def names(self) -> list[str]:
        self._load_entry_points()
        return sorted(self._specs)

    def get(self, name: str) -> Any:
        """The registered class or factory for ``name`` (importing it now)."""
        self._load_entry_points()
        if name not in self._specs:
            raise UnknownBackendError(
                f"unknown {self.kind} {name!r}; registered: {', '.join(self.names()) or 'none'} "
                f"(add one with the '{self.group}' entry-point group)")
        spec = self._specs[name]
        if isinstance(spec, str):
            module, _, attr = spec.partition(":")
            obj: Any = importlib.import_module(module)
            for part in attr.split("."):
                obj = getattr(obj, part)
            self._specs[name] = obj
            return obj
        return spec


BACKENDS = Registry("lamp_pddl.backends", {"pinocchio": "lamp_pddl.backends.pinocchio:PinocchioBackend"},
                    "backend")


def create_backend(name: str = "pinocchio", **kwargs: Any):
    """Instantiate the backend registered as ``name``."""
    return BACKENDS.get(name)(**kwargs)
