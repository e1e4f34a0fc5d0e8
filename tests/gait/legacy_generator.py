"""FROZEN COPY of naogait's gait generator before footstep plans (test oracle: a straight
plan must reproduce it to 1e-12 m). Do not edit.

Sample a gait: pelvis and feet poses over time, support phases, stages, footprints.

All laws are evaluated in closed form with their first and second time derivatives, at any
times (``evaluate``) or on a uniform grid (``generate``, default 100 Hz as NAOqi's 10 ms
cycle). Vectorised over samples; the only loops run over the ns steps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.errors import ParameterError
from naogait.gait import profiles
from naogait.gait.params import STAGES, GaitParams, Stage
from naogait.model import constants as c
from naogait.model.mdh import P_BELOW_TORSO

SIDES = ("left", "right")


@dataclass(frozen=True)
class Footprint:
    """Where a foot stands: ``side``, ankle ground point (x, y) [m], from time ``t`` [s]."""

    side: str
    x: float
    y: float
    t: float


@dataclass(frozen=True)
class Schedule:
    """Timing of the ns steps (arrays of shape (ns,) unless stated).

    Attributes:
        t_start: step start times [s] (the double support of the step begins).
        t_lift: swing-foot lift-off times [s] (= t_start + Td).
        t_end: step end times [s] (the swing foot lands).
        swing: swing side per step, "left"/"right".
        stage: "start" / "cruise" / "stop" per step.
        x_from, x_to: swing-foot ankle x before and after the step [m].
        sway_t, sway_y: knots of the lateral pelvis sway (time [s], offset [m]), shape (ns + 2,).
        duration: total walk time [s].
        footprints: every foot placement, initial ones first.
    """

    t_start: np.ndarray
    t_lift: np.ndarray
    t_end: np.ndarray
    swing: tuple[str, ...]
    stage: tuple[Stage, ...]
    x_from: np.ndarray
    x_to: np.ndarray
    sway_t: np.ndarray
    sway_y: np.ndarray
    duration: float
    footprints: tuple[Footprint, ...]

    def stage_index(self) -> np.ndarray:
        """Stage of each step as an index into :data:`~naogait.gait.params.STAGES`."""
        return np.array([STAGES.index(s) for s in self.stage])


def build_schedule(p: GaitParams) -> Schedule:
    """Step times, feet and sway knots of a gait (see docs/gait.md)."""
    ns = p.ns
    durations = np.array([p.T1] + [p.T2] * (ns - 2) + [p.T3])
    t_start = p.T_before + np.concatenate([[0.0], np.cumsum(durations)[:-1]])
    t_end = t_start + durations
    other = {"left": "right", "right": "left"}
    swing = tuple(p.first_swing if k % 2 == 0 else other[p.first_swing] for k in range(ns))
    stage: tuple[Stage, ...] = tuple(
        "start" if k == 0 else "stop" if k == ns - 1 else "cruise" for k in range(ns)
    )
    # Footprints: step k (1-based) lands its foot at k S_x, the last one beside the other foot.
    x_to = p.dx_p * np.minimum(np.arange(1, ns + 1), ns - 1).astype(float)
    last = {"left": 0.0, "right": 0.0}
    x_from = np.empty(ns)
    y_side = {"left": p.y_fini, "right": -p.y_fini}
    prints = [Footprint(s, 0.0, y_side[s], 0.0) for s in SIDES]
    for k, side in enumerate(swing):
        x_from[k] = last[side]
        last[side] = float(x_to[k])
        prints.append(Footprint(side, float(x_to[k]), y_side[side], float(t_end[k])))
    # Lateral sway: toward the support foot, extreme at mid single support (docs/gait.md).
    amplitude = {"start": p.dy_p.start, "cruise": p.dy_p.cruise / 2.0, "stop": p.dy_p.stop}
    support_sign = np.array([-1.0 if s == "left" else 1.0 for s in swing])  # +1: left support
    t_lift = t_start + p.Td
    t_mid = 0.5 * (t_lift + t_end)
    sway_y = np.concatenate([[0.0], support_sign * [amplitude[s] for s in stage], [0.0]])
    duration = p.duration
    sway_t = np.concatenate([[0.0], t_mid, [duration]])
    return Schedule(
        t_start=t_start,
        t_lift=t_lift,
        t_end=t_end,
        swing=swing,
        stage=stage,
        x_from=x_from,
        x_to=x_to,
        sway_t=sway_t,
        sway_y=sway_y + p.y_pini,
        duration=duration,
        footprints=tuple(prints),
    )


PHASES = ("double", "left", "right")  # support phase labels (index = code)
STAGE_LABELS = ("before", *STAGES, "after")
DEFAULT_RATE = 100.0  # [Hz]


@dataclass(frozen=True)
class Track:
    """Position [m] and Bryant angles (lambda, mu, nu) [rad] of a point/frame, with their first
    and second time derivatives, each of shape (N, 3)."""

    pos: np.ndarray
    vel: np.ndarray
    acc: np.ndarray
    ang: np.ndarray
    ang_vel: np.ndarray
    ang_acc: np.ndarray


@dataclass(frozen=True)
class GaitTrajectory:
    """A sampled gait in the world frame (origin on the floor under the initial ankles'
    midpoint, x forward, y left, z up).

    Attributes:
        params: the gait.
        schedule: step times and footprints.
        t: sample times [s], shape (N,).
        pelvis: the thesis's pelvis point O_P and frame P.
        lfoot, rfoot: ankle points (thesis O_12) and foot frames.
        phase: support phase per sample, index into :data:`PHASES`, shape (N,).
        stage: stage per sample, index into :data:`STAGE_LABELS`, shape (N,).
    """

    params: GaitParams
    schedule: Schedule
    t: np.ndarray
    pelvis: Track
    lfoot: Track
    rfoot: Track
    phase: np.ndarray
    stage: np.ndarray

    @property
    def T_world_pelvis(self) -> np.ndarray:
        """Pelvis frame P in the world, (N, 4, 4)."""
        return poses(self.pelvis)

    @property
    def T_world_torso(self) -> np.ndarray:
        """NAOqi torso frame (35 mm above P) in the world, (N, 4, 4)."""
        T = self.T_world_pelvis
        T[:, :3, 3] += T[:, :3, 2] * P_BELOW_TORSO
        return T

    def T_world_sole(self, side: str) -> np.ndarray:
        """NAOqi l_sole / r_sole frame in the world, (N, 4, 4)."""
        T = poses(self.lfoot if side == "left" else self.rfoot)
        T[:, :3, 3] -= T[:, :3, 2] * c.FOOT_HEIGHT
        return T

    @property
    def footprints(self) -> tuple[Footprint, ...]:
        return self.schedule.footprints

    def support_labels(self) -> list[str]:
        """Phase label per sample ("double", "left", "right")."""
        return [PHASES[i] for i in self.phase]


def rotation(ang: np.ndarray) -> np.ndarray:
    """Bryant angles (lambda, mu, nu) [rad] -> R = Rx(lambda) Ry(mu) Rz(nu), (N, 3) -> (N, 3, 3)."""
    cl, sl = np.cos(ang[:, 0]), np.sin(ang[:, 0])
    cm, sm = np.cos(ang[:, 1]), np.sin(ang[:, 1])
    cn, sn = np.cos(ang[:, 2]), np.sin(ang[:, 2])
    R = np.empty((len(ang), 3, 3))
    R[:, 0, 0], R[:, 0, 1], R[:, 0, 2] = cm * cn, -cm * sn, sm
    R[:, 1, 0] = cl * sn + sl * sm * cn
    R[:, 1, 1] = cl * cn - sl * sm * sn
    R[:, 1, 2] = -sl * cm
    R[:, 2, 0] = sl * sn - cl * sm * cn
    R[:, 2, 1] = sl * cn + cl * sm * sn
    R[:, 2, 2] = cl * cm
    return R


def bryant_angles(R: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rotation` for |mu| < 90 deg, (N, 3, 3) -> (N, 3) [rad]."""
    mu = np.arcsin(np.clip(R[:, 0, 2], -1.0, 1.0))
    lam = np.arctan2(-R[:, 1, 2], R[:, 2, 2])
    nu = np.arctan2(-R[:, 0, 1], R[:, 0, 0])
    return np.stack([lam, mu, nu], axis=1)


