"""The goal agenda: goal atoms grouped by goal object; a first plan stage by stage with real Fast
Downward; the full search's plans when a stage finds none."""
import pytest
from test_planners import AT, DOMAIN, MOVE, R1, R2, R3, _reaches

from lamp_pddl.pddl.structs import Object, Predicate, Problem
from lamp_pddl.solve.agenda import GoalAgendaPlanner, goal_groups
from lamp_pddl.solve.planners import OneshotPlanner, PlannerTimeout

BALLS = [Object(f"b{i}", MOVE.parameters[0].type) for i in range(1, 8)]
SEVEN = Problem("seven", DOMAIN, (R1, R2, R3, *BALLS), {AT(b, R1) for b in BALLS},
                {AT(b, R2 if i % 2 else R3) for i, b in enumerate(BALLS)})


def test_goal_atoms_go_with_the_object_of_the_most_numerous_type_in_natural_order():
    beside = Predicate("beside", (BALLS[0].type, BALLS[0].type))
    b2, b10 = Object("b2", BALLS[0].type), Object("b10", BALLS[0].type)
    goal = {AT(b10, R1), AT(b2, R2), AT(BALLS[0], R3), AT(BALLS[2], R1), beside(b10, BALLS[0]),
            beside(BALLS[0], b2)}
    groups = [[a.pddl() for a in g] for g in goal_groups(goal)]
    # four balls against three rooms: a ball is each atom's goal object; between two balls the
    # later name ("b10" after "b1"); groups follow natural order (b3 before b10)
    assert groups == [["(in-room b1 r3)"], ["(beside b1 b2)", "(in-room b2 r2)"], ["(in-room b3 r1)"],
                      ["(beside b10 b1)", "(in-room b10 r1)"]]
    # with fewer rooms than balls in the goal, a room is never the goal object
    assert [[a.pddl() for a in g] for g in goal_groups({AT(b2, R1), AT(b10, R1)})] == \
        [["(in-room b2 r1)"], ["(in-room b10 r1)"]]


def test_the_first_plan_is_built_three_balls_a_stage_and_reaches_the_whole_goal():
    planner = GoalAgendaPlanner()
    plans = list(planner.plans(DOMAIN, SEVEN, 2, 60))
    assert planner.stages == 3  # seven balls, three per stage
    first = plans[0]
    assert _reaches(SEVEN, first) and len(first) == 7
    # the stages ran in the balls' order: b1-b3 move first
    assert {s.objects[0].name for s in first[:3]} == {"b1", "b2", "b3"}
    assert len(plans) == 2 and [s.pddl() for s in plans[1]] != [s.pddl() for s in first]
    assert _reaches(SEVEN, plans[1])


class _NoPlanForPartGoals:
    """Finds no plan for a stage (part of the goal), one plan for the whole goal; or times out."""

    name = "stand-in"

    def __init__(self, full_goal, timeout_stages=False, timeout_full=False):
        self.full_goal, self.asked = full_goal, []
        self.timeout_stages, self.timeout_full = timeout_stages, timeout_full

    def plans(self, domain, problem, k, timeout):
        whole = problem.goal == self.full_goal
        self.asked.append("whole" if whole else "stage")
        if (self.timeout_full if whole else self.timeout_stages):
            raise PlannerTimeout("stand-in: out of time")
        if whole:
            yield from OneshotPlanner().plans(domain, problem, k, timeout)


@pytest.mark.parametrize("timeout_stages", [False, True])
def test_a_stage_without_a_plan_gives_the_agenda_up_for_the_full_search(timeout_stages):
    inner = _NoPlanForPartGoals(SEVEN.goal, timeout_stages=timeout_stages)
    planner = GoalAgendaPlanner(inner=inner)
    plans = list(planner.plans(DOMAIN, SEVEN, 1, 60))
    assert inner.asked == ["stage", "whole"] and planner.stages == 0
    assert len(plans) == 1 and _reaches(SEVEN, plans[0])


def test_no_plan_in_time_from_either_is_a_planner_timeout():
    planner = GoalAgendaPlanner(inner=_NoPlanForPartGoals(SEVEN.goal, timeout_stages=True, timeout_full=True))
    with pytest.raises(PlannerTimeout):
        list(planner.plans(DOMAIN, SEVEN, 1, 60))


def test_a_goal_of_one_stage_goes_straight_to_the_full_search():
    inner = _NoPlanForPartGoals(frozenset({AT(BALLS[0], R2)}))
    small = Problem("one", DOMAIN, (R1, R2, R3, BALLS[0]), {AT(BALLS[0], R1)}, {AT(BALLS[0], R2)})
    assert len(list(GoalAgendaPlanner(inner=inner).plans(DOMAIN, small, 1, 60))) == 1
    assert inner.asked == ["whole"]


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="chunk"):
        GoalAgendaPlanner(chunk=0)
    with pytest.raises(ValueError, match="share"):
        GoalAgendaPlanner(share=0.0)
