"""The solver's checks around Fast Downward: what reachability and placeability cost per task.

Before it asks the planner, the solver grounds a delete-free reachability of the planning
problem (:class:`lamp_pddl.solve.relaxation.Reachability`; ground up to ``GROUND_LIMIT`` ground
operators, else with arguments ignored) and, when the goal is out of its reach, drops the
predicates that block it (:func:`~lamp_pddl.solve.relaxation.unblocking_step`). Once a plan has
an unplaceable step it samples every operator's static bindings
(:class:`lamp_pddl.solve.placeable.Placeability`). Both run once per planning model, so their
cost is part of every solve's task-planning time; this prints it.

For each task the problem is built as the solver builds it (:func:`~lamp_pddl.solve.solver.task_problem`,
then :func:`~lamp_pddl.solve.realizable.drop_unrealizable`), for the whole model and for the
reach-first attempt's (its placement relations dropped, :mod:`lamp_pddl.solve.reachfirst`; a
learned model only), and it prints: ground operators (or ``lifted``), seconds to build the
reachability and per fixpoint (medians of ``--reps``), seconds for ``unblocking_step`` over
every relaxable predicate and what it drops, seconds to build the placeability and to list every
unplaceable step, and how many static bindings and ground steps are unplaceable.

``--model`` is a learned model directory or ``expert:DOMAIN``; without it, a model is learned
from ``DATA/<domain><n>`` (like bench_reduce; the dataset must exist).

Run: ``python benchmarks/bench_planning_checks.py --domain dinner [--model DIR] [--tasks dinner_b2g2_l0]
[--reps 3] [--data DIR] [--n 200]``
"""
import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from _models import add_model_args, load_model  # noqa: E402

DEFAULT_TASKS = {"cafe": "cafe8_s4_l0,cafe16_s6_l0,cafe24_s6_l0", "packing": "pack2_layout0,pack4_layout0",
                 "dinner": "dinner_b1g1_l0,dinner_b3g3_l0", "keva": "single_pi_3,pi_tower_9",
                 "jenga": "jenga_tower_6,jenga_tower_18"}


def measure(model, task, reps: int) -> dict:
    """One row's figures for ``model`` on ``task``."""
    from lamp_pddl.learn.objects import ROBOT
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.placeable import Placeability
    from lamp_pddl.solve.realizable import drop_unrealizable, holding_relations
    from lamp_pddl.solve.relaxation import Reachability, relaxation_order, unblocking_step
    from lamp_pddl.solve.solver import task_problem

    backend = create_backend()
    backend.load(task.scene)
    view, domain, problem, _ = task_problem(model, task, backend)
    robot_types = {o.type for o in view.objects if o.role == ROBOT}
    domain, _ = drop_unrealizable(domain, robot_types, holding_relations(model))
    row = {"operators": len(domain.operators)}
    secs = []
    for _ in range(reps):
        t = time.perf_counter()
        reach = Reachability(domain, problem)
        secs.append(time.perf_counter() - t)
    row["reach_build"] = statistics.median(secs)
    row["ground"] = len(reach.ground) if reach.ground is not None else None
    secs = []
    for _ in range(reps):
        t = time.perf_counter()
        reached = reach.reached()
        secs.append(time.perf_counter() - t)
    row["fixpoint"] = statistics.median(secs)
    row["goal_reached"] = reach.goal <= reached
    relaxable = sorted({p for step in relaxation_order(model, domain) for p in step})
    t = time.perf_counter()
    row["unblock"] = unblocking_step(reach, relaxable, model.relation_support())
    row["unblock_s"] = time.perf_counter() - t
    t = time.perf_counter()
    place = Placeability(view, domain, problem, task.initial, backend.forward_kinematics(np.array(task.initial.joints)))
    row["place_build"] = time.perf_counter() - t
    t = time.perf_counter()
    steps, named = place.unplaceable_steps()
    row["place_all"] = time.perf_counter() - t
    row["bindings"], row["steps"] = len(named), len(steps)
    return row


def main() -> None:
    from lamp_pddl.domains import get_domain
    from lamp_pddl.registry import create_backend
    from lamp_pddl.solve.reachfirst import default_share, placement_predicates, without_predicates

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_model_args(ap, "dinner")
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    model = load_model(args)
    tasks = get_domain(args.domain).test_tasks()
    names = (args.tasks or DEFAULT_TASKS.get(args.domain, next(iter(tasks)))).split(",")
    unknown = [n for n in names if n not in tasks]
    if unknown:
        ap.error(f"no test task {', '.join(unknown)} in {args.domain} (lamp-pddl problem {args.domain} --list)")
    print(f"{'task':<18} {'model':<8} {'ops':>4} {'ground':>7} {'build s':>7} {'fixpt s':>7} {'goal':>4} "
          f"{'unblock s':>9} {'place s':>7} {'all s':>6} {'bindings':>8} {'steps':>6}  drops")
    for name in names:
        task = tasks[name]()
        backend = create_backend()
        backend.load(task.scene)
        drop = placement_predicates(model, task.scene, set(backend.grippers))
        relaxed = bool(drop) and default_share(model) > 0  # an expert model is planned whole
        variants = [("whole", model)] + ([("relaxed", without_predicates(model, drop))] if relaxed else [])
        for label, m in variants:
            r = measure(m, task, args.reps)
            ground = "lifted" if r["ground"] is None else str(r["ground"])
            drops = ",".join(r["unblock"]) if r["unblock"] else "-"
            print(f"{name:<18} {label:<8} {r['operators']:>4} {ground:>7} {r['reach_build']:>7.3f} "
                  f"{r['fixpoint']:>7.4f} {'yes' if r['goal_reached'] else 'no':>4} {r['unblock_s']:>9.3f} "
                  f"{r['place_build']:>7.3f} {r['place_all']:>6.2f} {r['bindings']:>8} {r['steps']:>6}  {drops}",
                  flush=True)


if __name__ == "__main__":
    main()
