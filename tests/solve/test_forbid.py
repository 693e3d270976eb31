"""Forbidding found plans (exact, and every supersequence of them), checked by UP's plan validator
and by real Fast Downward."""
from test_planners import B1, B2, DOMAIN, MOVE, PROBLEM, R1, R2, R3, _valid

from lamp_pddl.solve.forbid import forbid_plans, forbid_supersequences
from lamp_pddl.solve.planners import OneshotPlanner
from lamp_pddl.solve.reduce import reduce_plan


def _step(ball, a, b):
    return MOVE.ground([ball, a, b], DOMAIN.types)


FIRST = [_step(B1, R1, R2), _step(B2, R1, R2)]
LOOP = FIRST + [_step(B1, R2, R3), _step(B1, R3, R2)]  # the first plan plus a useless round trip
OTHER_ORDER = [_step(B2, R1, R2), _step(B1, R1, R2)]
DETOUR = [_step(B1, R1, R3), _step(B1, R3, R2), _step(B2, R1, R2)]


def _valid_in(up_problem, plan) -> bool:
    from unified_planning.plans import ActionInstance, SequentialPlan
    from unified_planning.shortcuts import PlanValidator

    up_plan = SequentialPlan([ActionInstance(up_problem.action(s.operator.name),
                                             [up_problem.object(o.name) for o in s.objects]) for s in plan])
    with PlanValidator(problem_kind=up_problem.kind) as validator:
        return bool(validator.validate(up_problem, up_plan).status.name == "VALID")


def test_forbidding_supersequences_rejects_the_plan_with_anything_in_between_but_not_reorderings():
    assert all(_valid(p) for p in (FIRST, LOOP, OTHER_ORDER, DETOUR))
    exact = forbid_plans(DOMAIN, PROBLEM, [FIRST])
    assert not _valid_in(exact, FIRST) and _valid_in(exact, LOOP)  # the weakness of exact forbidding
    sup = forbid_supersequences(DOMAIN, PROBLEM, [FIRST])
    assert not _valid_in(sup, FIRST) and not _valid_in(sup, LOOP)
    assert _valid_in(sup, OTHER_ORDER) and _valid_in(sup, DETOUR)
    both = forbid_supersequences(DOMAIN, PROBLEM, [FIRST, OTHER_ORDER])
    assert not _valid_in(both, OTHER_ORDER + [_step(B2, R2, R3), _step(B2, R3, R2)]) and _valid_in(both, DETOUR)


def test_each_new_top_k_plan_leaves_out_or_reorders_a_step_of_every_earlier_plan():
    plans = list(OneshotPlanner().plans(DOMAIN, PROBLEM, 4, 60))
    assert len(plans) == 4 and all(_valid(p) for p in plans)
    reduced = [[s.pddl() for s in reduce_plan(p, PROBLEM.init, PROBLEM.goal)] for p in plans]

    def holds(seq, sub):
        it = iter(seq)
        return all(x in it for x in sub)

    for i, plan in enumerate(plans):
        assert not any(holds([s.pddl() for s in plan], earlier) for earlier in reduced[:i])
