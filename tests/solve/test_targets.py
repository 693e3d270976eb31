"""Candidate targets: merging the candidate lists of a step's regions, ordering equivalent turns."""
import numpy as np

from lamp_pddl.geometry import Pose, quat_from_axis_angle
from lamp_pddl.solve.targets import TargetSampler, _interleave, _upright


def test_interleave_takes_each_list_in_turn():
    assert _interleave([[1, 2, 3], ["a"], [], ["b", "c"]]) == [1, "a", "b", 2, "c", 3]
    assert _interleave([]) == []


def _turned(angle: float, axis=(1.0, 0.0, 0.0), x: float = 0.0) -> Pose:
    return Pose.normalized((x, 0.0, 0.0), quat_from_axis_angle(np.array(axis), angle))


def test_equivalent_turns_least_wrist_turn_first_and_every_samples_best_before_any_second():
    hand = Pose()
    a = [_turned(np.pi, x=1), _turned(0.2, x=1)]  # sample 1: upside down, nearly as the hand is
    b = [_turned(0.5, x=2), _turned(2.5, x=2)]
    out = TargetSampler._nearest_turn_first([a, b], hand)
    assert [p.position[0] for p in out] == [1, 2, 2, 1]
    assert out[0] is a[1] and out[1] is b[0] and out[2] is b[1] and out[3] is a[0]


def test_samples_without_equivalent_turns_keep_their_order():
    hand = Pose()
    groups = [[_turned(2.0, x=1)], [_turned(0.1, x=2)], [_turned(1.0, x=3)]]
    assert [p.position[0] for p in TargetSampler._nearest_turn_first(groups, hand)] == [1, 2, 3]


def test_upright_accepts_a_yawed_or_slightly_tilted_base_but_not_a_turned_over_one():
    assert _upright(_turned(1.3, axis=(0, 0, 1)))
    assert _upright(_turned(0.1))
    assert not _upright(_turned(np.pi))
    assert not _upright(_turned(np.pi / 2, axis=(0, 1, 0)))
