"""The servos' position gains from a one-foot recording (the robot on the floor on one foot,
:mod:`naogait.sysid.one_foot`; docs/sysid.md, "The one-foot recording").

A position servo holding a load ``tau`` [N m] sags ``tau / kp`` behind its command. On one
foot the load of every leg joint is known from the posture alone: the robot is quasi-static
and the whole ground wrench is on the support sole, so naogait's Newton-Euler model rooted
at that sole (:func:`~naogait.dynamics.newton_euler.inverse_dynamics`, the thesis's masses as
corrected in docs/robot-model.md) gives each joint's torque from the measured angles — the
support leg's carries the body above it, the free leg's its own weight. Per joint, the sag
``e = q*(t - L) - q(t)`` (the command ``L`` ticks late, the encoder) over the one-foot rows
is a linear function of that torque: ``e = tau / kp + e0 + phi sign(dq*)`` (``e0`` the
encoder's and the board's constant offset, ``phi`` the friction's, ``f / kp``), solved by
least squares, ``L`` the whole number of ticks (0-5) with the smallest residual. kp's 1-sigma
is the regression's (its residuals are not white: quantisation, so it is a lower bound).

What it needs: rows on one foot — the free sole commanded :data:`FREE_HEIGHT` above the
support's and, where the recording has FSRs, the free foot reading under :data:`FREE_LOAD` of
the total — and a load that varies by at least :data:`MIN_LOAD_RANGE` per joint. What it
trusts: the mass model (a 5 % heavier real robot reads as a 5 % stiffer servo) and the sole
flat on the floor (gravity along the sole's normal).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Final

import numpy as np
from scipy.ndimage import uniform_filter1d

from naogait.dynamics.newton_euler import inverse_dynamics
from naogait.errors import RecordingError
from naogait.model import constants as c
from naogait.model import fk
from naogait.model.profile import RobotProfile
from naogait.sysid.problem import TICK, nominal
from naogait.sysid.stand import LEG_MOTORS, delayed

#: The motors a one-foot recording fits: every leg motor but the HipYawPitch (one motor
#: drives both joints, whose loads differ; the stand pins its kp to about 1 %).
LOADED_MOTORS: Final = tuple(j for j in LEG_MOTORS if j != "LHipYawPitch")
#: A row is on one foot where the free sole is commanded at least this high [m] ...
FREE_HEIGHT: Final = 0.01
#: ... and (with FSRs) the free foot carries less than this share of the load.
FREE_LOAD: Final = 0.05
#: The least range [N m] of a joint's load over the one-foot rows for its kp to be fitted.
MIN_LOAD_RANGE: Final = 0.5
#: A fit whose residual sag exceeds this [rad] (three times the encoders' noise, two counts)
#: is not a servo in its linear range — it saturated, or the robot moved — and its kp is
#: not trusted (:attr:`LoadedFit.trusted`).
RESIDUAL_MAX: Final = 0.003
#: The measured angles the loads are computed at are averaged over this many samples
#: (0.21 s: the excitation's fastest motion, 0.15 Hz, passes at 99.8 %).
SMOOTH: Final = 21
#: The latencies tried [ticks of 10 ms].
MAX_LATENCY_TICKS: Final = 5
#: A command moving slower than this [rad/s] gets no friction sign (it may be at rest).
_STILL = 1e-3


@dataclass(frozen=True)
class LoadedFit:
    """One joint's kp from a one-foot recording: ``kp`` [N m/rad] and its 1-sigma, the
    latency [ticks], the residual sag (RMS [rad]), the load's range [N m] and the rows used;
    ``torque`` [N m] and ``sag`` [rad] of those rows and the fit's ``predicted`` sag (for the
    figure)."""

    joint: str
    kp: float
    sigma: float
    latency_ticks: int
    rms: float
    load_range: float
    rows: int
    torque: np.ndarray
    sag: np.ndarray
    predicted: np.ndarray

    @property
    def trusted(self) -> bool:
        """The servo stayed linear: the residual within :data:`RESIDUAL_MAX`."""
        return self.rms <= RESIDUAL_MAX


def one_foot_rows(q_cmd: np.ndarray, fsr: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """Which foot supports (N,) (True: the left: the lower sole of the commanded posture)
    and which rows (N,) are on one foot (module docstring), of commands ``q_cmd`` (N, 24)
    [rad] and FSR readings ``fsr`` (N, 8) (left FL FR RL RR then right; any unit) or None."""
    right_in_left = fk.leg_fk(q_cmd, "left").T_sole_swing[:, 2, 3]
    support_left = right_in_left > 0.0
    rows = np.abs(right_in_left) >= FREE_HEIGHT
    if fsr is not None:
        left, right = fsr[:, :4].sum(axis=1), fsr[:, 4:].sum(axis=1)
        total = left + right
        free = np.where(support_left, right, left)
        rows &= (total > 0.0) & (free < FREE_LOAD * np.where(total > 0.0, total, 1.0))
    return support_left, rows


def load_torques(
    t: np.ndarray, q_cmd: np.ndarray, q_meas: np.ndarray, support_left: np.ndarray
) -> np.ndarray:
    """Each joint's load [N m] (N, 24) on one foot: the inverse dynamics rooted at the
    support sole (flat on the floor) at the measured angles averaged over :data:`SMOOTH`
    samples (a joint's own encoder noise would otherwise enter both its sag and, through
    the body's tilt, its load: 13 N m/rad at an ankle roll, a bias of a few per cent), with
    the commands' velocities and accelerations (the motion is quasi-static: their terms are
    about 0.1 %)."""
    qd = np.gradient(q_cmd, t, axis=0)
    qdd = np.gradient(qd, t, axis=0)
    q = uniform_filter1d(q_meas, SMOOTH, axis=0, mode="nearest")
    return np.asarray(inverse_dynamics(q, qd, qdd, support_left).tau)


def _regress(e: np.ndarray, tau: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, ...]:
    """Least squares of ``e`` on (tau, 1, sign(qd)): the coefficients, the residuals and the
    regressors."""
    friction = np.where(np.abs(qd) > _STILL, np.sign(qd), 0.0)
    A = np.c_[tau, np.ones(len(tau)), friction]
    if np.ptp(friction) == 0.0:  # one sign throughout: the offset's column already
        A = A[:, :2]
    coef, *_ = np.linalg.lstsq(A, e, rcond=None)
    return coef, e - A @ coef, A


def fit_loaded_joint(
    joint: str,
    t: np.ndarray,
    q_cmd: np.ndarray,
    q_meas: np.ndarray,
    torques: np.ndarray,
    rows: np.ndarray,
    ticks: int | None = None,
) -> LoadedFit:
    """``joint``'s kp (module docstring) from the ``rows`` of a recording (times ``t`` [s],
    commanded and measured angles (N, 24) [rad], loads ``torques`` (N, 24) [N m]), at the
    latency ``ticks`` (default: searched)."""
    k = c.JOINT_INDEX[joint]
    tau = torques[rows, k]
    span = float(np.ptp(tau)) if tau.size else 0.0
    if tau.size < 50 or span < MIN_LOAD_RANGE:
        raise RecordingError(
            "recording", f"{joint}'s load varies by {span:.2f} N m over {tau.size} one-foot "
            f"rows (needs {MIN_LOAD_RANGE} N m over 50): not a one-foot recording?",
        )  # fmt: skip
    qd = np.gradient(q_cmd[:, k], t)[rows]
    tried = []
    for L in range(MAX_LATENCY_TICKS + 1) if ticks is None else (ticks,):
        e = delayed(q_cmd[:, k], L)[rows] - q_meas[rows, k]
        coef, res, A = _regress(e, tau, qd)
        tried.append((float(res @ res), L, e, coef, res, A))
    _, L, e, coef, res, A = min(tried, key=lambda x: x[0])
    if coef[0] <= 0.0:
        raise RecordingError("recording", f"{joint} does not sag with its load (no servo fit)")
    dof = max(len(e) - len(coef), 1)
    cov = (res @ res / dof) * np.linalg.inv(A.T @ A)
    kp = 1.0 / float(coef[0])
    sigma = float(np.sqrt(cov[0, 0])) * kp**2
    rms = float(np.sqrt(np.mean(res**2)))
    return LoadedFit(joint, kp, sigma, L, rms, span, int(tau.size), tau, e, e - res)


def identify_loaded(
    t: np.ndarray,
    q_cmd: np.ndarray,
    q_meas: np.ndarray,
    fsr: np.ndarray | None = None,
    joints: Sequence[str] = LOADED_MOTORS,
) -> list[LoadedFit]:
    """The kp of each of ``joints`` from a one-foot recording (times ``t`` [s] on the 10-ms
    grid, commanded and measured angles (N, 24) [rad], FSRs (N, 8) or None): each joint's
    latency searched, then every joint fitted again at their median (one robot has one
    latency; a quasi-static motion pins it per joint only to within a tick)."""
    bad = [j for j in joints if j not in LOADED_MOTORS]
    if bad:
        raise RecordingError("recording", f"a one-foot recording fits no kp of {bad[0]}")
    support_left, rows = one_foot_rows(q_cmd, fsr)
    if not rows.any():
        raise RecordingError("recording", "no row stands on one foot (the free sole 1 cm up)")
    torques = load_torques(t, q_cmd, q_meas, support_left)
    first = [fit_loaded_joint(j, t, q_cmd, q_meas, torques, rows) for j in joints]
    ticks = round(float(np.median([f.latency_ticks for f in first])))
    return [fit_loaded_joint(j, t, q_cmd, q_meas, torques, rows, ticks) for j in joints]


def gains_profile(fits: Sequence[LoadedFit], name: str = "", source: str = "") -> RobotProfile:
    """A profile of the trusted fits' gains alone (a one-foot recording without a stand
    one): those joints' other numbers nominal, the latency the fits' median."""
    trusted = [f for f in fits if f.trusted]
    if not trusted:
        raise RecordingError("recording", "no servo stayed linear on one foot: no gain fitted")
    latency = round(float(np.median([f.latency_ticks for f in trusted]))) * TICK
    return RobotProfile(
        name,
        MappingProxyType({f.joint: replace(nominal(f.joint), kp=f.kp) for f in trusted}),
        latency,
        residual=MappingProxyType({f.joint: f.rms for f in trusted}),
        source=source,
    )


def with_gain_sigma(profile: RobotProfile, fits: Sequence[LoadedFit]) -> RobotProfile:
    """``profile`` with the trusted one-foot fits' kp sigma in its sigma table."""
    sigma = {k: dict(v) for k, v in profile.sigma.items()}
    for f in fits:
        if f.trusted and f.joint in profile.joints:
            sigma.setdefault(f.joint, {})["kp"] = f.sigma
    table = MappingProxyType({k: MappingProxyType(v) for k, v in sigma.items()})
    return replace(profile, sigma=table)


__all__ = [
    "FREE_HEIGHT",
    "FREE_LOAD",
    "LOADED_MOTORS",
    "MIN_LOAD_RANGE",
    "RESIDUAL_MAX",
    "SMOOTH",
    "LoadedFit",
    "fit_loaded_joint",
    "gains_profile",
    "identify_loaded",
    "load_torques",
    "one_foot_rows",
    "with_gain_sigma",
]
