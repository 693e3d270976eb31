"""The unified-planning bridge: round trips, PDDL files read by two parsers, a real Fast Downward plan."""
import os
import subprocess
import sys
from pathlib import Path

import pddl
import pytest
import unified_planning.model as upm
from unified_planning.io import PDDLReader
from unified_planning.shortcuts import OneshotPlanner, PlanValidator

from lamp_pddl.pddl import Domain, LiftedOperator, Object, Predicate, Problem, Type, Variable
from lamp_pddl.pddl.up_bridge import (from_up, plan_from_up, plan_to_up, read_pddl, to_up, write_domain_pddl,
                                      write_problem_pddl)

from cans import (C, C1, C2, CAN, DOMAIN, EMPTY, FROM, G, G1, GRIPPER, HOLDING, MOVE, ON, PICK,  # noqa: E402,F401
                  PROBLEM, S, S1, S2, SURFACE, TO)

# a type hierarchy, a constant, and one variable name used with two types (PDDLWriter renames one)
THING, CUP, MUG = Type("thing"), Type("cup", "thing"), Type("mug", "cup")
ON_TOP, GRASPED = Predicate("on-top", (THING, SURFACE)), Predicate("grasped", (GRIPPER, CUP))
TABLE = Object("table", SURFACE)
PUT = LiftedOperator("put", (Variable("x", THING),), set(), {ON_TOP(Variable("x", THING), TABLE)}, set())
GRAB = LiftedOperator("grab", (Variable("x", GRIPPER), Variable("y", CUP)), set(),
                      {GRASPED(Variable("x", GRIPPER), Variable("y", CUP))}, set(),
                      negative_preconditions={GRASPED(Variable("x", GRIPPER), Variable("y", CUP))})
HIERARCHY = Domain("kitchen", (THING, CUP, MUG, SURFACE, GRIPPER), (ON_TOP, GRASPED), (PUT, GRAB), (TABLE,))
# several constants of one type: PDDLWriter keeps them in a set (order would follow PYTHONHASHSEED)
SURFACES = tuple(Object(n, SURFACE) for n in ("table", "shelf", "counter", "bench", "desk", "sink"))
SPREAD = LiftedOperator("spread", (C,), set(), {ON(C, s) for s in SURFACES}, set())
SPREAD_DOMAIN = Domain("spread", (CAN, SURFACE), (ON,), (SPREAD,), SURFACES)


def test_round_trip_through_up():
    assert from_up(to_up(DOMAIN), domain_name="cans") == (DOMAIN, None)
    assert from_up(to_up(DOMAIN, PROBLEM), domain_name="cans") == (DOMAIN, PROBLEM)
    up = to_up(DOMAIN, PROBLEM)
    assert up.name == "two-cans" and {a.name for a in up.actions} == {"pick", "move"}
    assert from_up(to_up(HIERARCHY)) == (HIERARCHY, None)
    mugs = Problem("mugs", HIERARCHY, (Object("m1", MUG), G1), set(), {ON_TOP(Object("m1", MUG), TABLE)})
    assert from_up(to_up(HIERARCHY, mugs), domain_name="kitchen") == (HIERARCHY, mugs)
    with pytest.raises(ValueError, match="problem two-cans belongs to domain cans, not to kitchen"):
        to_up(HIERARCHY, PROBLEM)


def test_a_frozen_problem_kind_is_computed_once_and_not_before(monkeypatch):
    from unified_planning.model import Fluent
    from unified_planning.shortcuts import BoolType

    calls = []
    real = upm.Problem._kind_factory
    monkeypatch.setattr(upm.Problem, "_kind_factory", lambda self: calls.append(1) or real(self))
    up = to_up(DOMAIN, PROBLEM)
    up.kind
    # still open: what forbid.py adds afterwards is seen, the kind computed afresh
    up.add_fluent(Fluent("mark", BoolType()), default_initial_value=False)
    up.kind
    assert len(calls) == 2
    up.freeze_kind()
    frozen = up.kind
    assert len(calls) == 3
    assert up.kind is frozen and up.kind is frozen and len(calls) == 3
    assert not hasattr(upm.Problem(), "freeze_kind")  # UP's own problems are left alone


