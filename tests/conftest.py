"""Shared test set-up that several test directories need."""
import numpy as np
import pytest


@pytest.fixture
def object_in_hand():
    """``put(backend, obj, grasp, joints) -> q``: the Tiago hand 1 m above its base (the base as
    in ``joints``), in ``grasp`` of ``obj``, which is placed at the grasp offset (not yet
    attached). The cafe and dinner grasp checks and the whole-body reach test start here."""
    from lamp_pddl.geometry import Pose

    def put(b, obj: str, grasp, joints) -> np.ndarray:
        home = b.home()
        home[:3] = joints[:3]
        tool = b.forward_kinematics(home, ["gripper"])["gripper"]
        q = b.inverse_kinematics("gripper", grasp.tool_pose((*tool.position[:2], 1.0), float(home[2])), q_seed=home)
        tool = b.forward_kinematics(q, ["gripper"])["gripper"]
        centre = tool.transform_points(np.array([grasp.offset]))[0]
        b.set_state(b.get_state().with_joints(q).with_pose(obj, Pose(tuple(centre))))
        return q

    return put
