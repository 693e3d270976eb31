"""Shared fixtures: real Pinocchio/coal/OMPL backends on the self-check table-top scenes."""
import pytest

from lamp_pddl.registry import create_backend
from lamp_pddl.selfcheck import place_tabletop, tabletop_scene


@pytest.fixture(scope="module")
def make_backend():
    def make(robot: str, wall: bool = True):
        b = create_backend("pinocchio")
        b.load(tabletop_scene(robot, wall=wall))
        place_tabletop(b)
        return b

    return make
