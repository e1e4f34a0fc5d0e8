"""The engine's core alone (no robot): its source is the robot's Python, it walks periodic
steps at the commanded speed within the step limits, clips commands with a warning, and
moves a step when the capture point is pushed. Tolerances: 1e-9 m (periodic steps), 1 mm."""

from __future__ import annotations

import ast
import inspect
import math
from dataclasses import asdict
from itertools import pairwise

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from naogait.engine import core, legs, pattern, robot, steps
from naogait.engine.params import EngineParams, engine_params_from_dict
from naogait.errors import ParameterError

LIMITS = {"forward": 0.08, "backward": 0.04, "separation": 0.155, "turn": math.radians(18.0)}
CENTROID = (0.0207, 0.0057)
COM = (0.0113, 0.0, -0.0512)


def _engine(**kw: float) -> core.WalkEngine:
    p = asdict(EngineParams(max_late=0.0, **kw))  # the core alone: no FSRs, land on time
    return core.WalkEngine(p, LIMITS, CENTROID, COM)


@pytest.mark.parametrize("module", [core, steps, pattern, legs, robot])
def test_the_source_is_python_2_7(module: object) -> None:
    tree = ast.parse(inspect.getsource(module))  # type: ignore[arg-type]
    banned = (ast.JoinedStr, ast.AnnAssign, ast.NamedExpr, ast.Nonlocal, ast.MatMult)
    allowed = {"division", "math", "dcm_zmp", "lipm_step", "legs", "Any", *steps.__dict__}
    for node in ast.walk(tree):
        assert not isinstance(node, banned), ast.dump(node)
        if isinstance(node, ast.FunctionDef):
            assert node.returns is None and all(x.annotation is None for x in node.args.args)
        if isinstance(node, ast.Import | ast.ImportFrom):
            assert {n.name for n in node.names} <= allowed  # math, and the engine's own files
        if isinstance(node, ast.ImportFrom):  # the engine's own files, relative: one package
            assert node.module in {"__future__", "typing"} or node.level == 1, ast.dump(node)
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            assert not (node.value.id == "math" and node.attr == "isfinite")  # not in 2.7


def test_forward_walking_is_periodic_at_the_commanded_speed() -> None:
    e = _engine()
    e.command(0.1, 0.0, 0.0)
    for _ in range(800):
        e.tick(None)
    steps = e.steps[4:]
    dx = [b[1] - a[1] for a, b in pairwise(steps)]
    # 1e-3 m: the core's step ends on the tick after step_time (the ticks' sum rounds below
    # it), while the DCM tracking holds the capture point at the step's planned end and moves
    # the ZMP for that tick (measured 0.57 mm)
    assert max(abs(x - 0.1 * e.p["step_time"]) for x in dx) < 1e-3
    sides = [s[0] for s in steps]
    assert all(a != b for a, b in pairwise(sides))  # left, right, ...


@pytest.mark.parametrize(
    ("vy", "turn_deg", "width", "tol"),
    [
        (0.08, 0.0, 0.10, 1e-6),
        (-0.07, 0.0, 0.10, 1e-6),
        (0.06, 0.0, EngineParams().width, 1e-4),
        (0.0, 30.0, EngineParams().width, 1e-6),
        (0.0, -45.0, EngineParams().width, 1e-6),
    ],
)
def test_sideways_and_turning_strides_follow_the_command(
    vy: float, turn_deg: float, width: float, tol: float
) -> None:
    """Sideways, one step opens the stance and the next closes it to the narrowest allowed
    (or the width less the stride's half); turning, the sole on the turn's side turns and the
    other one follows (``tol`` m/s on the stride's speed: 1e-6 at 0.10-m width; at the default
    0.12 m the wider sway's capture point moves the steps by up to 2e-5 m/s at 0.08 m/s, and
    the closing step lands 7 mm wide at 0.07 m/s, so it is checked at 0.06 m/s to 1e-4; 1e-9
    rad; the closing stance to 6 mm at 0.10 m, 8 mm at 0.12: measured 7.3 mm wide)."""
    e = _engine(width=width)
    warn = e.command(0.0, vy, math.radians(turn_deg))
    assert warn == []
    vy = e.cmd[1]
    for _ in range(1000):
        e.tick(None)
    T = steps.step_time(e.cmd, e.p)  # side_step_time sideways, step_time turning
    a, b = e.steps[-3], e.steps[-1]  # one stride of the same foot
    assert abs(steps.wrap(b[3] - a[3]) - 2 * T * math.radians(turn_deg)) < 1e-9
    if turn_deg == 0.0:
        assert abs((b[2] - a[2]) / (2 * T) - vy) < tol
        seps = sorted(abs(s[2] - r[2]) for s, r in pairwise(e.steps[-4:]))
        # the closing step: the width less the stride's half, at least the narrowest allowed;
        # 6 mm: it lands up to 5.2 mm wider (the DCM tracking's ZMP on the tick a step ends
        # late, test_forward_walking_is_periodic_at_the_commanded_speed)
        narrowest = steps.MIN_SEPARATION + steps.SEPARATION_MARGIN
        close = max(narrowest, e.p["width"] - abs(vy) * T)
        assert seps[0] == pytest.approx(close, abs=6e-3 if width == 0.10 else 8e-3)


