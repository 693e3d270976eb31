"""Which static body a movable one relates to: the nearest piece of scenery, the nearest marker."""
import numpy as np

from lamp_pddl.learn.objects import MOVABLE, STATIC, LearnerObject
from lamp_pddl.learn.samples import PairTable, nearest_static_mask

IDENTITY = [0.0, 0.0, 0.0, 1.0]


def _objects():
    return (LearnerObject("big", "table", STATIC, (0.5, 0.5, 0.2)),
            LearnerObject("small", "table", STATIC, (0.1, 0.1, 0.2)),
            LearnerObject("can1", "can", MOVABLE, (0.03, 0.03, 0.06)),
            LearnerObject("can2", "can", MOVABLE, (0.03, 0.03, 0.06)),
            LearnerObject("m1", "goal", STATIC, (0.0, 0.0, 0.0), marker=True),
            LearnerObject("m2", "goal", STATIC, (0.0, 0.0, 0.0), marker=True))


def _poses(can1, can2):
    """Two steps: the tables and markers fixed, the cans where given."""
    rows = []
    for c1, c2 in zip(can1, can2):
        rows.append([[0, 0, 0.2, *IDENTITY], [2, 0, 0.2, *IDENTITY], [*c1, *IDENTITY], [*c2, *IDENTITY],
                     [0, 0, 0.5, *IDENTITY], [2, 0, 0.5, *IDENTITY]])
    return np.array(rows, dtype=float)


def test_each_can_relates_only_to_its_nearest_table_at_every_step():
    table = PairTable(("table", "can"), ((0, 2), (0, 3), (1, 2), (1, 3)), False)
    poses = _poses([(0.1, 0, 0.46), (1.95, 0, 0.46)], [(2.0, 0.05, 0.46), (1.0, 0, 0.46)])
    mask = nearest_static_mask(_objects(), table, poses)
    # step 0: can1 on big, can2 on small; step 1: can1 on small, can2 at x 1.0 (big 0.5 m away, small 0.9 m)
    assert mask.tolist() == [[True, False, False, True], [False, True, True, False]]


def test_inside_both_boxes_the_smaller_piece_wins():
    objects = list(_objects())
    objects[1] = LearnerObject("small", "table", STATIC, (0.1, 0.1, 0.2))
    poses = _poses([(0.0, 0.0, 0.1)], [(0.0, 0.0, 0.1)])
    poses[:, 1, :3] = (0.0, 0.0, 0.1)  # the small table inside the big one: the can is inside both
    table = PairTable(("table", "can"), ((0, 2), (1, 2)), False)
    assert nearest_static_mask(tuple(objects), table, poses).tolist() == [[False, True]]


def test_a_can_relates_to_the_nearest_marker_of_a_type():
    table = PairTable(("goal", "can"), ((4, 2), (4, 3), (5, 2), (5, 3)), False)
    poses = _poses([(0.4, 0, 0.46)], [(1.4, 0, 0.46)])
    assert nearest_static_mask(_objects(), table, poses).tolist() == [[True, False, False, True]]
