"""Identify a cycloidal gait from recorded joint angles (thesis section 6.1.1).

1. Observation (:mod:`naogait.gait.observe`): world poses of the pelvis and feet from the
   joint angles, and the swing phases, which give ns, the first swing foot, lift-off and
   landing times.
2. Fit: initial parameter values from the segmented poses, then nonlinear least squares
   (SciPy ``least_squares``) of the gait laws against all 18 pose coordinates over time.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from scipy.optimize import least_squares

from naogait.errors import NaogaitError, ParameterError
from naogait.gait.observe import (
    LIFT_THRESHOLD,
    ObservedPoses,
    find_swings,
    poses_from_joints,
)
from naogait.gait.params import STAGED_FIELDS, GaitParams, Staged, sway_from_extremes
from naogait.gait.schedule import build_schedule
from naogait.gait.trajectory import evaluate
from naogait.model import constants as c


@dataclass(frozen=True)
class Identification:
    """Result: the fitted gait and the fit residual (RMS over samples)."""

    params: GaitParams
    rms_position: float  # [m]
    rms_angle: float  # [rad]
    swings: tuple[tuple[str, float, float], ...]  # (side, lift-off [s], landing [s])


def initial_guess(obs: ObservedPoses, threshold: float = LIFT_THRESHOLD) -> GaitParams:
    """Parameter values read off the segmented poses (the starting point of the fit)."""
    sw = find_swings(obs, threshold)
    if len(sw) < 2:
        raise ParameterError(
            "steps", len(sw), "found in the recording; identifying a walk needs at least 2"
        )
    ns = len(sw)
    lift = np.array([s[1] for s in sw])
    land = np.array([s[2] for s in sw])
    Td = float(np.median(lift[1:] - land[:-1])) if ns > 1 else 0.0
    Td = max(Td, 0.0)
    T_before = max(float(lift[0] - Td), 0.0)
    steps = np.diff(np.r_[T_before, land])
    T2 = float(np.median(steps[1:-1])) if ns > 2 else float(steps[0])
    duration = float(obs.t[-1])
    end_land = land[-1]
    dx_p = float(obs.pelvis_pos[-1, 0] - obs.pelvis_pos[0, 0]) / (ns - 1)
    p0 = obs.pelvis_pos[0]
    lift_amp = [
        float(
            (obs.lfoot_pos if s == "left" else obs.rfoot_pos)[(obs.t >= a) & (obs.t <= b), 2].max()
            - c.FOOT_HEIGHT
        )
        for s, a, b in sw
    ]
    stage = [0] + [1] * (ns - 2) + [2]
    dz_f = [
        np.median([lift_amp[k] for k in range(ns) if stage[k] == i] or [lift_amp[0]])
        for i in range(3)
    ]
    sway = [
        abs(float(np.interp(0.5 * (a + b), obs.t, obs.pelvis_pos[:, 1] - p0[1]))) for _, a, b in sw
    ]
    dy_p = sway_from_extremes(sway[0], float(np.median(sway[1:-1])) if ns > 2 else 0.0, sway[-1])
    T1, T3 = float(steps[0]), float(steps[-1])
    if ns == 2:
        T2 = max(T1, T3)
    T1, T3 = min(T1, 4 / 3 * T2), min(T3, 4 / 3 * T2)
    Td = max(min(Td, min(T1, T2, T3) - 0.051), 0.0)
    base = GaitParams(
        ns=ns,
        T1=T1,
        T2=T2,
        T3=T3,
        Td=Td,
        T_before=T_before,
        T_after=max(duration - end_land, 0.0),
        first_swing=sw[0][0],  # type: ignore[arg-type]
        x_pini=float(p0[0]),
        y_pini=float(p0[1]),
        z_pini=float(p0[2]),
        lambda_pini=float(obs.pelvis_ang[0, 0]),
        mu_pini=float(obs.pelvis_ang[0, 1]),
        nu_pini=float(obs.pelvis_ang[0, 2]),
        dx_p=max(dx_p, 0.0),
        dy_p=dy_p,
        y_fini=float(abs(obs.lfoot_pos[0, 1] - obs.rfoot_pos[0, 1]) / 2),
        dz_f=Staged(*(max(float(v), 1e-4) for v in dz_f)),
    )
    return base.replace(**_amplitudes(obs, base))


def _amplitudes(obs: ObservedPoses, p: GaitParams) -> dict[str, Staged]:
    """Oscillation amplitudes read at mid-step (pelvis) and mid-swing (feet)."""
    s = build_schedule(p)
    sign = np.array([1.0 if sw == "right" else -1.0 for sw in s.swing])  # +1: left support
    stage = s.stage_index()
    mid_step = 0.5 * (s.t_start + s.t_end)
    mid_swing = 0.5 * (s.t_lift + s.t_end)

    def at(x: np.ndarray, tm: np.ndarray) -> np.ndarray:
        return np.array([np.interp(tm, obs.t, x[:, j]) for j in range(x.shape[1])]).T

    pel = at(np.c_[obs.pelvis_pos[:, 2:], obs.pelvis_ang], mid_step)
    pel -= np.r_[obs.pelvis_pos[0, 2], obs.pelvis_ang[0]]
    pel[:, 1] *= sign
    pel[:, 3] *= sign
    foot = np.empty((p.ns, 5))
    for k, side in enumerate(s.swing):
        out = 1.0 if side == "left" else -1.0
        pos, ang = (
            (obs.lfoot_pos, obs.lfoot_ang) if side == "left" else (obs.rfoot_pos, obs.rfoot_ang)
        )
        v = at(np.c_[pos[:, 1:], ang], mid_swing[k : k + 1])[0]
        foot[k] = (
            out * (v[0] - out * p.y_fini),
            v[1] - c.FOOT_HEIGHT,
            out * v[2],
            v[3],
            out * v[4],
        )

    def staged(values: np.ndarray, lo: float = -np.inf) -> Staged:
        per = [
            float(np.median(values[stage == i])) if np.any(stage == i) else 0.0 for i in range(3)
        ]
        return Staged(*(max(v, lo) for v in per))

    return {
        "dz_p": staged(pel[:, 0]),
        "dlambda_p": staged(pel[:, 1]),
        "dmu_p": staged(pel[:, 2]),
        "dnu_p": staged(pel[:, 3]),
        "dy_f": staged(foot[:, 0], 0.0),
        "dz_f": staged(foot[:, 1], 1e-4),
        "dlambda_f": staged(foot[:, 2]),
        "dmu_f": staged(foot[:, 3]),
        "dnu_f": staged(foot[:, 4]),
    }


#: Lower bounds of the fit (the validation's ranges).
_LOWER = {
    "T1": 1e-3,
    "T2": 1e-3,
    "T3": 1e-3,
    "Td": 0.0,
    "T_before": 0.0,
    "T_after": 0.0,
    "z_pini": 1e-3,
    "dx_p": 0.0,
    "y_fini": 0.045,
    "dy_p": 0.0,
    "dy_f": 0.0,
    "dz_f": 1e-6,
}

_SCALARS = (
    "T1",
    "T2",
    "T3",
    "Td",
    "T_before",
    "T_after",
    "x_pini",
    "y_pini",
    "z_pini",
    "lambda_pini",
    "mu_pini",
    "nu_pini",
    "dx_p",
    "y_fini",
)


def _layout(p: GaitParams) -> list[tuple[str, int | None]]:
    """Free parameters: scalars, then the staged values of the stages the walk has.

    A two-step walk has no cruise: its T2 does not enter the laws (docs/gait.md), so it is
    not identified and keeps its initial value."""
    stages = [0, 2] if p.ns == 2 else [0, 1, 2]
    scalars = [n for n in _SCALARS if not (n == "T2" and p.ns == 2)]
    return [(n, None) for n in scalars] + [(n, i) for n in STAGED_FIELDS for i in stages]


def _pack(p: GaitParams, layout: list[tuple[str, int | None]]) -> np.ndarray:
    return np.array([getattr(p, n) if i is None else getattr(p, n).values()[i] for n, i in layout])


def _unpack(
    x: np.ndarray, base: GaitParams, layout: list[tuple[str, int | None]], duration: float
) -> GaitParams:
    data = {f.name: getattr(base, f.name) for f in fields(base)}
    staged = {n: list(getattr(base, n).values()) for n in STAGED_FIELDS}
    for v, (n, i) in zip(x, layout, strict=True):
        if i is None:
            data[n] = float(v)
        else:
            staged[n][i] = float(v)
    for n, vals in staged.items():
        if base.ns == 2:
            vals[1] = vals[0]
        data[n] = Staged(*vals)
    walking = data["T_before"] + data["T1"] + (base.ns - 2) * data["T2"] + data["T3"]
    data["T_after"] = max(duration - walking, 0.0)
    return GaitParams(**data)


def identify_poses(
    obs: ObservedPoses, threshold: float = LIFT_THRESHOLD, free_foot_yaw: bool = False
) -> Identification:
    """Fit the gait laws to observed poses (see the module docstring)."""
    guess = initial_guess(obs, threshold).replace(free_foot_yaw=free_foot_yaw)
    layout = _layout(guess)
    duration = float(obs.t[-1])
    target = obs.stacked()
    scale = np.r_[
        np.ones(3), np.full(3, 0.05), np.ones(3), np.full(3, 0.05), np.ones(3), np.full(3, 0.05)
    ]  # 1 rad weighs like 50 mm
    bad = np.full(target.size, 1.0)

    def residual(x: np.ndarray) -> np.ndarray:
        try:
            tr = evaluate(_unpack(x, guess, layout, duration), obs.t)
        except NaogaitError:
            return bad
        model = np.hstack(
            [tr.pelvis.pos, tr.pelvis.ang, tr.lfoot.pos, tr.lfoot.ang, tr.rfoot.pos, tr.rfoot.ang]
        )
        return ((model - target) * scale).ravel()

    x0 = _pack(guess, layout)
    lower = np.array([_LOWER.get(n, -np.inf) for n, _ in layout])
    x0 = np.maximum(x0, lower + 1e-9)
    fit = least_squares(
        residual,
        x0,
        bounds=(lower, np.inf),
        method="trf",
        x_scale="jac",
        xtol=1e-12,
        ftol=1e-12,
        gtol=1e-12,
        max_nfev=100 * len(x0),
    )
    params = _unpack(fit.x, guess, layout, duration)
    tr = evaluate(params, obs.t)
    pos_err = np.hstack(
        [tr.pelvis.pos - obs.pelvis_pos, tr.lfoot.pos - obs.lfoot_pos, tr.rfoot.pos - obs.rfoot_pos]
    )
    ang_err = np.hstack(
        [tr.pelvis.ang - obs.pelvis_ang, tr.lfoot.ang - obs.lfoot_ang, tr.rfoot.ang - obs.rfoot_ang]
    )
    return Identification(
        params,
        float(np.sqrt(np.mean(pos_err**2))),
        float(np.sqrt(np.mean(ang_err**2))),
        tuple(find_swings(obs, threshold)),
    )


def identify_joints(
    t: np.ndarray, q: np.ndarray, threshold: float = LIFT_THRESHOLD, free_foot_yaw: bool = False
) -> Identification:
    """Identify a gait from joint angles: times [s] (N,), NAOqi angles [rad] (N, 24)."""
    return identify_poses(poses_from_joints(t, q, threshold), threshold, free_foot_yaw)
