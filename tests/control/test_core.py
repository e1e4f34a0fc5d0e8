"""The controller core: Python 2.7-compatible source, latency, bounds, signs, contact timing."""

from __future__ import annotations

import ast
import inspect

import pytest

from naogait.control import core
from naogait.control.config import ControllerConfig, controller_from_dict
from naogait.errors import ParameterError

L_AP, L_AR, L_HR = 4, 5, 1


def _refs(n: int = 100, phase: int = core.LEFT) -> core.References:
    return core.References([phase] * n, [0.02] * n, [0.0] * n, [20], [60], [1])


def _reading(gx: float = 0.0, gy: float = 0.0, fsr: list[float] | None = None) -> list[float]:
    return core.sensors(gx, gy, 0.0, 0.0, fsr or [12.0] * 4 + [0.0] * 4)


def test_the_source_is_python_2_7() -> None:
    """No f-strings, annotations, keyword-only arguments, walrus, nonlocal, async, yield
    from or matrix product in the code the robot runs."""
    tree = ast.parse(inspect.getsource(core))
    banned = (
        ast.JoinedStr,
        ast.AnnAssign,
        ast.NamedExpr,
        ast.Nonlocal,
        ast.AsyncFunctionDef,
        ast.YieldFrom,
        ast.MatMult,
    )
    for node in ast.walk(tree):
        assert not isinstance(node, banned), ast.dump(node)
        if isinstance(node, ast.FunctionDef):
            a = node.args
            assert node.returns is None and not a.kwonlyargs and not a.posonlyargs
            assert all(x.annotation is None for x in a.args)
        if isinstance(node, ast.Import | ast.ImportFrom):
            names = [n.name for n in node.names]
            assert set(names) <= {"division", "math"}, names


def _controller(**kw: object) -> core.Controller:
    cfg = ControllerConfig(noise_gyro=0.0, noise_angle=0.0, noise_fsr=0.0, **kw)  # type: ignore[arg-type]
    return core.Controller(cfg.gains(), _refs())


def test_latency_delays_the_readings_by_whole_ticks() -> None:
    c = _controller(latency=0.03, cop_enabled=False, timing_enabled=False, gyro_filter=0.0)
    outs = [c.step(_reading(gy=1.0))[1][L_AP] for _ in range(5)]
    assert outs[:3] == [0.0, 0.0, 0.0] and outs[3] > 0.0  # 30 ms = 3 ticks


def test_signs_and_bounds_of_the_gyro_feedback() -> None:
    """A forward pitch rate (+y) leans the support shin back (+AnklePitch); a roll rate to the
    right (+x) rolls it left (+AnkleRoll, +HipRoll); each bounded by its limit."""
    c = _controller(latency=0.0, cop_enabled=False, timing_enabled=False, gyro_filter=0.0)
    _, out = c.step(_reading(gx=0.1, gy=0.2))
    k = ControllerConfig().gyro_ankle_pitch
    assert out[L_AP] == pytest.approx(k * 0.2) and out[L_AR] == pytest.approx(k * 0.1)
    assert out[L_HR] == pytest.approx(k * 0.1) and out[10] == 0.0  # the right leg swings
    _, out = c.step(_reading(gx=100.0, gy=-100.0))
    assert out[L_AP] == pytest.approx(-ControllerConfig().max_ankle)
    assert out[L_HR] == pytest.approx(ControllerConfig().max_hip)
    assert out[0] == 0.0 and out[6] == 0.0  # HipYawPitch is never corrected


def test_cop_behind_the_plan_presses_the_toes() -> None:
    """The measured CoP at the heel (planned 2 cm ahead of the ankle): +AnklePitch grows."""
    c = _controller(latency=0.0, gyro_enabled=False, cop_enabled=True, timing_enabled=False)
    heel = [0.0, 0.0, 20.0, 20.0] + [0.0] * 4
    outs = [c.step(_reading(fsr=heel))[1][L_AP] for _ in range(10)]
    assert 0.0 < outs[0] < outs[-1]


def test_contact_timing_shifts_the_clock_by_at_most_max_shift() -> None:
    """Step lifts at tick 20, lands at 60 (right foot). A right foot loaded at tick 50 (late
    half) moves the clock to 60; with max_shift 50 ms it may move 5 ticks only."""
    c = _controller(latency=0.0, gyro_enabled=False, timing_enabled=True, max_shift=0.2)
    right_loaded = [6.0] * 4 + [6.0] * 4
    clocks = [c.step(_reading())[0] for _ in range(50)]
    assert clocks[-1] == 49.0
    c.step(_reading(fsr=right_loaded))
    assert c.clock == 60.0  # jumped to the landing
    c = _controller(latency=0.0, gyro_enabled=False, timing_enabled=True, max_shift=0.05)
    for _ in range(50):
        c.step(_reading())
    c.step(_reading(fsr=right_loaded))
    assert c.clock == 51.0  # too far: it did not jump
    c = _controller(latency=0.0, gyro_enabled=False, timing_enabled=True, max_shift=0.03)
    for _ in range(64):  # the right foot never lands: the clock holds at 60 for 3 ticks
        c.step(_reading())
    assert c.clock == 61.0 and c.shift == -3.0


def test_config_file_units_and_errors() -> None:
    cfg = controller_from_dict({"latency_ms": 30, "gyro": {"ankle_pitch": 0.02, "enabled": True}})
    assert cfg.latency == pytest.approx(0.03) and cfg.gyro_ankle_pitch == 0.02
    for bad, needle in (
        ({"latency_ms": 25}, "multiple of the 10 ms cycle"),
        ({"cop": {"pitch": -1.0}}, "must be >= 0"),
        ({"timing": {"enabled": 1}}, "true or false"),
        ({"noise": {"gyro": "x"}}, "must be a number"),
        ({"limits": {"knee_deg": 3}}, "unknown key"),
    ):
        with pytest.raises(ParameterError, match=needle):
            controller_from_dict(bad)


def test_the_robot_side_tables_are_naogaits() -> None:
    """control/core.py keeps its own copy of the leg-joint names and FSR positions (it runs
    stand-alone on the robot); they must be model.constants' (exact)."""
    from naogait.model import constants as c

    assert list(core.LEG_JOINTS) == [*c.LEG_JOINTS["left"], *c.LEG_JOINTS["right"]]
    fsr = [c.FSR_POSITIONS[n] for side in ("left", "right") for n in c.FSR_NAMES[side]]
    assert [tuple(map(float, p)) for p in fsr] == [tuple(p) for p in core.FSR_XY]
