"""Typed exceptions of lamp_pddl.

Every error a user can cause by bad input is an :class:`InputError` that names *where* the
bad value is (``source``: a file, if any; ``field``: a dotted path inside it), *what* is wrong,
and *how to fix it*. Failures of planning carry what was achieved before they happened, so a
caller can report or resume instead of starting over.

=====================  ============================================================
exception              raised when
=====================  ============================================================
InputError             a value in a scene, state, task or dataset is invalid
  NonFiniteError       a number is NaN or infinite
  QuaternionError      a quaternion is not unit (norm off by > 1e-6)
  UnknownTypeError     an object's type is not among the scene's declared types
  DuplicateNameError   two bodies, frames or types share a name
  PddlNameError        a name cannot be used as a PDDL identifier
UnknownBackendError    a backend or robot name is not registered
BackendError           a simulator call failed (base class for the ones below)
  IKFailure            no joint configuration reaches a target pose
  MotionPlanningFailure  no collision-free path was found (carries the partial path)
  GraspError           grasping is impossible (already holding, unknown object)
  ReleaseError         the held object would not be statically supported
=====================  ============================================================
"""
from __future__ import annotations

from typing import Any


class LampError(Exception):
    """Base class of every lamp_pddl error."""


class InputError(LampError, ValueError):
    """A user-supplied value is invalid.

    Attributes: ``field`` (dotted path of the value, e.g. ``movable[2].size``), ``problem``,
    ``fix`` and optional ``source`` (the file the value came from).
    """

    def __init__(self, field: str, problem: str, fix: str, source: str | None = None):
        self.field = field
        self.problem = problem
        self.fix = fix
        self.source = source
        super().__init__(self._message())

    def _message(self) -> str:
        where = f"{self.source}: " if self.source else ""
        field = f"{self.field}: " if self.field else ""
        return f"{where}{field}{self.problem} (fix: {self.fix})"

    def within(self, prefix: str | None = None, source: str | None = None) -> "InputError":
        """The same error with its field nested under ``prefix`` and/or a source file."""
        field = self.field
        if prefix:
            field = prefix if not field else (f"{prefix}{field}" if field.startswith("[") else f"{prefix}.{field}")
        err = type(self).__new__(type(self))
        InputError.__init__(err, field, self.problem, self.fix, source or self.source)
        return err


class NonFiniteError(InputError):
    """A number is NaN or infinite."""


class QuaternionError(InputError):
    """A quaternion is not of unit norm."""


class UnknownTypeError(InputError):
    """An object type is not declared in the scene."""


class DuplicateNameError(InputError):
    """A name is used twice."""


class PddlNameError(InputError):
    """A name is not a valid PDDL identifier."""


class UnknownBackendError(LampError, KeyError):
    """A backend or robot name is not registered."""

    def __str__(self) -> str:  # KeyError quotes its message otherwise
        return str(self.args[0]) if self.args else "unknown backend"


class BackendError(LampError, RuntimeError):
    """A simulator operation failed."""


class IKFailure(BackendError):
    """Inverse kinematics found no configuration; ``best`` is the closest one reached."""

    def __init__(self, message: str, best: Any = None, error: float | None = None):
        super().__init__(message)
        self.best = best
        self.error = error


class MotionPlanningFailure(BackendError):
    """No valid path; ``partial`` holds the best partial path (or None) and ``reason`` why."""

    def __init__(self, message: str, partial: Any = None, reason: str = ""):
        super().__init__(message)
        self.partial = partial
        self.reason = reason or message


class GraspError(BackendError):
    """A grasp cannot be made."""


class ReleaseError(BackendError):
    """The held object would not rest statically supported; ``reason`` says why."""

    def __init__(self, message: str, reason: str = ""):
        super().__init__(message)
        self.reason = reason or message
