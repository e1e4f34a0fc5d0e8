"""Closed-form inverse kinematics of one Nao leg (6 joints), vectorised over samples.

The thesis's printed inverse model (2.15)-(2.62) does not invert its forward model
(docs/inverse-kinematics.md lists why); this is a fresh derivation on NAOqi's geometry.
Left leg, torso -> ankle (H = hip centre, a_L = (0, 1, -1)/sqrt(2) = -Rx(pi/4) e_z):

    T_torso_ankle = Trans(H) Rx(pi/4) Rz(-q1) Rx(-pi/4) Rx(q2) Ry(q3) Tz(-L1) Ry(q4) Tz(-L2)
                    Ry(q5) Rx(q6)

(right leg: Rx(-pi/4) Rz(q1) Rx(pi/4), H mirrored). In the ankle frame the hip centre is
``p = Rx(-q6) Ry(-q5) (-L1 sin q4, 0, L1 cos q4 + L2)``, which gives the knee q4 from |p|, the
ankle roll q6 and pitch q5 from the direction of p, and the hip from the remaining rotation
``Rz(-+q1) Rx(q2 -+ pi/4) Ry(q3)``. Branches: knee forward/backward (sign of q4), ankle roll
principal/flipped (sign of the hip height in the rolled ankle frame), hip roll principal/flipped
(cos of the tilted roll) -- 8 in all; :func:`leg_ik` returns the physical one (knee forward,
both principal), :func:`leg_ik_branches` all of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np

from naogait.errors import UnreachableError
from naogait.model import constants as c

L1: Final = c.THIGH_LENGTH
L2: Final = c.TIBIA_LENGTH
_Q = math.pi / 4.0


@dataclass(frozen=True)
class LegIK:
    """Result of :func:`leg_ik`.

    Attributes:
        q: NAOqi angles [rad], shape (N, 6): HipYawPitch, HipRoll, HipPitch, KneePitch,
            AnklePitch, AnkleRoll of that side.
        reach: hip-to-ankle distance over the stretched leg length [-], shape (N,).
    """

    q: np.ndarray
    reach: np.ndarray


def _rx(a: np.ndarray | float) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    ca, sa = np.cos(a), np.sin(a)
    R = np.zeros((*a.shape, 3, 3))
    R[..., 0, 0] = 1.0
    R[..., 1, 1], R[..., 1, 2], R[..., 2, 1], R[..., 2, 2] = ca, -sa, sa, ca
    return R


def _ry(a: np.ndarray | float) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    ca, sa = np.cos(a), np.sin(a)
    R = np.zeros((*a.shape, 3, 3))
    R[..., 1, 1] = 1.0
    R[..., 0, 0], R[..., 0, 2], R[..., 2, 0], R[..., 2, 2] = ca, sa, -sa, ca
    return R


def _hip(side: c.Side) -> np.ndarray:
    return np.array([0.0, c.HIP_OFFSET_Y if side == "left" else -c.HIP_OFFSET_Y, -c.HIP_OFFSET_Z])


def leg_ik_branches(
    T_torso_ankle: np.ndarray,
    side: c.Side,
    t: np.ndarray | None = None,
) -> np.ndarray:
    """All 8 closed-form solutions, shape (N, 8, 6) [rad]; branch index = 4 k + 2 a + h with
    k = 1 for knee backward, a = 1 for the flipped ankle roll, h = 1 for the flipped hip.

    Raises :class:`UnreachableError` (time of the first bad sample, distance out of reach).
    """
    T = np.asarray(T_torso_ankle, dtype=float).reshape(-1, 4, 4)
    sgn = 1.0 if side == "left" else -1.0  # left: Rz(-q1), q2 - pi/4; right: Rz(q1), q2 + pi/4
    tilt = _rx(-sgn * _Q)  # Rx(-pi/4) for the left leg
    R_M = tilt @ T[:, :3, :3]  # = Rz(-+q1) Rx(q2 -+ pi/4) Ry(q3) Ry(q4) Ry(q5) Rx(q6)
    p = -np.einsum("nji,nj->ni", T[:, :3, :3], T[:, :3, 3] - _hip(side))  # hip in ankle frame
    d = np.linalg.norm(p, axis=1)
    times = np.arange(len(T)) * 1.0 if t is None else np.asarray(t, dtype=float)
    far = d - (L1 + L2)
    if np.any(far > 1e-12):
        k = int(np.argmax(far > 1e-12))
        raise UnreachableError(side, float(times[k]), float(far[k]), L1 + L2, folded=False)
    near = abs(L1 - L2) - d
    if np.any(near > 0.0):
        k = int(np.argmax(near > 0.0))
        raise UnreachableError(side, float(times[k]), float(near[k]), L1 + L2, folded=True)
    cos4 = np.clip((d**2 - L1**2 - L2**2) / (2 * L1 * L2), -1.0, 1.0)
    out = np.empty((len(T), 8, 6))
    for kb, knee in enumerate((np.arccos(cos4), -np.arccos(cos4))):
        vx, vz = -L1 * np.sin(knee), L1 * np.cos(knee) + L2
        for ab in range(2):
            s = 1.0 if ab == 0 else -1.0
            wz = s * np.hypot(p[:, 1], p[:, 2])
            roll6 = np.arctan2(s * p[:, 1], s * p[:, 2])
            pitch5 = np.arctan2(wz, p[:, 0]) - np.arctan2(vz, vx)
            R_h = R_M @ _rx(-roll6) @ _ry(-(pitch5 + knee))  # = Rz(a) Rx(b) Ry(c)
            for hb in range(2):
                sb = 1.0 if hb == 0 else -1.0
                b = np.arctan2(R_h[:, 2, 1], sb * np.hypot(R_h[:, 2, 0], R_h[:, 2, 2]))
                cc = np.arctan2(-sb * R_h[:, 2, 0], sb * R_h[:, 2, 2])
                a = np.arctan2(-sb * R_h[:, 0, 1], sb * R_h[:, 1, 1])
                q = np.stack([-sgn * a, b + sgn * _Q, cc, knee, pitch5, roll6], axis=1)
                out[:, 4 * kb + 2 * ab + hb] = _wrap(q)
    return out


def _wrap(q: np.ndarray) -> np.ndarray:
    return (q + math.pi) % (2 * math.pi) - math.pi


def limit_excess(q: np.ndarray, side: c.Side) -> np.ndarray:
    """How far each leg angle lies outside its range [rad], same shape as q (..., 6)."""
    names = c.LEG_JOINTS[side]
    lo = np.array([c.JOINTS[n].lower for n in names])
    hi = np.array([c.JOINTS[n].upper for n in names])
    return np.maximum(lo - q, 0.0) + np.maximum(q - hi, 0.0)


def leg_ik(T_torso_ankle: np.ndarray, side: c.Side, t: np.ndarray | None = None) -> LegIK:
    """The physical solution: knee forward, and among the four knee-forward branches the one
    inside the joint limits (the least outside them if none is; first branch on ties).

    Args:
        T_torso_ankle: NAOqi ankle frame (l_ankle/r_ankle body, 45.19 mm above the sole) in the
            torso frame, shape (N, 4, 4) [m].
        side: which leg.
        t: sample times [s] for error messages (default: sample index).
    """
    T = np.asarray(T_torso_ankle, dtype=float).reshape(-1, 4, 4)
    forward = leg_ik_branches(T, side, t)[:, :4]
    excess = limit_excess(forward, side).sum(axis=2)
    best = np.argmin(excess + 1e-9 * np.arange(4), axis=1)
    q = forward[np.arange(len(T)), best]
    d = np.linalg.norm(T[:, :3, 3] - _hip(side), axis=1)
    return LegIK(q, d / (L1 + L2))


def leg_fk(q: np.ndarray, side: c.Side) -> np.ndarray:
    """Forward model of one leg (the chain in the module docstring): torso -> ankle frame.

    Args:
        q: (N, 6) NAOqi angles [rad] (HipYawPitch ... AnkleRoll).
    Returns:
        (N, 4, 4).
    """
    q = np.atleast_2d(np.asarray(q, dtype=float))
    sgn = 1.0 if side == "left" else -1.0
    n = len(q)
    cz, sz = np.cos(-sgn * q[:, 0]), np.sin(-sgn * q[:, 0])
    Rz = np.zeros((n, 3, 3))
    Rz[:, 0, 0], Rz[:, 0, 1], Rz[:, 1, 0], Rz[:, 1, 1], Rz[:, 2, 2] = cz, -sz, sz, cz, 1.0
    R_h = _rx(sgn * _Q) @ Rz @ _rx(q[:, 1] - sgn * _Q) @ _ry(q[:, 2])
    R_knee = R_h @ _ry(q[:, 3])
    p = _hip(side) + R_h @ np.array([0.0, 0.0, -L1]) + R_knee @ np.array([0.0, 0.0, -L2])
    T = np.zeros((n, 4, 4))
    T[:, :3, :3] = R_knee @ _ry(q[:, 4]) @ _rx(q[:, 5])
    T[:, :3, 3] = p
    T[:, 3, 3] = 1.0
    return T
