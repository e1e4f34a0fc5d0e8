"""The gait laws (docs/gait.md), evaluated in closed form with their first and second time
derivatives, vectorised over samples: per-step bumps, the lateral sway, the pelvis heading,
planar rotations of offsets, and the swing foot's track."""

from __future__ import annotations

import numpy as np

from naogait.gait import profiles
from naogait.gait.floor import Floor
from naogait.gait.schedule import Schedule
from naogait.gait.track import Track
from naogait.model import constants as c

Derivs = tuple[np.ndarray, np.ndarray, np.ndarray]


def step_bumps(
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


def sway(s: Schedule, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """Cycloidal transitions between the sway knots."""
    i = np.clip(np.searchsorted(s.sway_t, t, side="right") - 1, 0, len(s.sway_t) - 2)
    t0, t1 = s.sway_t[i], s.sway_t[i + 1]
    y0, y1 = s.sway_y[i], s.sway_y[i + 1]
    dt = t1 - t0
    cv, c1, c2 = profiles.cycloid((t - t0) / dt)
    return y0 + (y1 - y0) * cv, (y1 - y0) * c1 / dt, (y1 - y0) * c2 / dt**2


def heading(s: Schedule, t: np.ndarray) -> tuple[np.ndarray, ...]:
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


def planar_rotated(
    psi: tuple[np.ndarray, ...], o: tuple[np.ndarray, ...]
) -> tuple[np.ndarray, ...]:
    """R(psi) o (2-D) and its first two time derivatives, for psi and o given with theirs."""
    p0, p1, p2 = psi
    if not (p0.any() or p1.any() or p2.any()):  # a straight walk: R = I
        return o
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


def world_heading(floor: Floor, psi: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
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


def foot_track(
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
    lateral = planar_rotated(
        yaw,
        (
            np.stack([zero, out_sign * f0[:, 0]], 1),
            np.stack([zero, out_sign * f1[:, 0]], 1),
            np.stack([zero, out_sign * f2[:, 0]], 1),
        ),
    )
    xyz = [np.c_[pose[:, :2] + lateral[0], zero], np.c_[dpose[:, :2] + lateral[1], zero]]
    xyz.append(np.c_[ddpose[:, :2] + lateral[2], zero])
    flat = bool(np.array_equal(Rf, np.eye(3)))
    world = xyz if flat else [x @ Rf.T for x in xyz]
    world[0] = world[0] + n_up * c.FOOT_HEIGHT  # the ankle above the sole, along the normal
    for w, f in zip(world, (f0, f1, f2), strict=True):
        w += n_up * f[:, 1:2]  # the lift, along the floor normal
    return Track(world[0], world[1], world[2], f0[:, 2:], f1[:, 2:], f2[:, 2:], *yaw, Rf)
