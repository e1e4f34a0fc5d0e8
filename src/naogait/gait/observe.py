"""Observe a walk in recorded joint angles: world poses of the pelvis and feet, swing phases.

1. Forward model: each sample's joint angles give the pelvis and both soles relative to either
   sole (:func:`naogait.model.fk.leg_fk`).
2. World poses: a foot is in the air when the other sole's frame sees it above the floor (by
   more than ``lift_threshold``); the support foot stays where it is in the world, so the poses
   are chained support phase by support phase from the initial stance (world origin under the
   initial midpoint of the ankles).
3. Segmentation: the swing phases (side, lift-off, landing), refined by a fit of the lift law.

Used by the identification (:mod:`naogait.gait.identify`) and the analysis of real-robot
recordings (:mod:`naogait.export.analyze`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from naogait.model import constants as c
from naogait.model import fk
from naogait.spatial import bryant_angles

LIFT_THRESHOLD = 1e-4  # [m] above the other sole's plane: that foot is in the air
#: A detected swing whose ankle never rises this high [m] is not a step (joint tracking errors
#: and sensor noise tilt the feet by tenths of a millimetre; any real foot lift is far higher).
MIN_LIFT = 1e-3


@dataclass(frozen=True)
class ObservedPoses:
    """Pelvis and ankle poses in the world: positions [m] (N, 3), Bryant angles [rad] (N, 3)."""

    t: np.ndarray
    pelvis_pos: np.ndarray
    pelvis_ang: np.ndarray
    lfoot_pos: np.ndarray
    lfoot_ang: np.ndarray
    rfoot_pos: np.ndarray
    rfoot_ang: np.ndarray

    def stacked(self) -> np.ndarray:
        """(N, 18): pelvis, left, right; positions then angles."""
        return np.hstack(
            [
                self.pelvis_pos,
                self.pelvis_ang,
                self.lfoot_pos,
                self.lfoot_ang,
                self.rfoot_pos,
                self.rfoot_ang,
            ]
        )


def _ankle(T_sole: np.ndarray) -> np.ndarray:
    T = T_sole.copy()
    T[:, :3, 3] += T[:, :3, 2] * c.FOOT_HEIGHT
    return T


def poses_from_joints(
    t: np.ndarray, q: np.ndarray, lift_threshold: float = LIFT_THRESHOLD
) -> ObservedPoses:
    """World poses of the pelvis P and both ankles from NAOqi joint angles (N, 24) [rad]."""
    right = fk.leg_fk(q, "right")  # frames in the right sole
    left = fk.leg_fk(q, "left")
    z_left_in_right = right.T_sole_swing[:, 2, 3]
    state = np.where(
        z_left_in_right > lift_threshold,
        1,  # left in the air
        np.where(z_left_in_right < -lift_threshold, 2, 0),
    )  # right in the air
    n = len(t)
    edges = np.flatnonzero(np.diff(state)) + 1
    runs = list(zip(np.r_[0, edges], np.r_[edges, n], strict=True))
    swing_support = [{1: "right", 2: "left"}[int(state[a])] for a, _ in runs if state[a]]
    # Pieces with a fixed anchor foot; a both-feet-down run is split at its middle, where
    # both feet are at rest, between the previous and the next support foot.
    pieces: list[tuple[int, int, str]] = []
    prev = swing_support[0] if swing_support else "right"
    for a, b in runs:
        if state[a]:
            prev = {1: "right", 2: "left"}[int(state[a])]
            pieces.append((a, b, prev))
            continue
        later = [
            sup
            for (a2, _), sup in zip([r for r in runs if state[r[0]]], swing_support, strict=True)
            if a2 > a
        ]
        mid = (a + b) // 2
        pieces += [(a, mid, prev), (mid, b, later[0] if later else prev)]
    chains = {"right": right, "left": left}
    side0 = pieces[0][2]
    T_w_anchor = np.eye(4)  # world origin under the initial midpoint of the ankles
    T_w_anchor[:2, 3] = -0.5 * chains[side0].T_sole_swing[0, :2, 3]
    anchor = side0
    T_w_pelvis, T_w_l, T_w_r = (np.empty((n, 4, 4)) for _ in range(3))
    for a, b, side in pieces:
        if b <= a:
            continue
        if side != anchor:
            T_w_anchor, anchor = T_w_anchor @ chains[anchor].T_sole_swing[a], side
        chain = chains[anchor]
        T_w_pelvis[a:b] = T_w_anchor @ chain.T_sole_pelvis[a:b]
        other = T_w_anchor @ chain.T_sole_swing[a:b]
        mine = np.broadcast_to(T_w_anchor, other.shape)
        T_w_r[a:b], T_w_l[a:b] = (mine, other) if anchor == "right" else (other, mine)
    del chains, right, left  # the legs' frames: a long recording's largest arrays
    pelvis = (T_w_pelvis[:, :3, 3].copy(), bryant_angles(T_w_pelvis[:, :3, :3]))
    del T_w_pelvis
    feet = []
    for T_w in (T_w_l, T_w_r):
        T = _ankle(T_w)
        feet.append((T[:, :3, 3].copy(), bryant_angles(T[:, :3, :3])))
        del T
    del T_w_l, T_w_r
    return ObservedPoses(t, *pelvis, *feet[0], *feet[1])


def find_swings(obs: ObservedPoses, threshold: float) -> list[tuple[str, float, float]]:
    """Swing phases (side, lift-off, landing) [s]: detected where the ankle is higher than
    ``threshold``, then refined by fitting the lift law FH + A b((t - t0)/(t1 - t0)) to the
    ankle height around each detection (the threshold alone detects late and lands early).
    Detections that never rise :data:`MIN_LIFT` are dropped."""
    from naogait.gait.profiles import bump

    out = []
    for side, pos in (("left", obs.lfoot_pos), ("right", obs.rfoot_pos)):
        z = pos[:, 2] - c.FOOT_HEIGHT
        up = z > threshold
        edges = np.flatnonzero(np.diff(np.r_[0, up.astype(int), 0]))
        for a, b in zip(edges[::2], edges[1::2], strict=True):
            if z[a:b].max() < MIN_LIFT:
                continue
            t0, t1 = float(obs.t[max(a - 1, 0)]), float(obs.t[min(b, len(obs.t) - 1)])
            pad = 0.25 * (t1 - t0) + 0.02
            win = (obs.t >= t0 - pad) & (obs.t <= t1 + pad)
            tw, zw = obs.t[win], z[win]

            def r(x: np.ndarray, tw: np.ndarray = tw, zw: np.ndarray = zw) -> np.ndarray:
                return x[2] * bump((tw - x[0]) / max(x[1] - x[0], 1e-6))[0] - zw

            fit = least_squares(
                r, np.array([t0, t1, float(zw.max())]), xtol=1e-14, ftol=1e-14, gtol=1e-14
            )
            ok = fit.success and fit.x[1] > fit.x[0] and np.sqrt(np.mean(fit.fun**2)) < 1e-4
            out.append((side, float(fit.x[0]), float(fit.x[1])) if ok else (side, t0, t1))
    return sorted(out, key=lambda s: s[1])
