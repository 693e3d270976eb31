"""Default backend: Pinocchio kinematics, coal collision, OMPL motion planning."""

from lamp_pddl.backends.pinocchio.backend import PinocchioBackend

__all__ = ["PinocchioBackend"]
