# mypy: disable-error-code="untyped-decorator"
"""The robot's coupled 11-DOF leg IK (:func:`naogait.engine.legs.coupled_ik`) compiled with
Numba for many worlds at once: the simulation's IK of every world's engine poses each tick.

The same algorithm, written operation for operation as the plain-Python robot code (the same
unrolled 3x3 products in the same order, the same branches, the same finite-difference
Gauss-Newton; no ``fastmath``), so that for the same poses it gives the robot's angles to
rounding (tests/engine/test_legs_kernel.py: 1e-12 rad). NumPy's vectorised solver
(:func:`naogait.kinematics.coupled_ik.solve_coupled`), which the engine used before, costs
about 1.8 ms a tick for 16 worlds in NumPy's per-call overhead on arrays of a few poses; this
kernel a few microseconds per world (``benchmarks/bench_engine.py``). A pose a leg cannot
reach is reported per world (``ok`` False), not raised: that world keeps its last targets.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit

from naogait.engine import legs

_Q = math.pi / 4.0
_TWO_PI = 2.0 * math.pi


@njit(cache=True, nogil=True)
def _mul(A: np.ndarray, B: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]
    return out


@njit(cache=True, nogil=True)
def _apply(A: np.ndarray, v: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    out = np.empty(3)
    for i in range(3):
        out[i] = A[i, 0] * v[0] + A[i, 1] * v[1] + A[i, 2] * v[2]
    return out


@njit(cache=True, nogil=True)
def _rot(axis: int, a: float) -> np.ndarray:  # pragma: no cover - compiled
    c, s = math.cos(a), math.sin(a)
    R = np.zeros((3, 3))
    if axis == 0:
        R[0, 0], R[1, 1], R[1, 2], R[2, 1], R[2, 2] = 1.0, c, -s, s, c
    elif axis == 1:
        R[0, 0], R[0, 2], R[1, 1], R[2, 0], R[2, 2] = c, s, 1.0, -s, c
    else:
        R[0, 0], R[0, 1], R[1, 0], R[1, 1], R[2, 2] = c, -s, s, c, 1.0
    return R


@njit(cache=True, nogil=True)
def _wrap(a: float) -> float:  # pragma: no cover - compiled
    return (a + math.pi) % _TWO_PI - math.pi


@njit(cache=True, nogil=True)
def _leg_ik(R, p_ankle, sgn, geo, lo, hi):  # type: ignore[no-untyped-def] # pragma: no cover
    """:func:`naogait.engine.legs.leg_ik` (``sgn`` 1 left, -1 right; ``geo`` hip_y, hip_z,
    thigh, tibia [m]; ``lo``/``hi`` the leg's 6 ranges [rad]): (q (6), reachable)."""
    L1, L2 = geo[2], geo[3]
    R_M = _mul(_rot(0, -sgn * _Q), R)
    d_h = np.array([p_ankle[0], p_ankle[1] - sgn * geo[0], p_ankle[2] + geo[1]])
    p = np.empty(3)
    for i in range(3):  # -(R^T (p_ankle - hip))
        p[i] = -(R[0, i] * d_h[0] + R[1, i] * d_h[1] + R[2, i] * d_h[2])
    d = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
    best = np.zeros(6)
    if d - (L1 + L2) > 1e-12 or abs(L1 - L2) - d > 0.0:
        return best, False
    knee = math.acos(max(-1.0, min(1.0, (d * d - L1 * L1 - L2 * L2) / (2 * L1 * L2))))
    vx, vz = -L1 * math.sin(knee), L1 * math.cos(knee) + L2
    best_score = math.inf
    q = np.empty(6)
    for ab in range(2):
        s = 1.0 if ab == 0 else -1.0
        wz = s * math.hypot(p[1], p[2])
        roll6 = math.atan2(s * p[1], s * p[2])
        pitch5 = math.atan2(wz, p[0]) - math.atan2(vz, vx)
        R_h = _mul(_mul(R_M, _rot(0, -roll6)), _rot(1, -(pitch5 + knee)))
        for hb in range(2):
            sb = 1.0 if hb == 0 else -1.0
            b = math.atan2(R_h[2, 1], sb * math.hypot(R_h[2, 0], R_h[2, 2]))
            cc = math.atan2(-sb * R_h[2, 0], sb * R_h[2, 2])
            a = math.atan2(-sb * R_h[0, 1], sb * R_h[1, 1])
            q[0], q[1], q[2] = _wrap(-sgn * a), _wrap(b + sgn * _Q), _wrap(cc)
            q[3], q[4], q[5] = _wrap(knee), _wrap(pitch5), _wrap(roll6)
            score = 0.0
            for i in range(6):
                score += max(lo[i] - q[i], 0.0) + max(q[i] - hi[i], 0.0)
            score += 1e-9 * (2 * ab + hb)
            if score < best_score:
                best[:], best_score = q, score
    return best, True


@njit(cache=True, nogil=True)
def _legs(x, R_t, p_t, R_s, p_s, R_f0, p_f, sgn_s, geo, lo_s, hi_s, lo_f, hi_f):  # type: ignore[no-untyped-def] # pragma: no cover
    """The support and free legs' angles for x = (the free foot's Bryant change (3), the
    torso's yaw): (q_s, q_f, reachable)."""
    R_ti = _mul(_rot(2, x[3]), R_t).T.copy()
    p_ti = -_apply(R_ti, p_t)
    q_s, ok_s = _leg_ik(_mul(R_ti, R_s), _apply(R_ti, p_s) + p_ti, sgn_s, geo, lo_s, hi_s)
    a = R_f0 + x[:3]  # the free foot's Bryant angles
    R_f = _mul(_mul(_rot(0, a[0]), _rot(1, a[1])), _rot(2, a[2]))
    q_f, ok_f = _leg_ik(_mul(R_ti, R_f), _apply(R_ti, p_f) + p_ti, -sgn_s, geo, lo_f, hi_f)
    return q_s, q_f, ok_s and ok_f


@njit(cache=True, nogil=True)
def coupled_ik_many(poses, support_left, weights, geo, lo, hi, out, ok):  # type: ignore[no-untyped-def] # pragma: no cover
    """Per world w, ``poses[w]`` the torso's, the left sole's and the right sole's (x, y, z,
    yaw) [m, rad] in the world (the engine's output), ``support_left[w]``: the legs' angles
    into ``out[w]`` (left 6, right 6) [rad] and ``ok[w]`` (reachable), as
    :meth:`naogait.engine.robot.EngineRobot.ik` (``geo``: hip_y, hip_z, thigh, tibia,
    foot_height [m])."""
    winv = np.empty(4)
    J, JW, xi = np.empty(4), np.empty(4), np.empty(4)
    for w in range(len(poses)):
        left = support_left[w]
        s, side_s, side_f = (1.0, 0, 1) if left else (-1.0, 1, 0)
        tor, sup, free = poses[w, 0], poses[w, 1 + side_s], poses[w, 1 + side_f]
        grounded = math.exp(-max(free[2], 0.0) / legs.GROUNDED_HEIGHT)
        R_t, R_s, R_f = _rot(2, tor[3]), _rot(2, sup[3]), _rot(2, free[3])
        p_t = np.array([tor[0], tor[1], tor[2]])
        p_s = np.array([sup[0], sup[1], sup[2] + geo[4]])
        p_f = np.array([free[0], free[1], free[2] + geo[4]])
        a_star = np.array(  # the free foot's Bryant angles
            [
                math.atan2(-R_f[1, 2], R_f[2, 2]),
                math.asin(max(-1.0, min(1.0, R_f[0, 2]))),
                math.atan2(-R_f[0, 1], R_f[0, 0]),
            ]
        )
        scale = 1.0 + legs.GROUNDED_GAIN * grounded
        for i in range(3):
            winv[i] = 1.0 / max(weights[i] * scale, 1e-9)
        winv[3] = 1.0 / legs.W_TORSO_YAW
        args = (R_t, p_t, R_s, p_s, a_star, p_f, s, geo, lo[side_s], hi[side_s], lo[side_f],
                hi[side_f])  # fmt: skip
        x = np.zeros(4)
        reach = True
        for _ in range(legs.MAX_ITER):
            q_s, q_f, reach = _legs(x, *args)
            g = q_f[0] - q_s[0]
            if not reach or abs(g) < legs.TOL:
                break
            for i in range(4):
                xi[:] = x
                xi[i] += legs.FD_STEP
                q_s2, q_f2, r2 = _legs(xi, *args)
                J[i] = (q_f2[0] - q_s2[0] - g) / legs.FD_STEP
                reach = reach and r2
            if not reach:  # a probe out of reach: the robot's code raises there
                break
            denom = 0.0
            for i in range(4):
                JW[i] = J[i] * winv[i]
                denom += JW[i] * J[i]
            denom = 1e-300 if abs(denom) < 1e-300 else denom
            jx = 0.0
            for i in range(4):
                jx += J[i] * x[i]
            r = (jx - g) / denom
            for i in range(4):
                x[i] = JW[i] * r
        q_s, q_f, reach2 = _legs(x, *args)
        q_f[0] = q_s[0]  # equal to within TOL; make the coupling exact
        ok[w] = reach and reach2
        out[w, 6 * side_s : 6 * side_s + 6] = q_s
        out[w, 6 * side_f : 6 * side_f + 6] = q_f


class LegsKernel:
    """The compiled IK (module docstring) for one robot ``body``
    (:func:`naogait.engine.motion.body_spec`: its geometry and the legs' joint ranges)."""

    def __init__(
        self, body: dict[str, Any], weights: tuple[float, float, float] = (1.0, 1.0, 1.0)
    ) -> None:
        idx = body["legs"]
        lower, upper = np.asarray(body["lower"]), np.asarray(body["upper"])
        self.lo = np.array([lower[idx["left"]], lower[idx["right"]]])
        self.hi = np.array([upper[idx["left"]], upper[idx["right"]]])
        keys = ("hip_y", "hip_z", "thigh", "tibia", "foot_height")
        self.geo = np.array([body[k] for k in keys], dtype=float)
        self.weights = np.asarray(weights, dtype=float)

    def __call__(
        self, poses: np.ndarray, support_left: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """The legs of W worlds' engine poses ``poses`` (W, 3, 4): the torso's, the left
        and the right sole's (x, y, z, yaw) [m, rad]; ``support_left`` (W,) bool: the
        angles (W, 12) [rad] (the left leg's 6, then the right's) and (W,) bool, False where
        a leg cannot reach its pose."""
        w = len(poses)
        out, ok = np.empty((w, 12)), np.empty(w, dtype=np.bool_)
        coupled_ik_many(
            np.ascontiguousarray(poses, dtype=float), np.asarray(support_left, dtype=np.bool_),
            self.weights, self.geo, self.lo, self.hi, out, ok,
        )  # fmt: skip
        return out, ok


__all__ = ["LegsKernel", "coupled_ik_many"]
