"""Walks planned, simulated and measured: each of issue 14's walks reaches its target."""

from __future__ import annotations

import math

import numpy as np
import pytest

from naogait.control.config import ControllerConfig
from naogait.gait.plan_check import DEFAULT_LIMITS
from naogait.sim.config import SimConfig
from naogait.walking import SUITE, WalkCommand, walk_summary, walks

SUITE_NAMES = list(SUITE)


def _assert_reached(w: object, cm: float = 5.0, deg: float = 5.0) -> None:
    d, e = w.error  # type: ignore[attr-defined]
    assert not w.run.sim.fell  # type: ignore[attr-defined]
    assert d < cm / 100 and e < math.radians(deg), (d, math.degrees(e))
    assert not w.run.joints.violations, w.run.joints.violations[:2]  # type: ignore[attr-defined]
    assert w.geometry.clearance.min() >= DEFAULT_LIMITS.gap - 1e-9  # type: ignore[attr-defined]


CLOSED = SimConfig(controller=ControllerConfig())  # the balance controller, sag compensated


def test_a_short_turning_walk_reaches_its_target() -> None:
    """0.3 m ahead and 0.1 m left while turning 30 deg, pure-PD servos with the balance
    controller: within 1 cm and 2 deg."""
    w = walks([WalkCommand(to=(0.3, 0.1, math.radians(30.0)))], cfg=CLOSED, threads=1)[0]
    _assert_reached(w, cm=1.0, deg=2.0)
    s = walk_summary(w)
    assert s["target"] == {"x_m": 0.3, "y_m": 0.1, "yaw_rad": round(math.radians(30.0), 5)}
    assert s["planned_final"] == s["target"]  # the plan lands exactly (x_pini = 0)
    assert set(s["delta_w_mm"]) == {"right", "left"}  # type: ignore[arg-type]


@pytest.mark.slow
def test_every_walk_of_the_suite_reaches_its_target() -> None:
    """Issue 14's walks, pure-PD servos with the balance controller (issue 33's heading
    target): no fall, within 5 cm and 5 deg, no joint limit broken, soles >= 5 mm apart
    (docs/gait.md, "Measured walks")."""
    results = walks(list(SUITE.values()), cfg=CLOSED, threads=2)
    for name, w in zip(SUITE_NAMES, results, strict=True):
        try:
            _assert_reached(w)
        except AssertionError as exc:
            raise AssertionError(f"{name}: {exc}") from None


@pytest.mark.slow
def test_velocity_commands_at_the_step_limits_walk() -> None:
    """The default (double-support) body at its planners' limits, with the balance
    controller: 0.16 m/s forward (0.08-m steps of 0.5 s), 0.055 m/s sideways, 18 deg/s turning
    (docs/gait.md, "Fastest walks")."""
    commands = [
        WalkCommand(velocity=(0.16, 0.0, 0.0), duration=8.0),
        WalkCommand(velocity=(0.0, 0.055, 0.0), duration=8.0),
        WalkCommand(velocity=(0.0, 0.0, math.radians(18.0)), duration=8.0),
    ]
    for w in walks(commands, cfg=CLOSED, threads=2):
        _assert_reached(w)
        assert np.isfinite(w.sim_final).all()
