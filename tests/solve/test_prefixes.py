"""Failed plan prefixes: a start refinement failed on twice is not refined a third time."""
from lamp_pddl.solve.prefixes import FailedPrefixes


def test_a_prefix_is_exhausted_after_two_failures_and_only_plans_that_begin_with_it():
    failed = FailedPrefixes()
    plan = ("(pick a)", "(place a t)", "(pick b)", "(place b a)")
    same_start = ("(pick a)", "(place a t)", "(pick b)", "(place b t)", "(pick c)")
    failed.record(plan, 2)  # stuck at (pick b)
    assert not failed.exhausted(same_start)  # one failure: worth another try with fresh samples
    failed.record(same_start, 2)
    assert failed.exhausted(plan) and failed.exhausted(same_start + ("(place c b)",))
    assert not failed.exhausted(("(pick a)", "(place a t)", "(pick c)"))  # differs before the stuck step
    assert not failed.exhausted(("(pick a)", "(place a t)"))  # shorter than the prefix


def test_getting_further_is_a_different_prefix():
    failed = FailedPrefixes(limit=2)
    failed.record(("s1", "s2", "s3"), 0)
    failed.record(("s1", "s4"), 1)  # passed s1 this time: s1 alone failed once only
    assert not failed.exhausted(("s1", "s5"))
    failed.record(("s1", "s6"), 0)
    assert failed.exhausted(("s1", "s5"))
