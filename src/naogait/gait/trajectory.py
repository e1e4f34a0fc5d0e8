"""Sample a walk: pelvis and feet poses over time, support phases, stages, footprints.

The laws (docs/gait.md) are evaluated in closed form with their first and second time
derivatives, at any times (:func:`evaluate`) or on a uniform grid (:func:`generate`, default
100 Hz as NAOqi's 10 ms cycle), for a footstep plan or a gait's straight plan. Vectorised over
samples; the only loops run over the steps.

* Pelvis (the thesis's point O_P and frame P): horizontally through the midpoint of the stance
  feet at every support exchange (:mod:`naogait.gait.knots`, (6.1) for straight walks), offset
  by (x_pini, y_pini + sway) in its heading frame; heading the mean of the stance feet's
  headings, held in double support and moved by a cycloid during each swing; height
  z_pini + dz_p bump above the floor; upright, with the oscillation angles per step.
* Swing foot: ankle from footprint to footprint by a cycloid, lifted along the floor normal
  by the lift bump and moved outward by the dy_f bump; heading by a cycloid; the oscillation
  angles per swing. Feet stand flat on the floor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.errors import ParameterError, ProblemSizeError
from naogait.gait import knots, profiles
from naogait.gait.floor import Floor
from naogait.gait.params import GaitParams
from naogait.gait.plan import SIDES, FootstepPlan, plan_from_params
from naogait.gait.schedule import Footprint, Schedule, build_schedule
from naogait.model import constants as c
from naogait.model.mdh import P_BELOW_TORSO
from naogait.spatial import rot_z, rotation, transform

PHASES = ("double", "left", "right")  # support phase labels (index = code)
STAGE_LABELS = ("before", "start", "cruise", "stop", "after")
DEFAULT_RATE = 100.0  # [Hz]
#: Sampling bounds: a rate and a sample count beyond them are refused up front.
MAX_RATE = 1000.0  # [Hz]
MAX_SAMPLES = 200_000


@dataclass(frozen=True)
class Track:
    """A point and frame over time: position [m] (N, 3) in the world with its first and second
    time derivatives; orientation ``base @ Rz(yaw) @ Rx(lambda) Ry(mu) Rz(nu)`` with the
    heading ``yaw`` [rad] (N,) about the base's z axis and the oscillation angles
    ``ang`` = (lambda, mu, nu) [rad] (N, 3), each with its derivatives; ``base`` (3, 3) is
    the floor frame for the feet and the identity for the pelvis."""

    pos: np.ndarray
    vel: np.ndarray
    acc: np.ndarray
    ang: np.ndarray
    ang_vel: np.ndarray
    ang_acc: np.ndarray
    yaw: np.ndarray
    yaw_vel: np.ndarray
    yaw_acc: np.ndarray
    base: np.ndarray

    @property
    def R(self) -> np.ndarray:
        """Orientations (N, 3, 3)."""
        return self.base @ rot_z(self.yaw) @ rotation(self.ang)


@dataclass(frozen=True)
class GaitTrajectory:
    """A sampled walk in the world frame (origin on the floor under the initial midpoint of
    the soles, x forward, y left, z up).

    Attributes:
        plan: the footstep plan; params: its body parameters (a gait's parameters).
        schedule: step times and footprints.
        t: sample times [s], shape (N,).
        pelvis: the thesis's pelvis point O_P and frame P.
        lfoot, rfoot: ankle points (thesis O_12) and foot frames.
        phase: support phase per sample, index into :data:`PHASES`, shape (N,).
        stage: stage per sample, index into :data:`STAGE_LABELS`, shape (N,).
    """

    plan: FootstepPlan
    schedule: Schedule
    t: np.ndarray
    pelvis: Track
    lfoot: Track
    rfoot: Track
    phase: np.ndarray
    stage: np.ndarray

    @property
    def params(self) -> GaitParams:
        return self.plan.body

    @property
    def floor(self) -> Floor:
        return self.plan.floor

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

    def foot(self, side: str) -> Track:
        """The ankle track of one foot."""
        return self.lfoot if side == "left" else self.rfoot

    def T_world_ankle(self, side: str) -> np.ndarray:
        """Ankle frame of one foot in the world, (N, 4, 4)."""
        return poses(self.foot(side))

    def T_world_sole(self, side: str) -> np.ndarray:
        """NAOqi l_sole / r_sole frame in the world, (N, 4, 4)."""
        T = poses(self.foot(side))
        T[:, :3, 3] -= T[:, :3, 2] * c.FOOT_HEIGHT
        return T

    @property
    def footprints(self) -> tuple[Footprint, ...]:
        return self.schedule.footprints

    def support_labels(self) -> list[str]:
        """Phase label per sample ("double", "left", "right")."""
        return [PHASES[i] for i in self.phase]


def poses(track: Track) -> np.ndarray:
    """Homogeneous transforms of a track, (N, 4, 4)."""
    return transform(track.R, track.pos)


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


def _sway(s: Schedule, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """Cycloidal transitions between the sway knots."""
    i = np.clip(np.searchsorted(s.sway_t, t, side="right") - 1, 0, len(s.sway_t) - 2)
    t0, t1 = s.sway_t[i], s.sway_t[i + 1]
    y0, y1 = s.sway_y[i], s.sway_y[i + 1]
    dt = t1 - t0
    cv, c1, c2 = profiles.cycloid((t - t0) / dt)
    return y0 + (y1 - y0) * cv, (y1 - y0) * c1 / dt, (y1 - y0) * c2 / dt**2


def _heading(s: Schedule, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """Pelvis heading [rad] with derivatives: the mean of the stance feet's headings, held in
    double support (the one HipYawPitch motor turns both feet symmetrically about the pelvis,
    so two planted feet fix it) and moved by a cycloid during each swing."""
    mean = s.stances[:, :, 2].mean(axis=1)  # (ns + 1,)
    k = np.clip(np.searchsorted(s.t_lift, t, side="right") - 1, 0, len(s.t_lift) - 1)
    before = t < s.t_lift[0]
    dt = s.t_end[k] - s.t_lift[k]
    cv, c1, c2 = profiles.cycloid((t - s.t_lift[k]) / dt)
    d = np.where(before, 0.0, mean[k + 1] - mean[k])
    base = np.where(before, mean[0], mean[k])
    return base + d * cv, d * c1 / dt, d * c2 / dt**2


def _planar_rotated(
    psi: tuple[np.ndarray, ...], o: tuple[np.ndarray, ...]
) -> tuple[np.ndarray, ...]:
    """R(psi) o (2-D) and its first two time derivatives, for psi and o given with theirs."""
    p0, p1, p2 = psi
    cs, sn = np.cos(p0), np.sin(p0)

    def R(x: np.ndarray) -> np.ndarray:  # R(psi) x
        return np.stack([cs * x[:, 0] - sn * x[:, 1], sn * x[:, 0] + cs * x[:, 1]], axis=1)

    def dR(x: np.ndarray) -> np.ndarray:  # dR/dpsi x = R(psi + 90 deg) x
        return np.stack([-sn * x[:, 0] - cs * x[:, 1], cs * x[:, 0] - sn * x[:, 1]], axis=1)

    o0, o1, o2 = o
    w1, w2 = p1[:, None], p2[:, None]
    return (
        R(o0),
        R(o1) + w1 * dR(o0),
        R(o2) + 2.0 * w1 * dR(o1) + w2 * dR(o0) - w1**2 * R(o0),
    )


def _world_heading(floor: Floor, psi: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
    """World heading of the floor-frame heading psi (with derivatives): equal on a flat
    floor; on a slope the heading of the floor direction projected on the horizontal."""
    if floor.flat:
        return psi
    Rf = floor.R_world_floor

    def f(a: np.ndarray) -> np.ndarray:
        d = Rf[:2, :2] @ np.stack([np.cos(a), np.sin(a)])
        return np.unwrap(np.arctan2(d[1], d[0])) if a.ndim else np.arctan2(d[1], d[0])

    eps = 1e-5
    p0, p1, p2 = psi
    f0, fp, fm = f(p0), f(p0 + eps), f(p0 - eps)
    d1 = (fp - fm) / (2 * eps)
    d2 = (fp - 2 * f0 + fm) / eps**2
    return f0, d1 * p1, d2 * p1**2 + d1 * p2


def evaluate(plan: FootstepPlan | GaitParams, t: np.ndarray) -> GaitTrajectory:
    """The walk's poses and derivatives at times ``t`` [s] (any order, within the walk)."""
    if isinstance(plan, GaitParams):
        plan = plan_from_params(plan)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or not np.all(np.isfinite(t)):
        raise ParameterError("t", "array", "sample times must be a finite 1-D array")
    p = plan.body
    floor = plan.floor
    Rf = floor.R_world_floor
    n_up = floor.normal
    s = build_schedule(plan)
    ns = plan.ns
    stage_idx = s.stage_index()
    support_sign = np.array([1.0 if sw == "right" else -1.0 for sw in s.swing])  # +1 left support
    n = len(t)

    # ---- pelvis ---------------------------------------------------------------------------
    t_knot = np.r_[s.t_start[0], s.t_end]
    mid = s.stances[:, :, :2].mean(axis=1)  # (ns + 1, 2)
    m = knots.evaluate(knots.knot_path(t_knot, mid), t)
    psi = _heading(s, t)
    sway = _sway(s, t)
    zero = np.zeros(n)
    offset = (
        np.stack([np.full(n, p.x_pini), p.y_pini + sway[0]], axis=1),
        np.stack([zero, sway[1]], axis=1),
        np.stack([zero, sway[2]], axis=1),
    )
    o = _planar_rotated(psi, offset)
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
    horizontal = [mk + ok for mk, ok in zip(m, o, strict=True)]
    pos = [np.c_[hk, zero] @ Rf.T for hk in horizontal]  # on the floor plane, in the world
    pos[0][:, 2] += p.z_pini + b0[:, 0]
    pos[1][:, 2] += b1[:, 0]
    pos[2][:, 2] += b2[:, 0]
    yaw_w = _world_heading(floor, psi)
    pelvis = Track(
        pos[0],
        pos[1],
        pos[2],
        np.array([p.lambda_pini, p.mu_pini, p.nu_pini]) + b0[:, 1:],
        b1[:, 1:],
        b2[:, 1:],
        yaw_w[0],
        yaw_w[1],
        yaw_w[2],
        np.eye(3),
    )

    # ---- feet -----------------------------------------------------------------------------
    feet = {}
    lift = np.asarray(s.lift)
    for side, out_sign in (("left", 1.0), ("right", -1.0)):
        mine = np.array([sw == side for sw in s.swing])
        steps = np.flatnonzero(mine)
        amp = np.zeros((ns, 5))
        for k in steps:
            i = stage_idx[k]
            amp[k] = (
                p.dy_f.values()[i],
                lift[k],
                out_sign * p.dlambda_f.values()[i],
                p.dmu_f.values()[i],
                out_sign * p.dnu_f.values()[i],
            )
        f0, f1, f2 = _step_bumps(t, s.t_lift, s.t_end, amp)
        feet[side] = _foot_track(t, s, mine, plan.initial(side), Rf, n_up, out_sign, f0, f1, f2)  # type: ignore[arg-type]

    # ---- labels ---------------------------------------------------------------------------
    step = np.clip(np.searchsorted(s.t_start, t, side="right") - 1, 0, ns - 1)
    stage = np.where(t < s.t_start[0], 0, np.where(t >= s.t_end[-1], 4, 1 + stage_idx[step]))
    support_code = np.array([PHASES.index("right" if sw == "left" else "left") for sw in s.swing])
    ss = (t >= s.t_lift[step]) & (t < s.t_end[step])
    phase = np.where(ss, support_code[step], 0).astype(np.int8)
    return GaitTrajectory(
        plan, s, t, pelvis, feet["left"], feet["right"], phase, stage.astype(np.int8)
    )


def _foot_track(
    t: np.ndarray,
    s: Schedule,
    mine: np.ndarray,
    initial: tuple[float, float, float],
    Rf: np.ndarray,
    n_up: np.ndarray,
    out_sign: float,
    f0: np.ndarray,
    f1: np.ndarray,
    f2: np.ndarray,
) -> Track:
    """One foot: on its footprint, or from one to the next during its swings."""
    n = len(t)
    lift_t, end = s.t_lift[mine], s.t_end[mine]
    src, dst = s.foot_from[mine], s.foot_to[mine]
    if len(lift_t):
        k = np.searchsorted(lift_t, t, side="right") - 1
        kc = np.clip(k, 0, len(lift_t) - 1)
        swinging = (k >= 0) & (t < end[kc])
        dt = end[kc] - lift_t[kc]
        cv, c1, c2 = profiles.cycloid(np.where(swinging, (t - lift_t[kc]) / dt, 0.0))
        a = np.where(swinging[:, None], src[kc], np.where((k >= 0)[:, None], dst[kc], initial))
        d = (dst[kc] - src[kc]) * swinging[:, None]
        pose = a + d * cv[:, None]
        dpose = d * (c1 / dt)[:, None]
        ddpose = d * (c2 / dt**2)[:, None]
    else:
        pose = np.tile(np.asarray(initial, dtype=float), (n, 1))
        dpose = ddpose = np.zeros((n, 3))
    yaw = (pose[:, 2], dpose[:, 2], ddpose[:, 2])
    # outward excursion dy_f in the foot's heading frame, then into the world
    zero = np.zeros(n)
    lateral = _planar_rotated(
        yaw,
        (
            np.stack([zero, out_sign * f0[:, 0]], 1),
            np.stack([zero, out_sign * f1[:, 0]], 1),
            np.stack([zero, out_sign * f2[:, 0]], 1),
        ),
    )
    xyz = [np.c_[pose[:, :2] + lateral[0], zero], np.c_[dpose[:, :2] + lateral[1], zero]]
    xyz.append(np.c_[ddpose[:, :2] + lateral[2], zero])
    world = [x @ Rf.T for x in xyz]
    world[0] = world[0] + n_up * c.FOOT_HEIGHT  # the ankle above the sole, along the normal
    for w, f in zip(world, (f0, f1, f2), strict=True):
        w += n_up * f[:, 1:2]  # the lift, along the floor normal
    return Track(world[0], world[1], world[2], f0[:, 2:], f1[:, 2:], f2[:, 2:], *yaw, Rf)


def sample_times(duration: float, rate: float = DEFAULT_RATE) -> np.ndarray:
    """Uniform sample times from 0 to ``duration`` (included) [s] at ``rate`` [Hz]."""
    if not (rate > 0.0 and np.isfinite(rate)):
        raise ParameterError("rate", rate, "must be a sampling rate > 0 Hz")
    if rate > MAX_RATE:
        raise ProblemSizeError("rate", rate, MAX_RATE, f"must be at most {MAX_RATE:g} Hz")
    if duration * rate > MAX_SAMPLES:
        raise ProblemSizeError(
            "rate",
            rate,
            MAX_SAMPLES,
            f"a {duration:.6g} s walk at {rate:g} Hz would have {duration * rate:.0f} samples; "
            f"naogait samples at most {MAX_SAMPLES}",
        )
    count = int(np.floor(duration * rate + 1e-9)) + 1
    t = np.arange(count) / rate
    return t if np.isclose(t[-1], duration) else np.append(t, duration)


def generate(plan: FootstepPlan | GaitParams, rate: float = DEFAULT_RATE) -> GaitTrajectory:
    """Sample a walk at ``rate`` [Hz] (default 100 Hz, NAOqi's 10 ms motion cycle)."""
    if isinstance(plan, GaitParams):
        plan = plan_from_params(plan)
    return evaluate(plan, sample_times(plan.duration, rate))


__all__ = ["DEFAULT_RATE", "PHASES", "SIDES", "GaitTrajectory", "Track", "evaluate", "generate"]
