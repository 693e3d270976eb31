"""Shared test set-up that several test directories need."""
import os
import signal
import time
import uuid
from pathlib import Path

import numpy as np
import pytest


@pytest.fixture
def rng() -> np.random.Generator:
    """A generator with a fixed seed, so randomised unit tests check the same cases every run."""
    return np.random.default_rng(20240611)


@pytest.fixture
def marked_processes(monkeypatch):
    """``live() -> ["pid cmdline", ...]``: the running processes started during this test.

    Every process started from here on carries ``LAMP_TEST_MARK=<fresh id>`` in its environment
    (children inherit it), so ``live()`` finds each planner or worker the test started, even one
    orphaned by its parent, and none of another job's (an evaluation beside the suite runs Fast
    Downward too). Zombies have no readable environment and are not listed: they have ended.
    Whatever is still marked when the test ends is killed, so a failing test leaves nothing.
    """
    entry = f"LAMP_TEST_MARK={uuid.uuid4().hex}".encode()
    monkeypatch.setenv("LAMP_TEST_MARK", entry.decode().split("=", 1)[1])

    def live(within: float = 0.0) -> list[str]:
        """The marked processes alive now, or (``within`` > 0) still alive after waiting up to
        ``within`` seconds for them to end: a killed process takes a moment to exit."""
        deadline = time.monotonic() + within
        while (out := _scan()) and time.monotonic() < deadline:
            time.sleep(0.1)
        return out

    def _scan() -> list[str]:
        out = []
        for d in Path("/proc").iterdir():
            if d.name.isdigit() and int(d.name) != os.getpid():
                try:
                    env = (d / "environ").read_bytes().split(b"\0")
                    cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
                except OSError:
                    continue
                if entry in env:
                    out.append(f"{d.name} {cmd}")
        return out

    yield live
    for p in live():
        try:
            os.kill(int(p.split()[0]), signal.SIGKILL)
        except OSError:
            pass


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
