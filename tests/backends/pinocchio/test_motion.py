"""Motion planning: collision-free at 5x finer resolution (independent loop), resolution limits."""
import numpy as np
import pytest

from lamp_pddl.backend import IKConfig, MotionConfig
from lamp_pddl.errors import MotionPlanningFailure
from lamp_pddl.geometry import Pose
from lamp_pddl.registry import create_backend
from lamp_pddl.selfcheck import LAYOUTS, TOP_DOWN, place_tabletop, tabletop_scene


def _queries(b, robot, n, seed):
    lay = LAYOUTS[robot]
    cx, cy = lay.table_centre
    h = lay.table_height
    arm = tuple(b.arm_joints)
    over = b.inverse_kinematics("gripper", Pose((cx - 0.2, cy + 0.2, h + 0.2), TOP_DOWN))
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        ya, yc = rng.uniform(0.12, 0.3), -rng.uniform(0.12, 0.25)
        xa, xc = cx + rng.uniform(-0.1, 0.1, 2)
        try:
            a = b.inverse_kinematics("gripper", Pose((xa, cy + ya, h + 0.1), TOP_DOWN), q_seed=over,
                                     config=IKConfig(active_joints=arm, seed=len(out)))
            c = b.inverse_kinematics("gripper", Pose((xc, cy + yc, h + 0.1), TOP_DOWN), q_seed=a,
                                     config=IKConfig(active_joints=arm, seed=len(out)))
        except Exception:
            continue
        out.append((a, c))
    return out, arm


def _independent_check(robot, path, held=None):
    """A second backend, full-state checks (a different code path), 5x finer interpolation."""
    b2 = create_backend("pinocchio")
    b2.load(tabletop_scene(robot))
    place_tabletop(b2)
    base = b2.get_state()
    for a, c in zip(path[:-1], path[1:]):
        for t in np.linspace(0, 1, 6)[1:]:
            if b2.in_collision(base.with_joints(a + t * (c - a))):
                return False
    return True


@pytest.mark.parametrize("robot", ["panda", "tiago", "free_gripper"])
def test_paths_around_the_wall_are_collision_free_at_finer_resolution(make_backend, robot):
    b = make_backend(robot)
    queries, arm = _queries(b, robot, 3 if robot == "tiago" else 5, seed=1)
    for k, (a, c) in enumerate(queries):
        path = b.plan_motion(c, a, MotionConfig(seed=k, active_joints=arm))
        np.testing.assert_allclose(path[0], a)
        np.testing.assert_allclose(path[-1], c)
        assert _independent_check(robot, path)


@pytest.mark.parametrize("robot", ["panda", "tiago"])
def test_path_respects_the_resolution(make_backend, robot):
    b = make_backend(robot)
    (a, c), = _queries(b, robot, 1, seed=2)[0][:1]
    cfg = MotionConfig(active_joints=tuple(b.arm_joints))
    path = b.plan_motion(c, a, cfg)
    steps = np.abs(np.diff(path, axis=0))
    assert steps.max() <= 0.02 + 1e-9  # every joint here is revolute or moves < 1 cm
    tcp = np.array([b.forward_kinematics(q, ["gripper"])["gripper"].position for q in path])
    assert np.linalg.norm(np.diff(tcp, axis=0), axis=1).max() <= 0.01 + 1e-9


def test_planning_is_reproducible_for_a_seed(make_backend):
    b = make_backend("panda")
    (a, c), = _queries(b, "panda", 1, seed=3)[0][:1]
    p1 = b.plan_motion(c, a, MotionConfig(seed=4))
    p2 = b.plan_motion(c, a, MotionConfig(seed=4))
    np.testing.assert_array_equal(p1, p2)


def test_colliding_goal_fails_with_reason(make_backend):
    b = make_backend("panda")
    block = b.scene.fixed_pose("block")
    inside = b.inverse_kinematics("gripper", Pose(block.position, TOP_DOWN), config=IKConfig(collision_free=False))
    with pytest.raises(MotionPlanningFailure) as info:
        b.plan_motion(inside)
    assert info.value.reason == "goal_in_collision"


def test_unknown_planner_is_reported(make_backend):
    b = make_backend("panda")
    (a, c), = _queries(b, "panda", 1, seed=5)[0][:1]
    with pytest.raises(MotionPlanningFailure, match="no planner"):
        b.plan_motion(c, a, MotionConfig(planner="NoSuchPlanner"))


def test_other_ompl_planners_work(make_backend):
    b = make_backend("panda")
    (a, c), = _queries(b, "panda", 1, seed=6)[0][:1]
    path = b.plan_motion(c, a, MotionConfig(planner="RRT", timeout=5.0))
    assert _independent_check("panda", path)


def test_a_start_on_its_joint_limit_within_tolerance_is_planned_from(make_backend):
    """A start a rounding error outside a joint's limit passes the bounds check (1e-9), but
    to OMPL it is outside the space: every attempt failed with "start tree could not be
    initialized". It is clipped into the bounds first."""
    from lamp_pddl.backends.pinocchio.motion import plan_path

    b = make_backend("panda")
    (a, c), = _queries(b, "panda", 1, seed=7)[0][:1]
    robot, _ = b._need()
    lower, upper = b._lower.copy(), b._upper.copy()
    if c[0] > a[0]:  # the start's first joint sits just outside the limit on its side
        lower[0] = a[0] + 5e-10
    else:
        upper[0] = a[0] - 5e-10
    stats: dict = {}
    path = plan_path(robot, a, c, lower, upper, b.config_collides, MotionConfig(seed=0), stats, b._active(None))
    assert not stats["straight_line"]  # OMPL planned it (the wall is in the way)
    np.testing.assert_allclose(path[0], a, atol=1e-9)
    np.testing.assert_allclose(path[-1], c)
    assert np.all(path >= lower) and np.all(path <= upper) and _independent_check("panda", path)


def test_a_path_that_clips_a_thin_obstacle_is_planned_again_with_finer_edge_checks(make_backend):
    """A slab 0.03 rad thick across the first joint, beside the straight line only where the
    second joint is near its straight-line value: OMPL's edges at a coarse resolution jump it, the
    densified re-check finds the clip. With ``clip_retry`` the next attempt checks edges finer and
    goes around; without it the one attempt fails with ``recheck_failed``."""
    from lamp_pddl.backends.pinocchio.motion import plan_path

    b = make_backend("panda")
    (a, c), = _queries(b, "panda", 1, seed=7)[0][:1]
    robot, _ = b._need()
    mid = (a + c) / 2

    def collides(q):
        return b.config_collides(q) or (abs(q[0] - mid[0]) < 0.015 and abs(q[1] - mid[1]) < 0.4)

    coarse = MotionConfig(seed=0, attempts=1, validity_resolution=0.05)
    with pytest.raises(MotionPlanningFailure) as exc:
        plan_path(robot, a, c, b._lower, b._upper, collides, coarse, {}, b._active(None))
    assert exc.value.reason == "recheck_failed"
    stats: dict = {}
    path = plan_path(robot, a, c, b._lower, b._upper, collides,
                     MotionConfig(seed=0, attempts=1, validity_resolution=0.05, clip_retry=20.0), stats,
                     b._active(None))
    assert stats["attempts"] == 2
    np.testing.assert_allclose(path[0], a)
    np.testing.assert_allclose(path[-1], c)
    assert not any(collides(q) for q in path)
