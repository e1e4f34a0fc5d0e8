"""The identification excitation: what a joint is told to do on the stand, one joint at a
time, on the 10-ms DCM grid — a rest, a chirp (small: the servo's linear range, where kp,
damping and armature show; at most as fast as the ramps), ramps at 80 % of the joint's speed
between two angles (large:
the torque limit and the friction show), a rest. Every target lies within the joint's range
less :data:`RANGE_MARGIN` and moves at most at its maximum velocity; the other joints hold
the stand posture (the right HipYawPitch follows the left: one motor).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Final

import numpy as np

from naogait.errors import ParameterError
from naogait.model import constants as c
from naogait.model.posture import posture

TICK: Final = 0.01
#: Rest before and after each joint's excitation [s].
REST: Final = 0.5
#: The chirp: duration [s], frequencies [Hz], amplitude [rad].
CHIRP: Final = (5.0, 0.3, 6.0, 0.08)
#: The chirp fades in and out over this long [s].
FADE: Final = 0.5
#: The ramps: amplitude [rad] around the centre, share of the maximum velocity, hold [s],
#: how many.
RAMPS: Final = (0.15, 0.8, 0.6, 4)
#: Targets stay this far [rad] inside the joint's range.
RANGE_MARGIN: Final = 0.05
#: The posture the legs hang in.
STAND_POSTURE: Final = "walk_init"


def _centre(joint: str, q0: float, reach: float) -> float:
    k = c.JOINT_INDEX[joint]
    lo, hi = c.LOWER[k] + RANGE_MARGIN + reach, c.UPPER[k] - RANGE_MARGIN - reach
    if lo > hi:
        raise ParameterError("joint", joint, f"its range cannot hold a {reach:.2f}-rad excitation")
    return min(max(q0, lo), hi)


def joint_signal(joint: str, q0: float) -> np.ndarray:
    """One joint's targets [rad] on the 10-ms grid (module docstring)."""
    dur, f0, f1, amp = CHIRP
    ramp, share, hold, count = RAMPS
    centre = _centre(joint, q0, max(amp, ramp))
    rest = np.full(round(REST / TICK), centre)
    t = np.arange(round(dur / TICK)) * TICK
    phase = 2 * math.pi * (f0 * t + (f1 - f0) * t**2 / (2 * dur))
    fade = np.minimum(1.0, np.minimum(t, dur - TICK - t) / FADE)  # in and out: no jump
    speed = share * float(c.MAX_VELOCITY[c.JOINT_INDEX[joint]])
    amp = min(amp, speed / (2 * math.pi * f1))  # its fastest swing within the ramps' speed
    chirp = centre + amp * np.sin(phase) * np.maximum(fade, 0.0)
    parts = [rest, chirp, rest]
    x = centre
    for k in range(count):
        goal = centre + (ramp if k % 2 == 0 else -ramp)
        n = max(1, math.ceil(abs(goal - x) / (speed * TICK)))
        parts += [np.linspace(x, goal, n + 1)[1:], np.full(round(hold / TICK), goal)]
        x = goal
    n = max(1, math.ceil(abs(centre - x) / (speed * TICK)))
    parts += [np.linspace(x, centre, n + 1)[1:], rest]
    return np.concatenate(parts)


def excitation(
    joints: Sequence[str], q_stand: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The times (N,) [s] and the 24 joints' targets (N, 24) [rad] that excite ``joints`` one
    after another from the stand posture ``q_stand`` (default :data:`STAND_POSTURE`)."""
    q0 = posture(STAND_POSTURE).copy() if q_stand is None else np.asarray(q_stand, float).copy()
    blocks = []
    for j in joints:
        if j not in c.JOINT_INDEX or j == "RHipYawPitch":
            raise ParameterError("joint", j, "is not a motor naogait can excite")
        sig = joint_signal(j, float(q0[c.JOINT_INDEX[j]]))
        q = np.tile(q0, (len(sig), 1))
        q[:, c.JOINT_INDEX[j]] = sig
        q[:, c.JOINT_INDEX["RHipYawPitch"]] = q[:, c.JOINT_INDEX["LHipYawPitch"]]
        blocks.append(q)
    q_cmd = np.concatenate(blocks)
    return np.arange(len(q_cmd)) * TICK, q_cmd


__all__ = ["CHIRP", "RAMPS", "RANGE_MARGIN", "STAND_POSTURE", "excitation", "joint_signal"]
