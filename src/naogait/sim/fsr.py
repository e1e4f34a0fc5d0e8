"""Foot force sensors (FSRs): what the Nao's four sensors per foot read, two ways.

* :func:`rigid_plate` (naogait's FSR model): the sole is a rigid plate resting on the four
  sensors, which deflect like equal springs; the deflection is planar, so the forces are
  ``F_i = a + b x_i + c y_i`` with total force and centre of pressure equal to the foot's
  (three equations, three unknowns). A sensor cannot pull: where the plane would give a
  negative force the sensor reads zero and the others carry the load (the best non-negative
  fit over the subsets of sensors). Inside the sensors' quadrilateral the FSR ZMP is then
  the contact CoP exactly; outside it, the load is carried by the sole beyond the sensors and
  the FSR ZMP stays on the quadrilateral's edge. Readings are clipped to the 25 N range.
* :func:`naoqisim` (the thesis's FSRs): Webots for Nao, through naoqisim (thesis refs
  [40], [41]), has one 3-D force sensor per foot and infers the four values from its force
  components with coefficients calibrated on the real robot:
  ``F_z/3.4 +- 1.5 F_x +- 1.15 F_y`` (front +F_x, left +F_y), clipped to [0, 25] N and
  low-pass filtered (first order, 60 ms); the thesis's ZMPs are computed from these values
  (docs/stability.md, "Which ZMP the thesis measured").
"""

from __future__ import annotations

from itertools import combinations
from typing import Final

import numpy as np
from numba import njit

from naogait.model import constants as c

#: naoqisim's calibration: F_i = F_z / 3.4 + sx 1.5 F_x + sy 1.15 F_y, FSR order FL FR RL RR.
NAOQISIM_GAINS: Final = (1.0 / 3.4, 1.5, 1.15)
NAOQISIM_SIGNS: Final = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, 1.0], [-1.0, -1.0]])
#: naoqisim's low-pass filter time constant [s].
NAOQISIM_TIME_CONSTANT: Final = 0.060


def _subset_maps(side: c.Side) -> tuple[np.ndarray, np.ndarray]:
    """For every non-empty subset of the 4 sensors: the least-squares map from (F, F px, F py)
    to the sensor forces (15, 4, 3), zero outside the subset, and the subset sizes (15,)."""
    pos = c.fsr_positions(side)
    maps, sizes = [], []
    for k in range(4, 0, -1):
        for sub in combinations(range(4), k):
            A = np.vstack([np.ones(k), pos[list(sub), 0], pos[list(sub), 1]])  # (3, k)
            if k == 4:  # the planar (equal springs) distribution: F_i = n_i . (a, b, c)
                N = np.c_[np.ones(4), pos]  # (4, 3)
                m = N @ np.linalg.inv(A @ N)
            else:  # exact total force (heavily weighted row), least-squares moments
                W = np.diag([1e6, 1.0, 1.0])
                m = np.linalg.pinv(W @ A) @ W  # (k, 3)
            full = np.zeros((4, 3))
            full[list(sub)] = m
            maps.append(full)
            sizes.append(k)
    return np.array(maps), np.array(sizes)


_MAPS: Final = {side: _subset_maps(side) for side in ("left", "right")}
_POSITIONS: Final = {
    side: np.ascontiguousarray(c.fsr_positions(side)) for side in ("left", "right")
}


def rigid_plate(load: np.ndarray, cop: np.ndarray, side: c.Side) -> np.ndarray:
    """The four FSR forces [N] (M, 4) (FSR order) of a foot carrying normal force ``load``
    [N] (M,) with its centre of pressure ``cop`` [m] (M, 2) in its sole frame."""
    maps, sizes = _MAPS[side]
    target = np.stack([load, load * cop[:, 0], load * cop[:, 1]], axis=1)  # (M, 3)
    out = target @ maps[0].T  # the planar distribution over the four sensors
    bad = np.flatnonzero((out < -1e-9 * np.maximum(load, 1e-9)[:, None]).any(axis=1))
    if len(bad):  # a sensor would pull: the best non-negative subset
        tb, lb = target[bad], load[bad]
        n_sub = len(maps)
        forces = (tb @ maps.reshape(n_sub * 4, 3).T).reshape(len(bad), n_sub, 4)
        pos = c.fsr_positions(side)
        A = np.vstack([np.ones(4), pos[:, 0], pos[:, 1]])  # (3, 4)
        residual = np.linalg.norm(forces @ A.T - tb[:, None], axis=2)
        scale = np.maximum(lb, 1e-9)[:, None]
        feasible = (forces >= -1e-9 * scale[:, :, None]).all(axis=2)
        # the feasible subset with the smallest residual (to 1e-9 of the load: exact fits
        # tie), the larger subset on ties, then the first in order
        score = np.where(feasible, np.round(residual / scale, 9) + 1e-12 * (4 - sizes), np.inf)
        out[bad] = forces[np.arange(len(bad)), np.argmin(score, axis=1)]
    return np.where(load[:, None] > 0.0, np.maximum(out, 0.0), 0.0)


