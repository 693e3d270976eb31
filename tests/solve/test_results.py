"""SolveResult: the record every solve returns, whatever its outcome (``result.json``)."""
import json

from lamp_pddl.solve.results import SolveResult
from lamp_pddl.solve.solver import SolveResult as FromSolver


def test_a_fresh_result_gives_every_result_json_field_and_round_trips_through_json():
    r = SolveResult("timeout", 5, times={"abstraction": 0.1234, "task_planning": 2.0, "refinement": 1.0,
                                         "total": 3.1239})
    data = r.to_json()
    for key in ("status", "n_objects", "plan_length", "primitive_steps", "plans_tried", "samples", "times"):
        assert key in data
    assert data["status"] == "timeout" and data["n_objects"] == 5 and data["plan_length"] == 0
    assert data["primitive_steps"] == 0 and data["repairs"] == [] and not data["learned_resets_dropped"]
    assert data["times"] == {"abstraction": 0.123, "task_planning": 2.0, "refinement": 1.0, "total": 3.124}
    assert json.loads(json.dumps(data, sort_keys=True)) == data
    assert FromSolver is SolveResult  # the solver module still names it