@settings(max_examples=25, deadline=None)
@given(st.floats(-0.2, 0.4), st.floats(-0.3, 0.3), st.floats(-2.5, 2.5))
def test_footsteps_stay_within_the_step_limits_and_never_cross(
    vx: float, vy: float, w: float
) -> None:
    e = _engine()
    e.command(vx, vy, w)
    for _ in range(400):
        e.tick(None)
    feet = {"left": [0.0, 0.05, 0.0], "right": [0.0, -0.05, 0.0]}
    for side, x, y, yaw in e.steps:
        other = feet["right" if side == "left" else "left"]
        rx, ry = steps.rot(-other[2], x - other[0], y - other[1])
        out = ry if side == "left" else -ry
        assert -LIMITS["backward"] - 1e-9 <= rx <= LIMITS["forward"] + 1e-9
        assert steps.MIN_SEPARATION - 1e-9 <= out <= LIMITS["separation"] + 1e-9
        assert abs(steps.wrap(yaw - other[2])) <= LIMITS["turn"] + 1e-9
        feet[side] = [x, y, yaw]


def test_commands_are_clipped_with_a_warning() -> None:
    e = _engine()
    assert e.command(0.1, 0.0, 0.0) == []
    warn = e.command(5.0, float("nan"), -9.0)
    turn_max = min(e.p["max_turn"], LIMITS["turn"] / e.p["step_time"])  # the step's turn limit
    vx_max = min(e.p["max_vx"], LIMITS["forward"] / e.p["step_time"])  # the step's forward limit
    assert vx_max < e.p["max_vx"]  # 0.08 m per 0.36-s step: 0.222 m/s, below the 0.3 asked
    assert e.cmd == pytest.approx([vx_max / math.sqrt(2), 0.0, -turn_max / math.sqrt(2)], abs=1e-12)
    assert len(warn) == 4 and "not a number" in warn[1] and "scaled down" in warn[3]
    # sideways, a stride opens to 0.155 m and closes to 0.088 m: 0.067 m per two steps of
    # side_step_time
    T = e.p["side_step_time"]
    assert len(e.command(0.0, 0.12, 0.0)) == 1 and e.cmd[1] == pytest.approx(0.067 / (2 * T))


def test_a_pushed_capture_point_moves_the_next_step() -> None:
    """A sideways kick of the pattern's velocity mid-step moves the foothold toward it."""
    a, b = _engine(), _engine()
    for e in (a, b):
        e.command(0.1, 0.0, 0.0)
        for _ in range(70):
            e.tick(None)
    b.v[1] += 0.2  # a push to the left
    ta, _ = a._foothold()
    tb, _ = b._foothold()
    assert tb[1] > ta[1] + 0.001


def test_a_step_is_caught_short_only_from_its_second_tick() -> None:
    """The foothold asked on a step's first tick is predicted before the step's DCM tracking
    has moved the ZMP (walking at 0.2 m/s it lies 3-11 cm beyond the step limits there, and
    within them a tick later): it does not shorten the step. A capture point still beyond
    them on the next tick does, by two ticks per tick (1e-12 s)."""
    e = _engine()
    e.command(0.1, 0.0, 0.0)
    while len(e.steps) < 4:
        e.tick(None)
    assert e.mode == core.WALK and e.t_step == 0.0 and e.T == e.T0
    out = 1.0 if e.stance == "right" else -1.0  # toward the swing foot
    e.v[1] += out * 0.6  # a push the widest stance cannot catch
    assert e._foothold()[1] > core.CATCH_MISS
    e.tick(None)
    assert not e.catching and e.T == e.T0
    e.tick(None)
    assert e.catching and e.T == pytest.approx(e.T0 - 2 * e.dt, abs=1e-12)