@njit(cache=True, nogil=True)  # type: ignore[untyped-decorator]
def _rigid_plate_one(
    load: float, cx: float, cy: float, maps: np.ndarray, sizes: np.ndarray, pos: np.ndarray
) -> np.ndarray:  # pragma: no cover - compiled; tested equal to rigid_plate
    out = np.zeros(4)
    if load <= 0.0:
        return out
    t0, t1, t2 = load, load * cx, load * cy
    best = np.inf
    for s in range(maps.shape[0]):
        f = maps[s, :, 0] * t0 + maps[s, :, 1] * t1 + maps[s, :, 2] * t2
        if s == 0:
            if (f >= -1e-9 * max(load, 1e-9)).all():
                return np.maximum(f, 0.0)
            continue
        if not (f >= -1e-9 * max(load, 1e-9)).all():
            continue
        r0 = f.sum() - t0
        r1 = (f * pos[:, 0]).sum() - t1
        r2 = (f * pos[:, 1]).sum() - t2
        residual = np.sqrt(r0 * r0 + r1 * r1 + r2 * r2) / max(load, 1e-9)
        score = np.round(residual, 9) + 1e-12 * (4 - sizes[s])
        if score < best:
            best = score
            out = f.copy()
    return np.maximum(out, 0.0)


def plate_maps(side: c.Side) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The subset maps, subset sizes and FSR positions of one foot's rigid-plate model (the
    arguments of the compiled single-sample model)."""
    maps, sizes = _MAPS[side]
    return maps, sizes, _POSITIONS[side]


def rigid_plate_one(load: float, cop: tuple[float, float], side: c.Side) -> np.ndarray:
    """:func:`rigid_plate` of one sample: the four FSR forces [N] (4,) of a foot carrying
    ``load`` [N] with its centre of pressure ``cop`` (x, y) [m] in its sole frame (compiled,
    for the closed loop's 10 ms ticks)."""
    maps, sizes = _MAPS[side]
    return _rigid_plate_one(
        float(load), float(cop[0]), float(cop[1]), maps, sizes, _POSITIONS[side]
    )


def low_pass(x: np.ndarray, dt: float, time_constant: float) -> np.ndarray:
    """naoqisim's first-order filter ``y_k = a x_k + (1 - a) y_{k-1}``, a = dt / (RC + dt),
    starting at the first value, along axis 0 of ``x`` (M, ...)."""
    from scipy.signal import lfilter

    a = dt / (time_constant + dt)
    flat = x.reshape(len(x), -1)
    zi = flat[:1] * (1.0 - a)  # the state that makes y_0 = x_0
    out, _ = lfilter([a], [1.0, a - 1.0], flat, axis=0, zi=zi)
    return np.asarray(out).reshape(x.shape)


def naoqisim(force: np.ndarray, dt: float) -> np.ndarray:
    """The four FSR values [N] (M, 4) naoqisim infers from a foot's ground force (M, 3) in its
    sole frame, sampled every ``dt`` [s]: calibrated mapping, [0, 25] N clip, 60 ms filter."""
    kz, kx, ky = NAOQISIM_GAINS
    raw = (
        kz * force[:, 2:3]
        + kx * force[:, 0:1] * NAOQISIM_SIGNS[None, :, 0]
        + ky * force[:, 1:2] * NAOQISIM_SIGNS[None, :, 1]
    )
    return low_pass(np.clip(raw, 0.0, c.FSR_MAX_FORCE), dt, NAOQISIM_TIME_CONSTANT)
