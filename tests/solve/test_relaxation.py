"""Predicate-abstraction relaxation: which preconditions go first, and that dropping them opens plans."""
from types import SimpleNamespace

from lamp_pddl.pddl.structs import Domain, LiftedOperator, Object, Predicate, Problem, Type, Variable
from lamp_pddl.solve.planners import OneshotPlanner
from lamp_pddl.solve.relaxation import Reachability, next_step, relax, relaxation_order, unblocking_step

G, C = Type("gripper"), Type("can")
NEAR = Predicate("gripper_can_1", (G, C))  # seen in few demos
HOLD = Predicate("gripper_can_2", (G, C))
FREE = Predicate("free_gripper_can_2", (G,))
g, c = Variable("g", G), Variable("c", C)
PICK = LiftedOperator("a1", (g, c), {NEAR(g, c), FREE(g)}, {HOLD(g, c)}, {FREE(g)})
DOMAIN = Domain("d", (G, C), (NEAR, HOLD, FREE), (PICK,))
G1, C1 = Object("gripper1", G), Object("can1", C)
PROBLEM = Problem("p", DOMAIN, (G1, C1), {FREE(G1)}, {HOLD(G1, C1)})  # NEAR never holds: no plan
MODEL = SimpleNamespace(relation_support=lambda: {"gripper_can_1": 0.2, "gripper_can_2": 0.9})


def test_free_relations_first_all_at_once_then_the_least_supported_relation():
    assert relaxation_order(MODEL, DOMAIN) == [("free_gripper_can_2",), ("gripper_can_1",)]
    more = Predicate("free_gripper_can_1", (G,))
    pick = LiftedOperator("a1", (g, c), {NEAR(g, c), FREE(g), more(g), HOLD(g, c)}, {HOLD(g, c)}, {FREE(g)})
    domain = Domain("d", (G, C), (NEAR, HOLD, FREE, more), (pick,))
    assert relaxation_order(MODEL, domain) == [("free_gripper_can_1", "free_gripper_can_2"), ("gripper_can_1",),
                                               ("gripper_can_2",)]


def test_dropping_the_first_predicate_makes_the_problem_solvable():
    assert list(OneshotPlanner().plans(DOMAIN, PROBLEM, 1, 30)) == []
    relaxed = relax(DOMAIN, {"gripper_can_1"})
    plans = list(OneshotPlanner().plans(relaxed, Problem("p", relaxed, PROBLEM.objects, PROBLEM.init, PROBLEM.goal),
                                        1, 30))
    assert [[s.pddl() for s in p] for p in plans] == [["(a1 gripper1 can1)"]]


# two cans, only can1 "near" the gripper: argument-blind, the pick of can2 looks possible
FAR = Predicate("gripper_can_3", (G,))  # seen in fewer demos still, needed by nothing the goal needs
WAVE = Predicate("gripper_can_4", (G,))
TWO = Domain("d", (G, C), (NEAR, HOLD, FREE, FAR, WAVE),
             (LiftedOperator("a1", (g, c), {NEAR(g, c)}, {HOLD(g, c)}, set()),
              LiftedOperator("a2", (g,), {FAR(g)}, {WAVE(g)}, set())))
C2 = Object("can2", C)
TWO_CANS = Problem("p", TWO, (G1, C1, C2), {NEAR(G1, C1)}, {HOLD(G1, C2)})
SUPPORT = {"gripper_can_1": 0.5, "gripper_can_3": 0.1}


def test_reachability_is_ground_and_sees_the_can_no_pick_reaches():
    reach = Reachability(TWO, TWO_CANS)
    assert reach.ground is not None
    reached = reach.reached()
    assert ("gripper_can_2", ("gripper1", "can1")) in reached and ("gripper_can_2", ("gripper1", "can2")) not in reached
    assert reach.blocking(reached) == {"gripper_can_1", "gripper_can_3"}
    assert ("gripper_can_2", ("gripper1", "can2")) in reach.reached(frozenset({"gripper_can_1"}))


def test_the_blocking_predicate_goes_first_whatever_its_support():
    # the support order would drop gripper_can_3 first, which opens nothing the goal needs
    assert relaxation_order(SimpleNamespace(relation_support=lambda: SUPPORT), TWO)[0] == ("gripper_can_3",)
    step = unblocking_step(Reachability(TWO, TWO_CANS), ["gripper_can_1", "gripper_can_3"], SUPPORT)
    assert step == ("gripper_can_1",)
    relaxed = relax(TWO, set(step))
    plans = list(OneshotPlanner().plans(relaxed, Problem("p", relaxed, TWO_CANS.objects, TWO_CANS.init,
                                                         TWO_CANS.goal), 1, 30))  # real Fast Downward
    assert [[s.pddl() for s in p] for p in plans] == [["(a1 gripper1 can2)"]]
    # a goal already in reach (only a search can tell more), and a blocking predicate not offered
    reachable = Problem("p", TWO, TWO_CANS.objects, TWO_CANS.init, {HOLD(G1, C1)})
    assert unblocking_step(Reachability(TWO, reachable), ["gripper_can_1", "gripper_can_3"], SUPPORT) is None
    assert unblocking_step(Reachability(TWO, TWO_CANS), ["gripper_can_3"], SUPPORT) is None


