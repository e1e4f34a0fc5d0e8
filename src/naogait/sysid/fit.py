"""Fitting one joint's servo numbers to a stand recording with MuJoCo's system-identification
toolbox (:mod:`mujoco.sysid`), and a whole robot's (:func:`identify`).

Per leg motor: the recording's rows where that joint's command moves (the excitation moves
one joint at a time, :mod:`naogait.sysid.excitation`) are one sequence; the stand model
(:mod:`naogait.sysid.stand`) replays every leg joint's recorded command from the measured
posture at rest, and ``mujoco.sysid`` fits the joint's ``kp``, passive ``damping``,
``armature``, ``frictionloss`` and ``torque_limit`` (``mujoco.sysid.Parameter`` modifiers on
the spec; its Gauss-Newton with bounds; its confidence intervals from the Jacobian at the
optimum, as 1-sigma here) to the measured encoder angle. What naogait adds: the servo law's
velocity term per candidate (``ctrl = q* + kd dq*/kp`` depends on the candidate's kp: a
custom rollout, :mod:`naogait.sysid.problem`), the latency as a whole number of 10-ms ticks
(the residual of a short refit at each delay, the smallest kept, then the full fit there),
the nominal model as the start, the segment finding, and a second pass with the other
joints' fitted numbers. The servo's ``kd`` stays the nominal group's (on a robot whose boards
run a P controller it and ``damping`` act alike; docs/sysid.md).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Any, Final

import numpy as np

from naogait.errors import RecordingError
from naogait.model import constants as c
from naogait.model.actuation import ServoParams
from naogait.model.profile import JointServo, RobotProfile
from naogait.sysid.problem import (
    MARGIN,
    NUMBERS,
    TICK,
    Problem,
    cost,
    nominal,
    parameters,
    solve,
    toolbox,
)
from naogait.sysid.stand import LEG_MOTORS, resample
from naogait.sysid.starts import SCAN_ITERS, fit_from_starts, servo_of

#: The latencies tried, in ticks.
MAX_LATENCY_TICKS: Final = 5
SCAN_FROZEN: Final = ("armature", "frictionloss")
#: The numbers held at nominal by default: the armature is the motor's rotor inertia times
#: its gear ratio squared — the motor's and gearbox's, not the robot's wear — and on a stand
#: it carries the scale a hanging foot cannot show (docs/sysid.md, "What is identified").
HELD: Final = ("armature",)
#: The second pass's iterations.
REFIT_ITERS: Final = 30


@dataclass(frozen=True)
class JointFit:
    """One joint's fit: the numbers, their 1-sigma (absent: not pinned by the data), the
    latency [ticks], the residual (RMS
    of measured minus simulated angle [rad]) and the segment's times, measured and
    simulated angles (for the figure); ``limit_reached``: False if the recording never
    saturated the servo (its torque limit then the nominal one, unpinned:
    :mod:`naogait.sysid.starts`)."""

    joint: str
    servo: JointServo
    sigma: dict[str, float]
    latency_ticks: int
    rms: float
    t: np.ndarray
    measured: np.ndarray
    simulated: np.ndarray
    limit_reached: bool = True


def segment(t: np.ndarray, q_cmd: np.ndarray, joint: str) -> slice:
    """The rows where ``joint``'s command moves, with :data:`MARGIN`."""
    x = q_cmd[:, c.JOINT_INDEX[joint]]
    moving = np.flatnonzero(np.abs(x - x[0]) > 1e-6)
    if moving.size == 0:
        raise RecordingError("recording", f"{joint}'s command never moves: nothing to fit")
    a = int(np.searchsorted(t, t[moving[0]] - MARGIN[0]))
    b = int(np.searchsorted(t, t[moving[-1]] + MARGIN[1]))
    return slice(max(a - 1, 0), min(b + 1, len(t)))


def problem(
    joint: str, t: np.ndarray, q_cmd: np.ndarray, q_meas: np.ndarray, servo: ServoParams | None
) -> Problem:
    """``joint``'s identification problem: the rows where it moves (:func:`segment`), their
    times on the exact 10-ms grid from 0 — ``t - t[0]`` carries the rounding of ``t[0]``
    (92.35 - 92.34 = 0.010000000000005), which moves samples of sysid's time series by a
    tick: the truth's own replay then misses by 1.2 mrad RMS (docs/sysid.md, "The segment's
    clock")."""
    rows = segment(t, q_cmd, joint)
    grid = np.round((t[rows] - t[rows][0]) / TICK) * TICK
    return Problem(joint, grid, q_cmd[rows], q_meas[rows], servo)


