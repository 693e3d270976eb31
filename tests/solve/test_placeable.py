"""Placements the static bodies rule out (placeable.py), on the Dinner scene with a hand model whose
placement says both "at a marker" and "on a table", as the learned Dinner placements do."""
import numpy as np
import pytest

from lamp_pddl.domains import get_domain
from lamp_pddl.solve.placeable import Placeability

DOMAIN = """(define (domain glasses)
 (:requirements :strips :typing)
 (:types gripper table glass loc)
 (:predicates
  (gripper_glass_0 ?g - gripper ?o - glass) (gripper_glass_1 ?g - gripper ?o - glass)
  (loc_glass_0 ?l - loc ?o - glass) (loc_glass_1 ?l - loc ?o - glass)
  (table_glass_0 ?t - table ?o - glass) (table_glass_1 ?t - table ?o - glass))
 (:action grasp
  :parameters (?g - gripper ?o - glass)
  :precondition (and (gripper_glass_0 ?g ?o))
  :effect (and (gripper_glass_1 ?g ?o) (not (gripper_glass_0 ?g ?o))))
 (:action place
  :parameters (?g - gripper ?o - glass ?l - loc ?t - table)
  :precondition (and (gripper_glass_1 ?g ?o) (loc_glass_0 ?l ?o))
  :effect (and (loc_glass_1 ?l ?o) (table_glass_1 ?t ?o) (not (loc_glass_0 ?l ?o)) (not (table_glass_0 ?t ?o)))))
"""
# the dining table's top is 0.36 m above its centre, a glass's centre 0.125 m above the top; a
# goal marker sits where its object's centre goes, so a bowl's marker is 9 cm lower than a glass's
RELATIONS = """schema: lamp_pddl.expert/1
domain: dinner
relations:
  gripper_glass_1:
    meaning: the hand holds the glass at a side grasp
    grasp: holding
    position: {low: [0.05, 0.048, 0.025], high: [0.06, 0.058, 0.035]}
    orientation: [0.0, -0.70710678, 0.0, 0.70710678]
    tolerance: 0.15
  loc_glass_1:
    meaning: the glass stands at the goal location
    position: {low: [-0.005, -0.005, -0.0003], high: [0.005, 0.005, 0.0032]}
    tolerance: 0.08
  table_glass_1:
    meaning: the glass stands on the dining table's top
    position: {low: [-0.8, -0.45, 0.484], high: [0.8, 0.45, 0.49]}
    tolerance: 0.08
"""


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    # two bowls and two glasses on the side table, their markers on the dining table; the goal:
    # each glass at its marker (the model has no bowl relations)
    from hand_models import load_hand_model
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.abstraction import TaskView

    model = load_hand_model(tmp_path_factory.mktemp("glasses"), {"domain.pddl": DOMAIN, "expert.yaml": RELATIONS})
    task = get_domain("dinner").test_tasks()["dinner_b2g2_l0"]()
    backend = create_backend()
    backend.load(task.scene)
    view = TaskView.create(model, task.scene, backend.link_frames, backend.grippers)
    init = view.abstract(task.initial, backend.forward_kinematics(np.array(task.initial.joints)))
    goal = frozenset({("loc_glass_1", ("goal_glass1", "glass1")), ("loc_glass_1", ("goal_glass2", "glass2"))})
    domain, problem = view.problem("t", init, goal)
    return backend, view, task, domain, problem


def _placeability(scene, seed=0):
    backend, view, task, domain, problem = scene
    return Placeability(view, domain, problem, task.initial, backend.forward_kinematics(np.array(task.initial.joints)),
                        seed)


def _unplaceable(scene, seed=0):
    return _placeability(scene, seed).unplaceable_steps()


def test_a_glass_goes_only_to_a_glass_marker_on_the_dining_table(scene):
    steps, names = _unplaceable(scene)
    markers = ["goal_bowl1", "goal_bowl2", "goal_glass1", "goal_glass2"]
    placeable = {"place goal_glass1 dining_table", "place goal_glass2 dining_table"}
    assert set(names) == {f"place {m} {t}" for m in markers for t in ("dining_table", "side_table")} - placeable
    assert list(names) == sorted(names)  # in a fixed order, whatever the seed
    assert _unplaceable(scene, seed=1)[1] == names
    # every ground step of those bindings: 2 glasses, 1 gripper; the grasp relates no static body
    assert len(steps) == 2 * len(names) and {s.operator.name for s in steps} == {"place"}
    assert all(f"place {s.objects[2].name} {s.objects[3].name}" in names for s in steps)
    # asked step by step, in any order, the answers are the same
    asking = _placeability(scene)
    ground = scene[3].operator_named("place").ground
    objs = {o.name: o for o in scene[4].all_objects}
    for m, t in (("goal_glass2", "dining_table"), ("goal_bowl1", "dining_table"), ("goal_glass1", "side_table")):
        step = ground([objs[n] for n in ("gripper1", "glass1", m, t)], scene[3].types)
        assert asking.placeable(step) == (f"place {m} {t}" not in names)


