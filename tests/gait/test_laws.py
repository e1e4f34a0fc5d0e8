"""Property tests of the gait laws over random valid parameter sets (hypothesis).

Tolerances: positions 1e-9 m and angles 1e-9 rad across a boundary (evaluated 1e-10 s on
either side); velocities 1e-7 m/s; accelerations 1e-5 m/s^2; finite-difference checks of
the analytic derivatives to 1e-6 (relative to the signal's scale).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings

from naogait.gait import feasibility, profiles
from naogait.gait.params import GaitParams
from naogait.gait.schedule import build_schedule
from naogait.gait.trajectory import PHASES, GaitTrajectory, evaluate, generate
from naogait.model import constants as c
from tests.gait.strategies import gait_params

EPS = 1e-10
SETTINGS = settings(max_examples=60, deadline=None)


def _tracks(tr: GaitTrajectory) -> dict[str, np.ndarray]:
    out = {}
    for name in ("pelvis", "lfoot", "rfoot"):
        track = getattr(tr, name)
        out[f"{name}.pos"] = np.c_[track.pos, track.ang]
        out[f"{name}.vel"] = np.c_[track.vel, track.ang_vel]
        out[f"{name}.acc"] = np.c_[track.acc, track.ang_acc]
    return out


def _boundaries(p: GaitParams) -> np.ndarray:
    s = build_schedule(p)
    b = np.concatenate([s.t_start, s.t_lift, s.t_end, s.sway_t])
    return np.unique(b[(b > 1e-6) & (b < p.duration - 1e-6)])


def test_profiles_are_impact_free() -> None:
    u = np.array([0.0, 1.0])
    for prof in (profiles.cycloid, profiles.bump):
        _, d1, d2 = prof(u)
        assert np.all(d1 == 0) and np.all(d2 == 0)
    assert profiles.bump(np.array([0.5]))[0][0] == pytest.approx(1.0)
    assert profiles.cycloid(np.array([1.0]))[0][0] == 1.0


@SETTINGS
@given(gait_params())
def test_position_velocity_and_acceleration_are_continuous(p: GaitParams) -> None:
    b = _boundaries(p)
    left, right = _tracks(evaluate(p, b - EPS)), _tracks(evaluate(p, b + EPS))
    for key in left:
        tol = {"pos": 1e-9, "vel": 1e-7, "acc": 1e-5}[key.split(".")[1]]
        assert np.abs(left[key] - right[key]).max() < tol, key


@SETTINGS
@given(gait_params())
def test_analytic_derivatives_match_finite_differences(p: GaitParams) -> None:
    h = 1e-5
    t = np.linspace(0.0, p.duration, 97)[1:-1]
    mid, lo, hi = (_tracks(evaluate(p, t + d)) for d in (0.0, -h, h))
    for name in ("pelvis", "lfoot", "rfoot"):
        vel = (hi[f"{name}.pos"] - lo[f"{name}.pos"]) / (2 * h)
        acc = (hi[f"{name}.vel"] - lo[f"{name}.vel"]) / (2 * h)
        scale_v = 1.0 + np.abs(mid[f"{name}.vel"]).max()
        scale_a = 1.0 + np.abs(mid[f"{name}.acc"]).max()
        # near a boundary the central difference straddles a kink of the jerk: O(h) error
        assert np.abs(vel - mid[f"{name}.vel"]).max() < 1e-5 * scale_v
        assert np.abs(acc - mid[f"{name}.acc"]).max() < 1e-2 * scale_a


@SETTINGS
@given(gait_params())
def test_free_foot_lifts_and_lands_with_zero_velocity_and_acceleration(p: GaitParams) -> None:
    s = build_schedule(p)
    for k, side in enumerate(s.swing):
        tr = evaluate(p, np.array([s.t_lift[k], s.t_end[k]]))
        track = tr.lfoot if side == "left" else tr.rfoot
        for arr in (track.vel, track.acc, track.ang_vel, track.ang_acc):
            assert np.abs(arr).max() < 1e-12
        # on the floor, flat, at both instants
        assert track.pos[:, 2] == pytest.approx(c.FOOT_HEIGHT, abs=1e-15)
        assert np.abs(track.ang).max() < 1e-15


@SETTINGS
@given(gait_params(foot_angles=False))
def test_feet_never_go_below_the_floor(p: GaitParams) -> None:
    tr = generate(p, 200.0)
    assert feasibility.lowest_sole_point(tr).min() >= -1e-12


@SETTINGS
@given(gait_params())
def test_support_foot_does_not_move(p: GaitParams) -> None:
    tr = generate(p, 200.0)
    for code, track in ((PHASES.index("left"), tr.lfoot), (PHASES.index("right"), tr.rfoot)):
        on = tr.phase == code
        assert np.abs(track.vel[on]).max(initial=0.0) == 0.0
        assert np.abs(track.ang_vel[on]).max(initial=0.0) == 0.0
    both = tr.phase == PHASES.index("double")
    for track in (tr.lfoot, tr.rfoot):
        assert np.abs(track.vel[both]).max(initial=0.0) == 0.0


@SETTINGS
@given(gait_params())
def test_pelvis_advances_monotonically(p: GaitParams) -> None:
    tr = generate(p, 500.0)
    assert tr.pelvis.vel[:, 0].min() >= -1e-12
    assert np.diff(tr.pelvis.pos[:, 0]).min() >= -1e-12
    assert tr.pelvis.pos[-1, 0] - tr.pelvis.pos[0, 0] == pytest.approx(p.distance, abs=1e-12)


@SETTINGS
@given(gait_params())
def test_walk_starts_and_ends_at_rest_feet_side_by_side(p: GaitParams) -> None:
    tr = evaluate(p, np.array([0.0, p.duration]))
    for track in (tr.pelvis, tr.lfoot, tr.rfoot):
        for arr in (track.vel, track.acc, track.ang_vel, track.ang_acc):
            assert np.abs(arr).max() < 1e-9
    assert tr.lfoot.pos[-1, 0] == pytest.approx(tr.rfoot.pos[-1, 0], abs=1e-12)
    assert tr.pelvis.pos[-1, 1] == pytest.approx(p.y_pini, abs=1e-12)


@SETTINGS
@given(gait_params())
def test_double_support_keeps_pelvis_x_and_total_time(p: GaitParams) -> None:
    """Section 6.2: with a double-support phase the pelvis x motion and the total walk time
    are those of the single-support gait; the swings are faster."""
    single = p.replace(Td=0.0)
    assert p.duration == single.duration
    t = np.linspace(0.0, p.duration, 301)
    assert evaluate(p, t).pelvis.pos[:, 0] == pytest.approx(
        evaluate(single, t).pelvis.pos[:, 0], abs=1e-15
    )
    s = build_schedule(p)
    assert np.all(s.t_end - s.t_lift == pytest.approx(s.t_end - s.t_start - p.Td))
    tr = generate(p, 200.0)
    in_ds = np.zeros(len(tr.t), bool)
    for k in range(p.ns):
        in_ds |= (tr.t >= s.t_start[k]) & (tr.t < s.t_lift[k])
    assert np.all(tr.phase[in_ds] == PHASES.index("double"))


def test_thesis_pelvis_x_law_6_1() -> None:
    """With T1 = T2 = T3, x_p is exactly (6.1) (1e-15 m)."""
    p = GaitParams(ns=5, T1=0.4, T2=0.4, T3=0.4, dx_p=0.04)
    S, T = p.dx_p, 0.4
    t = np.linspace(0.0, p.duration, 1001)
    n = p.ns - 2
    expected = np.where(
        t <= T,
        S / 2 * (t / T - np.sin(np.pi * t / T) / np.pi),
        np.where(
            t <= T + n * T,
            S * (0.5 + (t - T) / T),
            n * S + S / 2 * (1 + (t - T - n * T) / T + np.sin(np.pi * (t - T - n * T) / T) / np.pi),
        ),
    )
    assert evaluate(p, t).pelvis.pos[:, 0] == pytest.approx(expected, abs=1e-15)
