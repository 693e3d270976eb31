"""lamp_pddl: invent a PDDL world model from raw kinematic demonstrations and plan with it.

Importing this package never imports a simulator (Pinocchio, coal, OMPL): learning from
recorded data works without one. Backends are loaded through :mod:`lamp_pddl.registry`.
"""
from lamp_pddl.errors import InputError, LampError
from lamp_pddl.geometry import Pose
from lamp_pddl.scene import FixedObject, ObjectSpec, RobotSpec, Scene, WorldState
from lamp_pddl.shapes import Box, Cylinder, Mesh

__version__ = "0.1.0"


def load_model(directory):
    """Load a model directory written by ``lamp-pddl learn`` (see :mod:`lamp_pddl.learn.model`)."""
    from lamp_pddl.learn.model import load_model as _load

    return _load(directory)


__all__ = ["Box", "Cylinder", "FixedObject", "InputError", "LampError", "Mesh", "ObjectSpec", "Pose",
           "RobotSpec", "Scene", "WorldState", "__version__", "load_model"]
