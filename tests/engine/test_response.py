"""The steps a command takes to be walked (naogait.engine.response), on made-up torso paths
whose answer is known: a stride's sway cancels, the count starts at the command, a command
never reached is -1. Tolerances: 1e-9 (exact arithmetic on the made-up paths)."""

from __future__ import annotations

import math

import numpy as np

from naogait.engine.response import TOLERANCE, command_response, within

DT = 0.002
STEP = 0.36


def path(v: float, t_start: float, duration: float = 6.0, turn: float = 0.0, sway: float = 0.0):
    """A torso standing until ``t_start`` then walking at ``v`` [m/s] ahead (turning at
    ``turn`` [rad/s]), swaying ``sway`` [m] sideways with the stride's period (a left and a
    right step), off the exchanges; exchanges every STEP."""
    t = np.arange(0.0, duration, DT)
    moving = np.clip(t - t_start, 0.0, None)
    heading = turn * moving
    if turn:
        x, y = v / turn * np.sin(heading), v / turn * (1 - np.cos(heading))
    else:
        x, y = v * moving, np.zeros_like(t)
    side = sway * np.sin(math.pi * t / STEP + 0.7)
    pos = np.c_[x - np.sin(heading) * side, y + np.cos(heading) * side]
    exchanges = list(np.arange(STEP, duration, STEP))
    return pos, heading, exchanges


def test_a_command_is_reached_at_the_first_stride_walked_under_it() -> None:
    pos, heading, ex = path(0.2, 1.0, sway=0.02)
    r = command_response([(0.0, 0.0, 0.0, 0.0), (1.0, 0.2, 0.0, 0.0)], ex, pos, heading, DT)
    assert r[0].steps == 2 and r[0].reached[0] == 0.0  # standing: the first stride (0-0.72 s)
    # the exchanges after 1.0 s: 1.08, 1.44, 1.80; the stride 0.72-1.44 is 0.44 s at 0.2 m/s
    # (0.122 m/s), the stride 1.08-1.80 all of it
    assert r[1].steps == 3
    assert np.allclose(r[1].reached, (0.2, 0.0, 0.0), atol=1e-9)  # the sway cancels


def test_velocity_is_in_the_heading_and_turns_count() -> None:
    pos, heading, ex = path(0.1, 0.0, turn=0.5)
    (r,) = command_response([(0.0, 0.1, 0.0, 0.5)], ex, pos, heading, DT)
    # over a stride on a circle the chord is shorter than the arc, and it points half the
    # stride's turn behind the heading at its end
    chord = 2 * 0.1 / 0.5 * math.sin(0.5 * 0.72 / 2) / 0.72
    want = (chord * math.cos(0.18), -chord * math.sin(0.18), 0.5)
    assert np.allclose(r.reached, want, atol=1e-9) and r.steps == 2


def test_a_command_never_reached_is_minus_one() -> None:
    pos, heading, ex = path(0.1, 0.0)
    (r,) = command_response([(0.0, 0.3, 0.0, 0.0)], ex, pos, heading, DT)
    assert r.steps == -1 and abs(r.reached[0] - 0.1) < 1e-9


def test_the_tolerance() -> None:
    lin, share = TOLERANCE["linear"], TOLERANCE["linear_share"]
    assert within((0.0, lin * 0.99, 0.0), (0.0, 0.0, 0.0))
    assert not within((0.0, lin * 1.01, 0.0), (0.0, 0.0, 0.0))
    assert within((0.3 * (1 - share * 0.99), 0.0, 0.0), (0.3, 0.0, 0.0))
    assert not within((0.0, 0.0, TOLERANCE["turn"] * 1.01), (0.0, 0.0, 0.0))


def test_standing_through_a_stand_command_is_reached_at_once() -> None:
    pos, heading, ex = path(0.2, 1.0)
    ex = [e for e in ex if e > 1.0]  # no step while it stands
    r = command_response([(0.0, 0.0, 0.0, 0.0), (1.0, 0.2, 0.0, 0.0)], ex, pos, heading, DT)
    assert r[0].steps == 0 and r[1].steps >= 2
    # one that drifts off while standing has not
    drift = pos + np.c_[0.1 * np.arange(len(pos)) * DT, np.zeros(len(pos))]
    r = command_response([(0.0, 0.0, 0.0, 0.0), (1.0, 0.2, 0.0, 0.0)], ex, drift, heading, DT)
    assert r[0].steps == -1
