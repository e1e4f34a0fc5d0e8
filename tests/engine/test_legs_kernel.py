"""The compiled IK of many worlds (naogait.engine.legs_kernel) against the robot's own plain
Python (naogait.engine.legs via EngineRobot.ik): written operation for operation alike, so
the same angles to 1e-12 rad for the same engine poses (measured: equal to 4e-16 over 3000
poses), the same refusals, and the coupling exact."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from naogait.engine.legs_kernel import LegsKernel
from naogait.engine.motion import _LEGS, EngineMotion, straight


def _robot_and_kernel() -> tuple[object, LegsKernel]:
    m = EngineMotion(straight(0.0), 0.1)
    return m.robots[0], m.kernel


ROBOT, KERNEL = _robot_and_kernel()


def _out(
    dx: float, sep: float, turn: float, lift: float, yaw: float, left: bool, h: float
) -> dict[str, object]:
    sign = -1.0 if left else 1.0  # the free foot on the other side of the support one
    sup, free = [0.0, 0.0, 0.0, 0.0], [dx, sign * sep, lift, turn]
    return {
        "torso": [dx / 2, sign * sep / 2, h, yaw],
        "left": sup if left else free,
        "right": free if left else sup,
        "support": "left" if left else "right",
        "mode": "walk",
    }


@settings(max_examples=60, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.floats(-0.06, 0.06),
            st.floats(0.08, 0.14),
            st.floats(-0.4, 0.4),
            st.floats(0.0, 0.03),
            st.floats(-0.3, 0.3),
            st.booleans(),
            st.floats(0.28, 0.33),
        ),
        min_size=1,
        max_size=6,
    )
)
def test_the_kernel_is_the_robots_ik(poses: list[tuple[float, ...]]) -> None:
    """Every world's 12 leg angles = EngineRobot.ik's (1e-12 rad; a pose out of reach: the
    robot keeps its last targets, the kernel says not ok)."""
    outs = [_out(*p) for p in poses]  # type: ignore[arg-type]
    arr = np.array([[o["torso"], o["left"], o["right"]] for o in outs])
    q, ok = KERNEL(arr, np.array([o["support"] == "left" for o in outs]))
    for i, o in enumerate(outs):
        before = ROBOT.unreachable  # type: ignore[attr-defined]
        mine = np.array(ROBOT.ik(o))[_LEGS]  # type: ignore[attr-defined]
        reached = ROBOT.unreachable == before  # type: ignore[attr-defined]
        assert bool(ok[i]) == reached
        if reached:
            assert q[i, 0] == q[i, 6]  # one HipYawPitch
            assert np.abs(np.clip(q[i], *ROBOT_RANGES) - mine).max() < 1e-12


ROBOT_RANGES = (
    np.array(ROBOT.body["lower"])[_LEGS],  # type: ignore[attr-defined]
    np.array(ROBOT.body["upper"])[_LEGS],  # type: ignore[attr-defined]
)


def test_a_pose_out_of_reach_is_reported_per_world() -> None:
    """A torso 0.45 m up (the legs are 0.2 m long) is not ok; the world beside it is."""
    outs = [_out(0.0, 0.1, 0.0, 0.0, 0.0, True, 0.45), _out(0.0, 0.1, 0.0, 0.0, 0.0, True, 0.31)]
    arr = np.array([[o["torso"], o["left"], o["right"]] for o in outs])
    _, ok = KERNEL(arr, np.array([True, True]))
    assert ok.tolist() == [False, True]