def test_sideways_steps_last_side_step_time() -> None:
    """A step lasts ``step_time`` walking straight or turning and ``side_step_time`` from a
    sideways command of SIDE_FULL on, linearly between (1e-12 s); the core walks them (each
    step within the tick it ends on: 0.01 s + 1e-9)."""
    p = asdict(EngineParams())
    T, side = p["step_time"], p["side_step_time"]
    assert side < T
    assert steps.step_time([0.2, 0.0, 0.5], p) == T
    half = steps.step_time([0.0, -steps.SIDE_FULL / 2, 0.0], p)
    assert half == pytest.approx((T + side) / 2, abs=1e-12)
    assert steps.step_time([0.1, 0.2, 0.0], p) == side
    e = _engine()
    e.command(0.0, 0.06, 0.0)
    for _ in range(600):
        e.tick(None)
    durations = [b - a for a, b in pairwise(e.exchanges[2:])]
    assert len(durations) > 10
    assert all(side - 1e-9 <= d <= side + e.dt + 1e-9 for d in durations)


def test_parameters_are_checked() -> None:
    with pytest.raises(ParameterError, match="step_time"):
        EngineParams(step_time=2.0)
    with pytest.raises(ParameterError, match="latency"):
        EngineParams(latency=0.015)
    with pytest.raises(ParameterError, match="compare_delay"):
        EngineParams(compare_delay=0.025)
    with pytest.raises(ParameterError, match="unknown key"):
        engine_params_from_dict({"step_tim": 0.3})


def test_standing_steers_the_capture_point_back() -> None:
    """A robot standing 1 cm off the pattern (a calibration error, all bias) does not walk the
    pattern away: it stays within 5 mm of the feet's middle over 3 s (1 mm: the bias)."""
    e = _engine()
    for _ in range(300):
        meas = [e.c[0] + 0.01, e.c[1] - 0.01, 0.0, 0.0, 20.0, 20.0, 0.0]
        e.tick(meas)
    mid = e._between()
    assert math.hypot(e.c[0] - mid[0], e.c[1] - mid[1]) < 0.005
    assert e.bias[0] == pytest.approx(0.01, abs=1e-3) and e.bias[1] == pytest.approx(
        -0.01, abs=1e-3
    )


def test_short_strides_raise_the_planned_speed_until_a_step_must_catch() -> None:
    """Strides that make 0.08 of a commanded 0.1 m/s add 0.3 of the missing 0.02 m/s per step
    (up to SPEED_FIX_MAX); a step shortened to catch halves the correction (1e-12 m/s)."""
    e = _engine()
    e.command(0.1, 0.0, 0.0)
    T = e.p["step_time"]
    e.steps = [
        ("left", 0.0, 0.05, 0.0),
        ("right", 0.0, -0.05, 0.0),
        ("left", 0.08 * 2 * T, 0.05, 0.0),
    ]
    e.exchanges = [0.0, T, 2 * T]
    e.speed_fix = steps.speed_fix(e.speed_fix, e.cmd, e.steps, e.exchanges, False)
    assert e.speed_fix[0] == pytest.approx(steps.SPEED_GAIN * 0.02, abs=1e-12)
    e.speed_fix = steps.speed_fix(e.speed_fix, e.cmd, e.steps, e.exchanges, True)
    assert e.speed_fix[0] == pytest.approx(steps.SPEED_GAIN * 0.01, abs=1e-12)


def test_it_walks_to_a_pose_and_stops() -> None:
    """walk_to (NAOqi's moveTo): the feet's middle ends within 2 cm and 0.05 rad of the pose,
    standing, and no command beyond half the engine's speeds was used."""
    e = _engine()
    e.walk_to(0.5, 0.2, math.radians(60.0))
    fastest = 0.0
    for _ in range(3000):
        e.tick(None)
        fastest = max(fastest, abs(e.cmd[0]) / e.p["max_vx"])
    a, b = e.feet["left"], e.feet["right"]
    assert e.mode == core.STAND and e.goal is None and fastest <= core.GOAL_SPEED + 1e-12
    assert math.hypot((a[0] + b[0]) / 2 - 0.5, (a[1] + b[1]) / 2 - 0.2) < 0.02
    assert abs(steps.wrap((a[2] + b[2]) / 2 - math.radians(60.0))) < 0.05


