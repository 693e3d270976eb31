"""The inventor: raw demonstrations -> invented relations and actions -> a PDDL world model.

Stages (one module each, pure functions over arrays): :mod:`~lamp_pddl.learn.samples`
(relative poses) -> :mod:`~lamp_pddl.learn.regions` -> :mod:`~lamp_pddl.learn.relations` ->
abstract traces -> :mod:`~lamp_pddl.learn.actions` -> :mod:`~lamp_pddl.learn.model`;
:func:`~lamp_pddl.learn.pipeline.learn` chains them.
"""
from lamp_pddl.learn.model import LearnedModel, load_model
from lamp_pddl.learn.pipeline import LearnConfig, learn, write_model

__all__ = ["LearnConfig", "LearnedModel", "learn", "load_model", "write_model"]
