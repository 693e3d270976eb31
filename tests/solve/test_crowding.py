"""Crowded picks: a step failing beside bodies the plan moved there first is offered in another order."""
import time

import numpy as np
import pytest


@pytest.fixture(scope="module")
def stonehenge():
    """The expert Keva model on the real stonehenge scene; ``leg(plank, slot)`` is the expert's
    nine steps standing a supply plank on end at a ground slot (``leg.step`` grounds any operator)."""
    from lamp_pddl.domains import get_domain
    from lamp_pddl.expert import load_any_model

    from hand_models import task_scene

    b, view, task, _, _, step = task_scene(load_any_model("expert:keva"), get_domain("keva").test_task("stonehenge_18"))

    def leg(p, slot, g="gripper1"):
        return [step("approach_face", g, p, "table1", "goal1"), step("grasp_face", g, p, "table1"),
                step("stand_in_staging", g, p, "table1", "goal1"), step("release_face", g, p),
                step("regrasp_top", g, p, "table1"), step("grasp_top", g, p, "table1"),
                step(f"stand_at_slot_{slot}", g, p, "table1", "goal1"), step("release_top", g, p),
                step("retreat_top", g, p)]

    leg.step = step
    return b, view, task, leg


def _standing(task, *planks):
    """The initial state with ``planks`` at their goal poses (the ring legs by the supply's first row)."""
    from lamp_pddl.scene import WorldState
    from lamp_pddl.solve.goals import goal_poses

    goal = goal_poses(task)
    return WorldState({**task.initial.poses, **{p: goal[p] for p in planks}}, task.initial.joints, task.initial.held)


def test_a_pick_crowded_by_legs_stood_first_goes_before_them(stonehenge):
    from lamp_pddl.solve.refine import Refiner

    b, view, task, leg = stonehenge
    plan = leg("plank10", 50) + leg("plank11", 51) + leg("plank2", 14)
    states = [task.initial] * 18 + [_standing(task, "plank10", "plank11")]
    refiner = Refiner(b, view)
    assert refiner._crowding(plan[18], states[18], states[0]) == {"plank10", "plank11"}
    p, steps = refiner._reorder(plan, 18, states)
    assert p == 0 and steps == leg("plank2", 14) + leg("plank10", 50) + leg("plank11", 51)
    assert refiner._reorder(plan, 18, states) is None  # each order is offered once per solve


def test_no_other_order_without_crowding(stonehenge):
    from lamp_pddl.solve.refine import Refiner

    b, view, task, leg = stonehenge
    plan = leg("plank10", 50) + leg("plank2", 14)
    refiner = Refiner(b, view)
    assert refiner._reorder(plan, 9, [task.initial] * 10) is None  # plank10 has not moved
    far = _standing(task, "plank5")  # moved, but 0.36 m from plank2
    assert refiner._crowding(plan[9], far, task.initial) == set()


def test_an_order_the_model_does_not_admit_is_not_offered(stonehenge):
    from lamp_pddl.solve.refine import Refiner

    b, view, task, leg = stonehenge
    # plank3's lintel (laid from a face grasp) rests on the legs of plank1 and plank2: crowded at
    # the supply by the leg of plank11, it still cannot go before the legs it rests on
    g, step = "gripper1", leg.step
    lintel = [step("approach_face", g, "plank3", "table1", "goal1"), step("grasp_face", g, "plank3", "table1"),
              step("lay_at_slot_62", g, "plank3", "table1", "goal1"), step("release_face", g, "plank3"),
              step("retreat_face_high", g, "plank3", "table1")]
    plan = leg("plank10", 50) + leg("plank11", 51) + leg("plank2", 14) + leg("plank1", 15) + lintel
    states = [task.initial] * 36 + [_standing(task, "plank10", "plank11", "plank2", "plank1")]
    refiner = Refiner(b, view)
    assert refiner._crowding(plan[36], states[36], states[0]) == {"plank10", "plank11"}  # 0.22 m and less off
    assert refiner._reorder(plan, 36, states) is None


@pytest.mark.parametrize("realised", [True, False])
def test_the_solver_refines_an_offered_order_from_its_state(stonehenge, realised):
    # a stand-in refiner offering another order once, then "refining" it without moving anything
    # (or failing it, 9 steps in)
    from lamp_pddl.solve.motions import Segment
    from lamp_pddl.solve.refine import RefineStats
    from lamp_pddl.solve.solver import SolveConfig, SolveResult, Solver, _Context

    b, view, task, leg = stonehenge
    links = b.forward_kinematics(np.array(task.initial.joints))
    domain, problem = view.problem("t", view.abstract(task.initial, links), frozenset())
    plan, order = leg("plank10", 50) + leg("plank2", 14), leg("plank2", 14) + leg("plank10", 50)
    seen = []

    class OffersOnce:
        divergence = blocked = observed = None
        first_failed, furthest = False, 9

        def __init__(self):
            self.stats, self.reorder = RefineStats(), None

        def refine(self, steps, start, deadline=None, stall=None, end_check=None):
            seen.append([s.pddl() for s in steps])
            if len(seen) == 1:
                self.reorder = (0, order, [], start)
                return None
            return [Segment([start], [links]) for _ in steps] if realised else None

    ctx = _Context(view, domain, problem, OffersOnce(), time.monotonic() + 60, b)
    result = SolveResult("unsolvable", 18)
    done = Solver(None, None, config=SolveConfig(max_replans=0))._refine(ctx, plan, task.initial, [], [], 0, result)
    assert seen[1] == [s.pddl() for s in order] and result.reorders == 1 and ctx.refiner.reorder is None
    if realised:
        assert [s.pddl() for s in done[0]] == seen[1]
    else:
        assert done is None
    assert ctx.failed_at is None  # how far the other order got is no prefix of this plan (prefixes.py)


@pytest.mark.slow
def test_the_expert_stonehenge_is_solved_by_another_order(tmp_path):
    """End to end (about 70 s per solve): before crowded picks were reordered, every seed's plan
    stood ring legs by the supply before taking the plank between them and failed."""
    from lamp_pddl.domains import get_domain
    from lamp_pddl.expert import load_any_model
    from lamp_pddl.solve.run import solve_task

    r = solve_task(load_any_model("expert:keva"), get_domain("keva").test_task("stonehenge_18"), tmp_path, timeout=120)
    assert r.status == "solved" and r.validation["valid"] and r.reorders >= 1