def fit_joint(
    joint: str,
    t: np.ndarray,
    q_cmd: np.ndarray,
    q_meas: np.ndarray,
    servo: ServoParams | None = None,
    iters: int = 60,
    start: JointServo | None = None,
    ticks: int | None = None,
    held: tuple[str, ...] = HELD,
    scan_limit: bool = True,
    test_limit: bool = True,
) -> JointFit:
    """Fit ``joint``'s numbers to the rows of a recording (times ``t`` [s], commanded and
    measured angles (N, 24) [rad]) where it moves, the other joints' servos ``servo``'s
    (module docstring); from ``start`` (default the nominal numbers), at the latency
    ``ticks`` (default: searched), the ``held`` numbers kept at ``start``'s (no sigma);
    ``scan_limit``: also from the best of the limit's starts, ``test_limit``: whether the
    recording shows the limit (:func:`naogait.sysid.starts.fit_from_starts`; both only while
    the limit is fitted)."""
    sysid = toolbox()

    if start is not None:  # the held numbers are the spec's (sysid applies no frozen one)
        base = servo or ServoParams()
        servo = replace(base, joints=MappingProxyType({**base.joints, joint: start}))
    prob = problem(joint, t, q_cmd, q_meas, servo)
    nom = nominal(joint)
    if ticks is None:  # a short fit of the well-identified numbers at each latency
        costs = []
        for k in range(MAX_LATENCY_TICKS + 1):
            fn = prob.residual_fn(k)
            p, _ = solve(parameters(joint, nom, start, (*SCAN_FROZEN, *held)), fn, SCAN_ITERS)
            costs.append((cost(fn, p), k))
        ticks = min(costs)[1]
    scan, test = (scan_limit, test_limit) if "torque_limit" not in held else (False, False)
    fn, best, res, shown = fit_from_starts(prob, ticks, nom, start or nom, held, iters, scan, test)
    own = held if shown else (*held, "torque_limit")
    residuals, preds, _ = fn(best.as_vector(), best, return_pred_all=True)
    _, half = sysid.calculate_intervals(residuals, res.jac)
    pred = preds[0][0] if isinstance(preds[0], list) else preds[0]
    sim_t, sim = pred.times, pred.data[:, 0]
    measured = np.interp(sim_t, prob.t, prob.q_meas[:, c.JOINT_INDEX[joint]])
    rms = float(np.sqrt(np.mean((measured - sim) ** 2)))
    # 1 sigma from sysid's 95 % half-widths; a number the data cannot pin (its interval
    # infinite, e.g. at a bound) has none
    free = [k for k in NUMBERS if k not in own]
    sigma = {k: float(h) / 1.96 for k, h in zip(free, half, strict=True) if np.isfinite(h)}
    return JointFit(joint, servo_of(best), sigma, ticks, rms, sim_t, measured, sim, shown)


def identify(
    t: np.ndarray,
    q_cmd: np.ndarray,
    q_meas: np.ndarray,
    joints: Sequence[str] = LEG_MOTORS,
    name: str = "",
    source: str = "",
    progress: Callable[[str], None] | None = None,
    held: tuple[str, ...] = HELD,
    kp: Mapping[str, float] | None = None,
) -> tuple[RobotProfile, list[JointFit]]:
    """Fit every joint of ``joints`` (:func:`fit_joint`) in two passes: each with the other
    joints nominal, then each again with the others' first-pass numbers (a held joint's servo
    shapes the excited one's motion: a hip roll swings the whole leg), the ``held`` numbers
    nominal and the joints of ``kp`` [N m/rad] (e.g. from a one-foot recording,
    :mod:`naogait.sysid.loaded`) held at that gain; the profile (latency: the median over the
    joints) and the fits."""
    gains = dict(kp or {})
    first = {}
    for j in joints:
        if progress:
            progress(f"fitting {j}")
        start, own = None, held
        if j in gains:
            start, own = replace(nominal(j), kp=gains[j]), (*held, "kp")
        first[j] = fit_joint(j, t, q_cmd, q_meas, start=start, held=own, test_limit=False)
    fits = []
    for j in joints:
        if progress:
            progress(f"refitting {j} with the others' numbers")
        others = ServoParams(
            joints=MappingProxyType({k: f.servo for k, f in first.items() if k != j})
        )
        f0 = first[j]
        own = (*held, "kp") if j in gains else held
        fits.append(
            fit_joint(
                j,
                t,
                q_cmd,
                q_meas,
                others,
                REFIT_ITERS,
                f0.servo,
                f0.latency_ticks,
                own,
                scan_limit=False,
            )
        )
    latency = float(np.median([f.latency_ticks for f in fits])) * TICK
    profile = RobotProfile(
        name,
        MappingProxyType({f.joint: f.servo for f in fits}),
        round(latency / TICK) * TICK,
        MappingProxyType({f.joint: MappingProxyType(f.sigma) for f in fits}),
        MappingProxyType({f.joint: f.rms for f in fits}),
        source,
    )
    return profile, fits


def on_ticks(rec: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A recording's times (from 0, on an exact 10-ms grid), commanded and measured angles
    (N, 24) [rad], linearly interpolated there (a recording at the DCM rate is unchanged
    within the clock's jitter); the joints not commanded hold their measured angles."""
    t, cmd = resample(rec.t, rec.command, TICK)
    _, meas = resample(rec.t, rec.q, TICK)
    for j in range(c.N_JOINTS):
        if c.JOINT_NAMES[j] not in rec.commanded:
            cmd[:, j] = meas[:, j]
    return t - t[0], cmd, meas


__all__ = [
    "HELD",
    "MAX_LATENCY_TICKS",
    "NUMBERS",
    "TICK",
    "JointFit",
    "fit_joint",
    "identify",
    "nominal",
    "on_ticks",
    "segment",
]