def test_written_files_keep_our_names_and_parse_with_both_parsers(tmp_path):
    dom, prob = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    assert write_domain_pddl(DOMAIN, dom) == dom and write_problem_pddl(DOMAIN, PROBLEM, prob) == prob
    assert sorted(p.name for p in tmp_path.iterdir()) == ["domain.pddl", "problem.pddl"]  # no temporary left
    dtext, ptext = dom.read_text(), prob.read_text()
    assert dtext.startswith("(define (domain cans)\n") and ptext.startswith("(define (problem two-cans)\n (:domain cans)")
    for name in ("(hand-empty ?", "(holding ?", "(on ?", "(:action pick\n", "(:action move\n",
                 "?from - surface ?to - surface", "(not (= ?from ?to))", "(not (on ?c ?to))",
                 ":negative-preconditions", ":equality"):
        assert name in dtext, name
    for name in ("c1 c2 - can", "g1 - gripper", "s1 s2 - surface", "(hand-empty g1)", "(on c2 s2)"):
        assert name in ptext, name
    # UP's reader, through our converter: exactly what we wrote
    assert read_pddl(dom, prob) == (DOMAIN, PROBLEM)
    assert read_pddl(dom) == (DOMAIN, None)
    # the independent `pddl` package: the same names and arities
    pd, pp = pddl.parse_domain(dom), pddl.parse_problem(prob)
    assert pd.name == "cans" and pp.name == "two-cans" and pp.domain_name == "cans"
    assert sorted((p.name, p.arity) for p in pd.predicates) == [("hand-empty", 1), ("holding", 2), ("on", 2)]
    assert sorted((a.name, len(a.parameters)) for a in pd.actions) == [("move", 4), ("pick", 3)]
    assert sorted(o.name for o in pp.objects) == ["c1", "c2", "g1", "s1", "s2"]
    assert sorted(str(a) for a in pp.init) == ["(hand-empty g1)", "(on c1 s1)", "(on c2 s1)"]


def test_hierarchy_constants_and_renamed_variables_survive_files(tmp_path):
    dom = write_domain_pddl(HIERARCHY, tmp_path / "kitchen.pddl")
    text = dom.read_text()
    assert " (:constants\n   table - surface\n )" in text and "mug - cup" in text
    # PDDLWriter keeps one namespace of parameters: put's ?x - thing clashes with grab's ?x - gripper
    assert "(:action grab\n  :parameters ( ?x - gripper ?y - cup)" in text
    assert "(:action put\n  :parameters ( ?x_0 - thing)\n  :precondition (and )" in text
    domain, problem = read_pddl(dom)
    assert problem is None and domain.types == HIERARCHY.types and domain.predicates == HIERARCHY.predicates
    assert domain.constants == (TABLE,) and domain.operator_named("grab") == GRAB
    put = domain.operator_named("put")
    assert put.parameters == (Variable("x_0", THING),) and put.add_effects == {ON_TOP(Variable("x_0", THING), TABLE)}
    pd = pddl.parse_domain(dom)  # an empty precondition is written as (and ), which the `pddl` package needs
    assert sorted(a.name for a in pd.actions) == ["grab", "put"] and pd.types["mug"] == "cup"
    # a constant no operator mentions stays a constant (UP itself would move it to the problem file)
    shelf = Object("shelf", SURFACE)
    spare = Domain("kitchen", HIERARCHY.types, HIERARCHY.predicates, (GRAB,), (TABLE, shelf))
    mugs = Problem("mugs", spare, (Object("m1", MUG),), set(), {ON_TOP(Object("m1", MUG), shelf)})
    write_domain_pddl(spare, tmp_path / "spare.pddl")
    write_problem_pddl(spare, mugs, tmp_path / "mugs.pddl")
    assert " (:constants\n   shelf table - surface\n )" in (tmp_path / "spare.pddl").read_text()
    assert "shelf" not in (tmp_path / "mugs.pddl").read_text().split("(:init")[0]
    assert read_pddl(tmp_path / "spare.pddl") == (spare, None)
    assert read_pddl(tmp_path / "spare.pddl", tmp_path / "mugs.pddl") == (spare, mugs)
    assert from_up(to_up(spare), constant_names=["shelf", "table"]) == (spare, None)


def test_written_files_do_not_depend_on_the_hash_seed(tmp_path):
    script = (f"import sys; sys.path.insert(0, {str(Path(__file__).parent)!r}); import test_up_bridge as t; "
              "from lamp_pddl.pddl.up_bridge import write_domain_pddl, write_problem_pddl; "
              "write_domain_pddl(t.SPREAD_DOMAIN, sys.argv[1] + '/d1.pddl'); "
              "write_domain_pddl(t.DOMAIN, sys.argv[1] + '/d2.pddl'); "
              "write_problem_pddl(t.DOMAIN, t.PROBLEM, sys.argv[1] + '/p2.pddl'); "
              "print(t.SPREAD_DOMAIN.to_pddl() + t.PROBLEM.to_pddl())")
    outputs = []
    for seed in ("1", "2"):
        out = tmp_path / seed
        out.mkdir()
        run = subprocess.run([sys.executable, "-c", script, str(out)], capture_output=True, text=True, check=True,
                             env={**os.environ, "PYTHONHASHSEED": seed})
        outputs.append([run.stdout] + [(out / n).read_bytes() for n in ("d1.pddl", "d2.pddl", "p2.pddl")])
    assert outputs[0] == outputs[1]
    assert b"(:constants\n   bench counter desk shelf sink table - surface\n )" in outputs[0][1]