def test_blocked_placements_leave_the_planner_the_glass_markers_on_the_dining_table(scene):
    from lamp_pddl.solve.blocked import block_steps, unblocked
    from lamp_pddl.solve.run import make_planner

    _, _, _, domain, problem = scene
    steps, _ = _unplaceable(scene)
    plan = next(iter(make_planner().plans(*block_steps(domain, problem, steps), 1, 60)))
    places = [s for s in unblocked(plan, domain) if s.operator.name == "place"]
    assert sorted((s.objects[1].name, s.objects[2].name, s.objects[3].name) for s in places) == [
        ("glass1", "goal_glass1", "dining_table"), ("glass2", "goal_glass2", "dining_table")]


def test_a_plan_with_an_unplaceable_step_is_planned_again_without_any(tmp_path, monkeypatch):
    # a stand-in planner's first plan puts the glass at its marker "on the side table"; the solver
    # then blocks every unplaceable step and plans again, and its replans keep them blocked
    from hand_models import load_hand_model
    from lamp_pddl.solve.run import make_planner
    from lamp_pddl.solve.solver import SolveConfig, Solver

    model = load_hand_model(tmp_path, {"domain.pddl": DOMAIN, "expert.yaml": RELATIONS})
    seen = []

    class SideTableFirst:
        name = "side-table-first"

        def plans(self, domain, problem, k, timeout):
            blocked = sorted(a.pddl() for a in problem.init if a.predicate.name.startswith("blocked_"))
            seen.append(blocked)
            if not blocked:
                objs = {o.name: o for o in problem.all_objects}
                yield [domain.operator_named("place").ground(
                    [objs[n] for n in ("gripper1", "glass1", "goal_glass1", "side_table")], domain.types)]
            yield from make_planner().plans(domain, problem, k, timeout)

    refined = []
    monkeypatch.setattr(Solver, "_refine", lambda self, ctx, plan, *rest: refined.append((plan, ctx.blocked)))
    monkeypatch.setattr("lamp_pddl.solve.solver.reduce_plan", lambda plan, init, goal: list(plan))
    r = Solver(model, SideTableFirst(), config=SolveConfig(k=1, timeout=60)).solve(
        get_domain("dinner").test_tasks()["dinner_b0g1_l0"]())
    assert r.unplaceable == ("place goal_glass1 side_table",) and r.to_json()["unplaceable"] == list(r.unplaceable)
    assert seen[0] == [] and seen[-1] == ["(blocked_place gripper1 glass1 goal_glass1 side_table)"]
    # only the replanned plan was refined, as steps of the model's own operators
    assert len(refined) == 1
    plan, blocked = refined[0]
    places = [s.pddl() for s in plan if s.operator.name == "place"]
    assert places == ["(place gripper1 glass1 goal_glass1 dining_table)"]
    assert [s.pddl() for s in blocked] == ["(place gripper1 glass1 goal_glass1 side_table)"]


def test_a_plan_of_placeable_steps_leaves_the_problem_as_it_is(tmp_path, monkeypatch):
    from hand_models import load_hand_model
    from lamp_pddl.solve.run import make_planner
    from lamp_pddl.solve.solver import SolveConfig, Solver

    model = load_hand_model(tmp_path, {"domain.pddl": DOMAIN, "expert.yaml": RELATIONS})
    seen = []

    class Recording:
        name = "recording"

        def plans(self, domain, problem, k, timeout):
            seen.append([a for a in problem.init if a.predicate.name.startswith("blocked_")])
            yield from make_planner().plans(domain, problem, k, timeout)

    monkeypatch.setattr(Solver, "_refine", lambda self, ctx, plan, *rest: None)
    r = Solver(model, Recording(), config=SolveConfig(k=1, timeout=60)).solve(
        get_domain("dinner").test_tasks()["dinner_b0g1_l0"]())
    assert r.status == "refinement_failed" and r.unplaceable == () and seen and all(s == [] for s in seen)
