"""Build a scene in Python, then grasp a can with the Panda, carry it around a wall and set it down.

Every motion comes from the motion planner (OMPL RRTConnect), densified and re-checked for
collisions; the release is accepted only because the can ends up resting on the table.

Run: ``python examples/plan_and_carry.py``
"""
from __future__ import annotations

import numpy as np

from lamp_pddl import Box, Cylinder, FixedObject, ObjectSpec, Pose, RobotSpec, Scene
from lamp_pddl.backend import IKConfig, MotionConfig
from lamp_pddl.registry import create_backend

SIDE = (0.0, 0.7071067811865476, 0.0, 0.7071067811865476)  # tool z along world +x


def main() -> dict:
    table = FixedObject(ObjectSpec("table", "table", Box((0.6, 1.0, 0.05))), Pose((0.5, 0.0, -0.025)))
    wall = FixedObject(ObjectSpec("wall", "obstacle", Box((0.3, 0.02, 0.3))), Pose((0.5, 0.0, 0.15)))
    can = ObjectSpec("can1", "can", Cylinder(0.0325, 0.15), symmetry_axis="z")
    scene = Scene("carry", ("table", "obstacle", "can"), (table, wall), (can,), RobotSpec("panda"))

    backend = create_backend("pinocchio")
    backend.load(scene)
    state = backend.get_state().with_pose("can1", Pose((0.45, 0.25, 0.075))).with_joints(backend.home())
    backend.set_state(state)

    # approach from behind the can, then move in until the fingertips surround it (the tool
    # point sits 12 mm short of the can's axis so the can clears the Panda's palm)
    pre = backend.inverse_kinematics("gripper", Pose((0.32, 0.25, 0.075), SIDE))
    at = backend.inverse_kinematics("gripper", Pose((0.438, 0.25, 0.075), SIDE), q_seed=pre)
    steps = 0
    for goal in (pre, at):
        path = backend.plan_motion(goal, config=MotionConfig(seed=1))
        backend.move_to(path[-1])
        steps += len(path)
    backend.grasp("gripper", "can1")

    # carry it over the wall to the other side of the table and put it down
    place = backend.inverse_kinematics("gripper", Pose((0.438, -0.25, 0.0751), SIDE), q_seed=at,
                                       config=IKConfig(seed=2))
    path = backend.plan_motion(place, config=MotionConfig(seed=3))
    for s in backend.path_states(path):  # the held can travels with the hand
        assert not backend.in_collision(s)
    backend.set_state(backend.path_states(path)[-1])
    steps += len(path)
    result = backend.release("gripper")
    final = backend.get_state().poses["can1"]
    print(f"{steps} path states; {result.reason}; can now at {np.round(final.position, 3).tolist()}")
    return {"steps": steps, "supporters": result.supporters, "can": final}


if __name__ == "__main__":
    main()
