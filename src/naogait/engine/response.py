"""How fast the engine takes up each command of a timed list: the steps from a command's time
until the robot walks at it (issue 29: "each commanded velocity reached within 2 steps").

A stride (two steps: the sway of a left and a right step cancels) ends at each support
exchange; its velocity is the torso's displacement over it in the heading at its end, and its
turn rate the heading's change, over its duration. A command is reached at the ``n``-th
exchange after its time whose stride ending there is within :data:`TOLERANCE` of it (the
stride ending at the second exchange after the command begins at the last one before it: the
engine chose both its steps after the command; the walk's start counts as an exchange). A
command to stand that the robot stands through without a step is reached at 0. The command
compared is the one the engine walks (as clipped to its speeds and step limits). SI units: m,
s, rad.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Final

import numpy as np

#: A stride within this much of the command has reached it: linear [m/s] (the larger of an
#: absolute floor and a share of the commanded speed), turn [rad/s] (likewise).
TOLERANCE: Final = {"linear": 0.03, "linear_share": 0.2, "turn": 0.1, "turn_share": 0.2}


@dataclass(frozen=True)
class CommandResponse:
    """One command's take-up: its time ``t`` [s], the ``commanded`` (vx, vy [m/s], turn
    [rad/s]) the engine walks, the last stride's velocity before the next command
    (``reached``, same units; NaN-free: zeros if no stride ended), and ``steps``: the support
    exchanges after ``t`` until a stride is within :data:`TOLERANCE`, or -1 if none was."""

    t: float
    commanded: tuple[float, float, float]
    reached: tuple[float, float, float]
    steps: int

    def summary(self) -> dict[str, object]:
        return {
            "t_s": self.t,
            "commanded": dict(zip(("vx_m_s", "vy_m_s", "turn_rad_s"), self.commanded, strict=True)),
            "reached": dict(zip(("vx_m_s", "vy_m_s", "turn_rad_s"), self.reached, strict=True)),
            "steps_to_reach": self.steps,
        }


def stride_velocity(
    a: int, b: int, pos_xy: np.ndarray, heading: np.ndarray, dt: float
) -> tuple[float, float, float]:
    """The velocity (vx, vy [m/s] in the heading at sample ``b``, turn [rad/s]) from sample
    ``a`` to ``b`` of the torso's positions ``pos_xy`` (N, 2) [m] and ``heading`` (N,)
    [rad] sampled every ``dt`` [s]."""
    span = (b - a) * dt
    d = pos_xy[b] - pos_xy[a]
    h = float(heading[b])
    vx = (math.cos(h) * d[0] + math.sin(h) * d[1]) / span
    vy = (-math.sin(h) * d[0] + math.cos(h) * d[1]) / span
    turn = math.remainder(float(heading[b] - heading[a]), 2 * math.pi) / span
    return vx, vy, turn


def _mean_velocity(
    t: float, end: float, pos_xy: np.ndarray, heading: np.ndarray, dt: float
) -> tuple[float, float, float]:
    """The velocity from ``t`` to ``end`` [s] (or the last sample), zeros if under one tick."""
    a, b = round(t / dt), round(min(end, (len(pos_xy) - 1) * dt) / dt)
    return stride_velocity(a, b, pos_xy, heading, dt) if b > a else (0.0, 0.0, 0.0)


def within(v: Sequence[float], cmd: Sequence[float]) -> bool:
    """Is the velocity ``v`` within :data:`TOLERANCE` of the command ``cmd``?"""
    speed = math.hypot(cmd[0], cmd[1])
    lin = max(TOLERANCE["linear"], TOLERANCE["linear_share"] * speed)
    rot = max(TOLERANCE["turn"], TOLERANCE["turn_share"] * abs(cmd[2]))
    return math.hypot(v[0] - cmd[0], v[1] - cmd[1]) <= lin and abs(v[2] - cmd[2]) <= rot


def command_response(
    commands: Sequence[tuple[float, float, float, float]],
    exchanges: Sequence[float],
    pos_xy: np.ndarray,
    heading: np.ndarray,
    dt: float,
) -> tuple[CommandResponse, ...]:
    """Per command (t [s], vx, vy [m/s], turn [rad/s], as the engine walks it) its
    :class:`CommandResponse`, from the support ``exchanges`` [s] and the torso's ``pos_xy``
    (N, 2) [m] and ``heading`` (N,) [rad] sampled every ``dt`` [s] from t = 0 (a walk that fell
    ends where its samples end)."""
    n = len(pos_xy)
    ex = [0.0] + [e for e in exchanges if 0.0 < e and round(e / dt) < n]  # a stride may begin at 0
    ends = [float(c[0]) for c in commands[1:]] + [math.inf]
    out = []
    for (t, *cmd), end in zip(commands, ends, strict=True):
        idx = [k for k, e in enumerate(ex) if t < e <= end]
        steps, reached = -1, (0.0, 0.0, 0.0)
        for n_after, k in enumerate(idx, 1):
            if k < 2:
                continue
            v = stride_velocity(round(ex[k - 2] / dt), round(ex[k] / dt), pos_xy, heading, dt)
            reached = v
            if steps < 0 and within(v, cmd):
                steps = n_after
        if not idx and not any(cmd) and within(_mean_velocity(t, end, pos_xy, heading, dt), cmd):
            steps = 0  # stood still through it
        c = (float(cmd[0]), float(cmd[1]), float(cmd[2]))
        out.append(CommandResponse(float(t), c, reached, steps))
    return tuple(out)


__all__ = ["TOLERANCE", "CommandResponse", "command_response", "stride_velocity", "within"]