def test_it_stops_only_when_both_feet_can_stop_it() -> None:
    """Told to stop, the engine closes its feet and enters its stop only with the capture
    point within STOP_REACH of the feet's middle and the CoM slower than STOP_SPEED along
    the heading; a forward kick before the stop takes one more step first (measured 2 and
    3). Exact (the rule)."""
    taken = []
    for kick in (0.0, 0.15):
        e = _engine()
        e.command(0.2, 0.0, 0.0)
        for _ in range(300):
            e.tick(None)
        e.v[0] += kick
        e.command(0.0, 0.0, 0.0)
        walked = len(e.steps)
        while e.mode != core.STOP:
            e.tick(None)
            assert e.time < 20.0
        mid = e._between()
        assert abs(e.c[0] + e.v[0] / e.omega - mid[0]) < core.STOP_REACH
        assert abs(e.v[0]) < core.STOP_SPEED and e._closed()
        taken.append(len(e.steps) - walked)
    assert taken[1] > taken[0] >= 1


def test_dcm_tracking_leaves_the_zmp_on_the_centroid_on_the_nominal_path() -> None:
    """On the step's nominal capture-point path the stance ZMP is the sole's centroid (1e-12 m);
    off it, the ZMP moves the error's way by DCM_GAIN times it, within ZMP_REACH of the
    centroid in the sole's frame."""
    e = _engine()
    e.command(0.1, 0.0, 0.0)
    while e.mode != "walk" or e.t_step < 0.1:
        e.tick(None)
    pose = e.feet[e.stance]
    z0 = e._point(e.stance, pose)
    b = e._offset(e.stance, pose)
    g = math.exp(e.omega * min(e.t_step, e.T))
    nominal = [z0[i] + b[i] * g for i in range(2)]
    e.c = [nominal[i] - e.v[i] / e.omega for i in range(2)]  # the state on its path
    e._track()
    assert max(abs(e.zmp[i] - z0[i]) for i in range(2)) < 1e-12
    for err, expect in ((0.01, (core.DCM_GAIN[0] * 0.01, 0.0)), (0.5, (core.ZMP_REACH[0], 0.0))):
        e.c = [nominal[0] - e.v[0] / e.omega + err, nominal[1] - e.v[1] / e.omega]
        e._track()
        ex, ey = steps.rot(-pose[2], e.zmp[0] - z0[0], e.zmp[1] - z0[1])
        assert abs(ex - expect[0]) < 1e-9 and abs(ey - expect[1]) < 1e-9
    e.c = [nominal[0] - e.v[0] / e.omega, nominal[1] - e.v[1] / e.omega - 0.5]
    e._track()
    _, ey = steps.rot(-pose[2], e.zmp[0] - z0[0], e.zmp[1] - z0[1])
    assert abs(ey + core.ZMP_REACH[1]) < 1e-9


def test_a_delayed_comparison_does_not_pull_a_pattern_its_measurement_lags() -> None:
    """Measured exactly as the pattern was 20 ms ago (the sensing latency), an engine whose
    ``compare_delay`` is 20 ms walks as if it measured nothing (1e-12 m: the same arithmetic);
    one comparing with the current pattern is dragged back by the lag (measured: its CoM
    ends 3.3 cm behind after 4 s at 0.2 m/s; held to 5 mm)."""

    def walk(delay: float, fed: bool) -> core.WalkEngine:
        e = _engine(compare_delay=delay)
        e.command(0.2, 0.0, 0.0)
        past = [[e.c[0], e.c[1], e.v[0], e.v[1]]] * 3
        for _ in range(400):
            e.tick(past[-3] + [100.0, 100.0, 0.0] if fed else None)
            past.append([e.c[0], e.c[1], e.v[0], e.v[1]])
        return e

    free, delayed, current = walk(0.0, False), walk(0.02, True), walk(0.0, True)
    pairs = zip(free.c + free.v, delayed.c + delayed.v, strict=True)
    assert max(abs(a - b) for a, b in pairs) < 1e-12
    assert free.c[0] - current.c[0] > 0.005