def test_fast_downward_plan_maps_back_and_reaches_the_goal(tmp_path):
    up = to_up(DOMAIN, PROBLEM)
    with OneshotPlanner(name="fast-downward") as planner:
        result = planner.solve(up, timeout=60)
    assert result.plan is not None, result.status
    plan = plan_from_up(result.plan, DOMAIN, PROBLEM)
    assert sorted(step.name for step in plan) == ["move", "pick"]
    state = PROBLEM.init
    for step in plan:
        assert step.applicable(state), step
        state = step.apply(state)
    assert PROBLEM.goal <= state
    # a re-read problem has other object instances: plan_to_up maps our steps through names
    write_domain_pddl(DOMAIN, tmp_path / "d.pddl")
    write_problem_pddl(DOMAIN, PROBLEM, tmp_path / "p.pddl")
    reread = PDDLReader().parse_problem(str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"))
    for target in (up, reread):
        status = PlanValidator(problem_kind=target.kind).validate(target, plan_to_up(plan, target)).status
        assert status.name == "VALID"
    assert plan_from_up(plan_to_up(plan, reread), DOMAIN, PROBLEM) == plan


def test_unsupported_constructs_name_the_culprit():
    up = to_up(DOMAIN)
    em = up.environment.expression_manager
    action = upm.InstantaneousAction("wipe", g=up.user_type("gripper"), c=up.user_type("can"), _env=up.environment)
    holding = up.fluent("holding")
    action.add_effect(holding(action.parameter("g"), action.parameter("c")), True,
                      condition=up.fluent("hand-empty")(action.parameter("g")))
    up.add_action(action)
    with pytest.raises(ValueError, match="action wipe: the effect .* is not supported"):
        from_up(up)
    numeric = to_up(DOMAIN)
    numeric.add_fluent(upm.Fluent("fuel", numeric.environment.type_manager.IntType(), [], numeric.environment),
                       default_initial_value=0)
    with pytest.raises(ValueError, match="fluent fuel: the non-boolean type integer"):
        from_up(numeric)
    partial = to_up(DOMAIN)
    three = upm.InstantaneousAction("three", a=partial.user_type("can"), b=partial.user_type("can"),
                                    c=partial.user_type("can"), _env=partial.environment)
    three.add_precondition(em.Not(em.Equals(three.parameter("a"), three.parameter("b"))))
    partial.add_action(three)
    with pytest.raises(ValueError, match="action three: .* some but not all pairs"):
        from_up(partial)


def test_fast_downward_plans_with_resets(tmp_path):
    # the repaired drive takes every other can out of reach: "both in reach" has no plan any more
    from lamp_pddl.pddl import Reset
    from lamp_pddl.solve.planners import OneshotPlanner as Plans

    base = Type("base")
    near, far = Predicate("base_can_1", (base, CAN)), Predicate("base_can_0", (base, CAN))
    b, b1 = Variable("b", base), Object("b1", base)
    plain = LiftedOperator("drive", (b, C), {far(b, C)}, {near(b, C)}, {far(b, C)})
    repaired = LiftedOperator("drive", (b, C), {far(b, C)}, {near(b, C)}, {far(b, C)},
                              resets=(Reset(near, far, b, 0),))
    for op, solvable in ((plain, True), (repaired, False)):
        domain = Domain("reach", (base, CAN), (near, far), (op,))
        both = Problem("both", domain, (b1, C1, C2), {far(b1, C1), far(b1, C2)}, {near(b1, C1), near(b1, C2)})
        assert bool(list(Plans().plans(domain, both, 1, 30))) == solvable
    one = Problem("one", domain, (b1, C1, C2), {far(b1, C1), far(b1, C2)}, {near(b1, C2)})
    (plan,) = list(Plans().plans(domain, one, 1, 30))
    assert [s.pddl() for s in plan] == ["(drive b1 c2)"]
    text = write_domain_pddl(domain, tmp_path / "domain.pddl").read_text()
    assert "forall" in text and ":conditional-effects" in text


def test_hand_written_resets_read_back_and_other_universal_effects_are_refused(tmp_path):
    # a hand-written domain may state a reset in the form Reset.pddl prints (an expert drive
    # takes every other can out of reach); a reader that dropped it would plan the shortcut
    from lamp_pddl.pddl import Reset

    base = Type("base")
    near, far = Predicate("base_can_1", (base, CAN)), Predicate("base_can_0", (base, CAN))
    b = Variable("b", base)
    drive = LiftedOperator("drive", (b, C, G), {far(b, C)}, {near(b, C)}, {far(b, C)},
                           resets=(Reset(near, far, b, 0, ((HOLDING, G),)),))
    domain = Domain("reach", (base, CAN, GRIPPER), (near, far, HOLDING), (drive,))
    path = write_domain_pddl(domain, tmp_path / "domain.pddl")
    assert read_pddl(path)[0] == domain
    text = path.read_text()
    assert "(not (= ?reset_other ?c))" in text and "(base_can_0 ?b ?reset_other)))" in text
    bad = {"no inequality": text.replace("(not (= ?reset_other ?c))", ""),
           "not a reset": text.replace("(base_can_0 ?b ?reset_other)))", "(base_can_1 ?b ?reset_other)))"),
           "another condition": text.replace("(not (holding ?g ?reset_other))", "(holding ?g ?c)")}
    for why, edited in bad.items():
        (tmp_path / "bad.pddl").write_text(edited)
        with pytest.raises(ValueError, match="action drive: the universal effect .*only resets of the form"):
            read_pddl(tmp_path / "bad.pddl")
