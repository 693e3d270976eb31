"""Abstraction of candidate states: one at a time, one batched classifier pass, remembered rows.

The refiner checks every candidate target of a step on the abstraction before any motion (a
Keva cross plank: up to 1152 spins and placements per try). This prints, for a task scene and
a model, the milliseconds per candidate state of ``TaskView.abstract`` called in a loop and of
``TaskView.abstract_many`` on the same states, both with no remembered rows, then of
``abstract_many`` once more with the rows of the first pass remembered
(``Vocabulary.remember_rows``, as in a solve: candidates repeat the poses of bodies that did
not move), and checks all three agree.

Run: ``python benchmarks/bench_abstraction.py [--model expert:keva] [--task problems/keva/twin_stacked_pi_30.yaml]
[--sizes 1,8,128,1152] [--reps 3]``
"""
import argparse
import time


def main() -> None:
    import numpy as np

    from lamp_pddl.expert import load_any_model
    from lamp_pddl.geometry import Pose
    from lamp_pddl.registry import create_backend
    from lamp_pddl.scene import WorldState
    from lamp_pddl.solve.abstraction import TaskView
    from lamp_pddl.task import Task

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="expert:keva")
    ap.add_argument("--task", default="problems/keva/twin_stacked_pi_30.yaml")
    ap.add_argument("--sizes", default="1,8,128,1152")
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()

    model, task = load_any_model(args.model), Task.load(args.task)
    b = create_backend()
    b.load(task.scene)
    view = TaskView.create(model, task.scene, b.link_frames, b.grippers)
    links = b.forward_kinematics(np.array(task.initial.joints))
    rng = np.random.default_rng(0)
    movable = sorted(task.initial.poses)
    print(f"{args.task}: {len(view.objects)} learner objects, {len(view.vocabulary.pairs)} pair tables")
    print(f"{'states':>7} {'loop ms/state':>14} {'batch ms/state':>15} {'speed-up':>9} {'remembered ms/state':>20}")
    for n in (int(x) for x in args.sizes.split(",")):
        states = []
        for k in range(n):
            poses = dict(task.initial.poses)
            name = movable[k % len(movable)]
            p = poses[name]
            poses[name] = Pose(tuple(np.asarray(p.position) + rng.normal(0, 0.03, 3)), p.quaternion)
            states.append((WorldState(poses, task.initial.joints, task.initial.held), links))
        loop, batch, again = [], [], []
        for _ in range(args.reps):
            view.vocabulary.remember_rows()  # forget every row
            t = time.perf_counter()
            one = [view.abstract(s, lk) for s, lk in states]
            loop.append(time.perf_counter() - t)
            view.vocabulary.remember_rows()
            t = time.perf_counter()
            many = view.abstract_many(states)
            batch.append(time.perf_counter() - t)
            t = time.perf_counter()
            remembered = view.abstract_many(states)
            again.append(time.perf_counter() - t)
            assert one == many == remembered
        lt, bt, rt = (1e3 * min(x) / n for x in (loop, batch, again))
        print(f"{n:>7} {lt:>14.2f} {bt:>15.2f} {lt / bt:>8.1f}x {rt:>20.2f}")


if __name__ == "__main__":
    main()