def poses(track: Track) -> np.ndarray:
    """Homogeneous transforms of a track, (N, 4, 4)."""
    T = np.zeros((len(track.pos), 4, 4))
    T[:, :3, :3] = rotation(track.ang)
    T[:, :3, 3] = track.pos
    T[:, 3, 3] = 1.0
    return T


def _pelvis_x(p: GaitParams, s: Schedule, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """(6.1), generalised to T1, T3 != T2 (docs/gait.md); reduces to (6.1) when equal."""
    S, ns = p.dx_p, p.ns
    x, v, a = np.zeros_like(t), np.zeros_like(t), np.zeros_like(t)
    # start
    m = (t >= s.t_start[0]) & (t < s.t_end[0])
    r, T = p.T1 / p.T2, p.T1
    u = (t[m] - s.t_start[0]) / T
    h, c1 = profiles.half_cycloid_start(u), profiles.cycloid(u)
    x[m] = S / 2 * (r * h[0] + (1 - r) * c1[0])
    v[m] = S / 2 / T * (r * h[1] + (1 - r) * c1[1])
    a[m] = S / 2 / T**2 * (r * h[2] + (1 - r) * c1[2])
    # cruise
    m = (t >= s.t_end[0]) & (t < s.t_start[-1])
    x[m] = S / 2 + S * (t[m] - s.t_end[0]) / p.T2
    v[m] = S / p.T2
    # stop: time reversal of the start shape
    m = (t >= s.t_start[-1]) & (t < s.t_end[-1])
    r, T = p.T3 / p.T2, p.T3
    w = 1.0 - (t[m] - s.t_start[-1]) / T
    h, c1 = profiles.half_cycloid_start(w), profiles.cycloid(w)
    x[m] = (ns - 1) * S - S / 2 * (r * h[0] + (1 - r) * c1[0])
    v[m] = S / 2 / T * (r * h[1] + (1 - r) * c1[1])
    a[m] = -S / 2 / T**2 * (r * h[2] + (1 - r) * c1[2])
    x[t >= s.t_end[-1]] = (ns - 1) * S
    return x + p.x_pini, v, a


def _sway(s: Schedule, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """Cycloidal transitions between the sway knots."""
    i = np.clip(np.searchsorted(s.sway_t, t, side="right") - 1, 0, len(s.sway_t) - 2)
    t0, t1 = s.sway_t[i], s.sway_t[i + 1]
    y0, y1 = s.sway_y[i], s.sway_y[i + 1]
    dt = t1 - t0
    cv, c1, c2 = profiles.cycloid((t - t0) / dt)
    return y0 + (y1 - y0) * cv, (y1 - y0) * c1 / dt, (y1 - y0) * c2 / dt**2


def _step_bumps(
    t: np.ndarray, t0: np.ndarray, t1: np.ndarray, amp: np.ndarray
) -> tuple[np.ndarray, ...]:
    """amp_k * bump over [t0_k, t1_k) for the step k containing each sample (zero outside),
    with derivatives. The intervals must be sorted and disjoint. amp has shape (ns, m);
    returns three (N, m) arrays."""
    k = np.clip(np.searchsorted(t0, t, side="right") - 1, 0, len(t0) - 1)
    inside = (t >= t0[k]) & (t < t1[k])
    dt = t1[k] - t0[k]
    b0, b1, b2 = profiles.bump(np.where(inside, (t - t0[k]) / dt, 0.0))
    a = amp[k] * inside[:, None]
    return b0[:, None] * a, (b1 / dt)[:, None] * a, (b2 / dt**2)[:, None] * a


def _swing_x(t: np.ndarray, s: Schedule, mine: np.ndarray) -> tuple[np.ndarray, ...]:
    """Ankle x of one foot: on its footprint, or a cycloid between two during its swings."""
    lift, end = s.t_lift[mine], s.t_end[mine]
    x_from, x_to = s.x_from[mine], s.x_to[mine]
    if len(lift) == 0:
        z = np.zeros_like(t)
        return z, z, z
    k = np.searchsorted(lift, t, side="right") - 1
    kc = np.clip(k, 0, len(lift) - 1)
    swinging = (k >= 0) & (t < end[kc])
    dt = end[kc] - lift[kc]
    cv, c1, c2 = profiles.cycloid(np.where(swinging, (t - lift[kc]) / dt, 0.0))
    d = (x_to[kc] - x_from[kc]) * swinging
    rest = np.where(k >= 0, x_to[kc], 0.0)
    return np.where(swinging, x_from[kc] + d * cv, rest), d * c1 / dt, d * c2 / dt**2


def evaluate(p: GaitParams, t: np.ndarray) -> GaitTrajectory:
    """The gait's poses and derivatives at times ``t`` [s] (any order, within [0, duration])."""
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or not np.all(np.isfinite(t)):
        raise ParameterError("t", "array", "sample times must be a finite 1-D array")
    s = build_schedule(p)
    ns = p.ns
    stage_idx = s.stage_index()
    support_sign = np.array([1.0 if sw == "right" else -1.0 for sw in s.swing])  # +1 left support

    # ---- pelvis ---------------------------------------------------------------------------
    x, vx, ax = _pelvis_x(p, s, t)
    y, vy, ay = _sway(s, t)
    amp = np.stack(
        [
            [p.dz_p.values()[i] for i in stage_idx],
            support_sign * [p.dlambda_p.values()[i] for i in stage_idx],
            [p.dmu_p.values()[i] for i in stage_idx],
            support_sign * [p.dnu_p.values()[i] for i in stage_idx],
        ],
        axis=1,
    )
    b0, b1, b2 = _step_bumps(t, s.t_start, s.t_end, amp)
    pelvis = Track(
        pos=np.stack([x, y, p.z_pini + b0[:, 0]], axis=1),
        vel=np.stack([vx, vy, b1[:, 0]], axis=1),
        acc=np.stack([ax, ay, b2[:, 0]], axis=1),
        ang=np.array([p.lambda_pini, p.mu_pini, p.nu_pini]) + b0[:, 1:],
        ang_vel=b1[:, 1:],
        ang_acc=b2[:, 1:],
    )

    # ---- feet -----------------------------------------------------------------------------
    feet = {}
    for side, out_sign in (("left", 1.0), ("right", -1.0)):
        mine = np.array([sw == side for sw in s.swing])
        n = len(t)
        pos, vel, acc = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3))
        pos[:, 0], vel[:, 0], acc[:, 0] = _swing_x(t, s, mine)
        steps = np.flatnonzero(mine)
        amp = np.zeros((ns, 5))
        for k in steps:
            i = stage_idx[k]
            amp[k] = (
                out_sign * p.dy_f.values()[i],
                p.dz_f.values()[i],
                out_sign * p.dlambda_f.values()[i],
                p.dmu_f.values()[i],
                out_sign * p.dnu_f.values()[i],
            )
        f0, f1, f2 = _step_bumps(t, s.t_lift, s.t_end, amp)
        pos[:, 1], vel[:, 1], acc[:, 1] = out_sign * p.y_fini + f0[:, 0], f1[:, 0], f2[:, 0]
        pos[:, 2], vel[:, 2], acc[:, 2] = c.FOOT_HEIGHT + f0[:, 1], f1[:, 1], f2[:, 1]
        feet[side] = Track(pos, vel, acc, f0[:, 2:], f1[:, 2:], f2[:, 2:])

    # ---- labels ---------------------------------------------------------------------------
    step = np.clip(np.searchsorted(s.t_start, t, side="right") - 1, 0, ns - 1)
    stage = np.where(t < s.t_start[0], 0, np.where(t >= s.t_end[-1], 4, 1 + stage_idx[step]))
    support_code = np.array([PHASES.index("right" if sw == "left" else "left") for sw in s.swing])
    ss = (t >= s.t_lift[step]) & (t < s.t_end[step])
    phase = np.where(ss, support_code[step], 0).astype(np.int8)
    return GaitTrajectory(
        p, s, t, pelvis, feet["left"], feet["right"], phase, stage.astype(np.int8)
    )


def sample_times(p: GaitParams, rate: float = DEFAULT_RATE) -> np.ndarray:
    """Uniform sample times from 0 to the walk's duration (included) [s]."""
    if not (rate > 0.0 and np.isfinite(rate)):
        raise ParameterError("rate", rate, "must be a sampling rate > 0 Hz")
    n = int(np.floor(p.duration * rate + 1e-9)) + 1
    t = np.arange(n) / rate
    return t if np.isclose(t[-1], p.duration) else np.append(t, p.duration)


def generate(p: GaitParams, rate: float = DEFAULT_RATE) -> GaitTrajectory:
    """Sample the gait at ``rate`` [Hz] (default 100 Hz, NAOqi's 10 ms motion cycle)."""
    return evaluate(p, sample_times(p, rate))
