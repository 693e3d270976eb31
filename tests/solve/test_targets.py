"""Candidate targets: merging the candidate lists of a step's regions."""
from lamp_pddl.solve.targets import _interleave


def test_interleave_takes_each_list_in_turn():
    assert _interleave([[1, 2, 3], ["a"], [], ["b", "c"]]) == [1, "a", "b", 2, "c", 3]
    assert _interleave([]) == []
