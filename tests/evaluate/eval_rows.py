"""Synthetic runs.jsonl rows (no planner needed) for the summary, figure and report tests."""


def row(model="learned", demos=40, seed=0, task="t1", n_objects=1, success=True, domain="packing", train=1,
        total=1.0, status=None):
    return {"schema": "lamp_pddl.eval/1", "domain": domain, "model": model,
            "demos": demos if model == "learned" else None, "seed": seed, "task": task, "n_objects": n_objects,
            "train_objects": train if model == "learned" else None,
            "successful_demos": demos // 2 if model == "learned" else None,
            "status": status or ("solved" if success else "timeout"), "valid": True if success else None,
            "success": success, "plan_length": 3, "plans_tried": 1, "samples": 4,
            "times": {"abstraction": 0.1, "task_planning": 0.2, "refinement": total - 0.3, "total": total},
            "validate_seconds": 0.1, "detail": ""}