def test_when_no_single_drop_unblocks_the_one_that_reaches_most_goes_first():
    # the goal needs HOLD and WAVE; WAVE needs FAR dropped, HOLD needs NEAR dropped
    problem = Problem("p", TWO, TWO_CANS.objects, set(), {HOLD(G1, C2), WAVE(G1)})
    assert unblocking_step(Reachability(TWO, problem), ["gripper_can_1", "gripper_can_3"], SUPPORT) == \
        ("gripper_can_1", "gripper_can_3")  # NEAR opens two holds, FAR one wave
    # what an earlier step dropped counts as dropped, and is not returned again
    assert unblocking_step(Reachability(TWO, problem), ["gripper_can_3"], SUPPORT, ["gripper_can_1"]) == \
        ("gripper_can_3",)
    assert unblocking_step(Reachability(TWO, problem), ["gripper_can_1"], SUPPORT, ["gripper_can_3"]) == \
        ("gripper_can_1",)
    assert unblocking_step(Reachability(TWO, problem), [], SUPPORT, ["gripper_can_1", "gripper_can_3"]) is None


def test_a_large_problem_is_checked_with_arguments_ignored(monkeypatch):
    from lamp_pddl.solve import relaxation

    monkeypatch.setattr(relaxation, "GROUND_LIMIT", 1)
    reach = Reachability(TWO, TWO_CANS)
    assert reach.ground is None
    assert reach.reached() >= {("gripper_can_1",), ("gripper_can_2",)}  # can1's pick stands for can2's
    assert unblocking_step(reach, ["gripper_can_1", "gripper_can_3"], SUPPORT) is None
    # an operator the problem has no objects for never applies
    no_cans = Problem("p", TWO, (G1,), {FAR(G1)}, {WAVE(G1)})
    assert ("gripper_can_2",) not in Reachability(TWO, no_cans).reached(frozenset({"gripper_can_1"}))


def test_next_step_skips_what_is_dropped_already():
    pending = [("free_a", "free_b"), ("x",), ("y",)]
    assert next_step(pending, ["x", "free_a"]) == ("free_b",)
    assert next_step(pending, ["x"]) == ("y",) and next_step(pending, []) is None


def test_the_solver_drops_what_blocks_the_goal_before_asking_the_planner(tmp_path, monkeypatch):
    # the Dinner hand model of test_placeable, its grasp needing the glass "on a table": the test
    # glass stands on the side table, 4.5 cm lower than the model's dining-table relation, so no
    # grasp applies. The support order drops loc_glass_0 first (which holds anyway); with one
    # relaxation step only that would leave no plan.
    from hand_models import load_hand_model
    from test_placeable import DOMAIN, RELATIONS

    from lamp_pddl.domains import get_domain
    from lamp_pddl.solve.run import make_planner
    from lamp_pddl.solve.solver import SolveConfig, Solver

    blocked = DOMAIN.replace(""":parameters (?g - gripper ?o - glass)
  :precondition (and (gripper_glass_0 ?g ?o))""", """:parameters (?g - gripper ?o - glass ?t - table)
  :precondition (and (gripper_glass_0 ?g ?o) (table_glass_1 ?t ?o))""")
    blocked = blocked.rstrip()[:-1] + """ (:action release
  :parameters (?g - gripper ?o - glass)
  :precondition (and (gripper_glass_1 ?g ?o))
  :effect (and (gripper_glass_0 ?g ?o) (not (gripper_glass_1 ?g ?o)))))
"""  # the goal has the hand let go
    assert blocked.count("(:action") == 3
    model = load_hand_model(tmp_path, {"domain.pddl": blocked, "expert.yaml": RELATIONS})
    support = {"loc_glass_0": 0.2, "table_glass_1": 0.5, "gripper_glass_1": 0.9}
    monkeypatch.setattr(type(model), "relation_support", lambda self: support)
    assert relaxation_order(model, model.to_domain())[0] == ("loc_glass_0",)
    asked = []

    class Recording:
        name = "recording"

        def plans(self, domain, problem, k, timeout):
            asked.append(sorted(a.predicate.name for a in domain.operator_named("grasp").preconditions))
            yield from make_planner().plans(domain, problem, k, timeout)

    refined = []
    monkeypatch.setattr(Solver, "_refine", lambda self, ctx, plan, *rest: refined.append([s.pddl() for s in plan]))
    r = Solver(model, Recording(), config=SolveConfig(k=1, timeout=60, max_relaxations=1)).solve(
        get_domain("dinner").test_tasks()["dinner_b0g1_l0"]())
    assert r.relaxed == ("table_glass_1",) and r.status == "refinement_failed"
    assert asked and all(a == ["gripper_glass_0"] for a in asked)  # never the blocked model
    assert refined and refined[0][0].startswith("(grasp gripper1 glass1 ")
