"""The Nao's legs in plain Python (robot code, like :mod:`naogait.engine.core`: the Nao's
Python 2.7 and Python 3, no numpy): the leg's forward kinematics, its closed-form inverse and
the coupled 11-DOF inverse under the shared HipYawPitch, for one robot per call.

These are the same algorithms as naogait's vectorised :mod:`naogait.kinematics.leg_ik` and
:func:`naogait.kinematics.coupled_ik.solve_coupled` (the same chain, the same four knee-forward
branches chosen by their distance to the joint limits, the same minimum-norm Gauss-Newton
with finite differences, the torso's yaw relaxed near the floor), written for one sample, and
tested equal to them (tests/engine/test_legs.py: the leg IK to 1e-9 rad; the coupled IK to
9e-9 rad in 99.9 % of engine-like poses, up to 1.3e-6 rad where the HipYawPitch mismatch to
remove starts above 0.4 rad — both converge, on points of the redundant solution set the
finite differences' rounding parts). The robot's numbers come in a
``body`` dict (:func:`naogait.engine.robot.body_spec`): ``hip_y``, ``hip_z``, ``thigh``,
``tibia`` [m], ``lower``/``upper`` (the 24 joints' ranges [rad], NAOqi order) and ``legs``
(per side, the indices of HipYawPitch .. AnkleRoll among the 24). A rotation is a list of
three rows, a position a list of 3.
"""

from __future__ import division

import math

MYPY = False
if MYPY:  # for the type comments only: the robot's Python 2.7 has no typing module
    from typing import Any  # noqa: F401 (used in the type comments)

_Q = math.pi / 4.0
#: The coupled IK's constants (naogait.kinematics.coupled_ik's: the same numbers).
FD_STEP = 1e-7
W_TORSO_YAW = 20.0
GROUNDED_GAIN = 1.0e4
TOL = 1e-12
MAX_ITER = 40
GROUNDED_HEIGHT = 0.002


class Unreachable(Exception):
    """A leg cannot reach its pose (too far, or folded tighter than the knee allows)."""


def mul(A, B):
    # type: (list[list[float]], list[list[float]]) -> list[list[float]]
    """The 3x3 product A B (unrolled: 3.3x faster in CPython than the comprehension, the same
    operations in the same order, so the same bits)."""
    (a00, a01, a02), (a10, a11, a12), (a20, a21, a22) = A
    (b00, b01, b02), (b10, b11, b12), (b20, b21, b22) = B
    return [
        [a00 * b00 + a01 * b10 + a02 * b20, a00 * b01 + a01 * b11 + a02 * b21,
         a00 * b02 + a01 * b12 + a02 * b22],
        [a10 * b00 + a11 * b10 + a12 * b20, a10 * b01 + a11 * b11 + a12 * b21,
         a10 * b02 + a11 * b12 + a12 * b22],
        [a20 * b00 + a21 * b10 + a22 * b20, a20 * b01 + a21 * b11 + a22 * b21,
         a20 * b02 + a21 * b12 + a22 * b22],
    ]  # fmt: skip


def apply(A, v):
    # type: (list[list[float]], list[float]) -> list[float]
    """A v for a 3x3 A (unrolled, as :func:`mul`)."""
    (a00, a01, a02), (a10, a11, a12), (a20, a21, a22) = A
    x, y, z = v
    return [a00 * x + a01 * y + a02 * z, a10 * x + a11 * y + a12 * z, a20 * x + a21 * y + a22 * z]


def transpose(A):
    # type: (list[list[float]]) -> list[list[float]]
    return [[A[0][i], A[1][i], A[2][i]] for i in range(3)]


def rx(a):
    # type: (float) -> list[list[float]]
    c, s = math.cos(a), math.sin(a)
    return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]


def ry(a):
    # type: (float) -> list[list[float]]
    c, s = math.cos(a), math.sin(a)
    return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]


def rz(a):
    # type: (float) -> list[list[float]]
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def rotate_zyx(yaw, pitch, roll, v):
    # type: (float, float, float, list[float]) -> list[float]
    """Rz(yaw) Ry(pitch) Rx(roll) v, one axis at a time (without forming the matrices)."""
    c, s = math.cos(roll), math.sin(roll)
    x, y, z = v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]
    c, s = math.cos(pitch), math.sin(pitch)
    x, z = c * x + s * z, -s * x + c * z
    c, s = math.cos(yaw), math.sin(yaw)
    return [c * x - s * y, s * x + c * y, z]


def _wrap(a):
    # type: (float) -> float
    return (a + math.pi) % (2 * math.pi) - math.pi


def _hip(side, body):
    # type: (str, dict[str, Any]) -> list[float]
    return [0.0, body["hip_y"] if side == "left" else -body["hip_y"], -body["hip_z"]]


def leg_fk(q, side, body):
    # type: (list[float], str, dict[str, Any]) -> tuple[list[list[float]], list[float]]
    """The ankle frame (R, p) in the torso frame of a leg at angles ``q`` (6) [rad]."""
    sgn = 1.0 if side == "left" else -1.0
    R_h = mul(mul(mul(rx(sgn * _Q), rz(-sgn * q[0])), rx(q[1] - sgn * _Q)), ry(q[2]))
    R_knee = mul(R_h, ry(q[3]))
    a, b = apply(R_h, [0.0, 0.0, -body["thigh"]]), apply(R_knee, [0.0, 0.0, -body["tibia"]])
    hip = _hip(side, body)
    p = [hip[i] + a[i] + b[i] for i in range(3)]
    return mul(mul(R_knee, ry(q[4])), rx(q[5])), p


def _excess(q, side, body):
    # type: (list[float], str, dict[str, Any]) -> float
    idx = body["legs"][side]
    lo, hi = [body["lower"][k] for k in idx], [body["upper"][k] for k in idx]
    return sum(max(lo[i] - q[i], 0.0) + max(q[i] - hi[i], 0.0) for i in range(6))


def leg_ik(R, p_ankle, side, body):
    # type: (list[list[float]], list[float], str, dict[str, Any]) -> list[float]
    """The leg angles (6) [rad] that put the ankle at (R, p_ankle) in the torso frame: knee
    forward, the branch inside the joint limits (or the least outside); raises
    :class:`Unreachable`."""
    L1, L2 = body["thigh"], body["tibia"]
    sgn = 1.0 if side == "left" else -1.0
    R_M = mul(rx(-sgn * _Q), R)
    hip = _hip(side, body)
    p = [-v for v in apply(transpose(R), [p_ankle[i] - hip[i] for i in range(3)])]
    d = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
    if d - (L1 + L2) > 1e-12 or abs(L1 - L2) - d > 0.0:
        raise Unreachable("%s leg: the ankle is %.4f m from the hip" % (side, d))
    knee = math.acos(max(-1.0, min(1.0, (d * d - L1 * L1 - L2 * L2) / (2 * L1 * L2))))
    vx, vz = -L1 * math.sin(knee), L1 * math.cos(knee) + L2
    best, best_score = None, float("inf")
    for ab in range(2):
        s = 1.0 if ab == 0 else -1.0
        wz = s * math.hypot(p[1], p[2])
        roll6 = math.atan2(s * p[1], s * p[2])
        pitch5 = math.atan2(wz, p[0]) - math.atan2(vz, vx)
        R_h = mul(mul(R_M, rx(-roll6)), ry(-(pitch5 + knee)))
        for hb in range(2):
            sb = 1.0 if hb == 0 else -1.0
            b = math.atan2(R_h[2][1], sb * math.hypot(R_h[2][0], R_h[2][2]))
            cc = math.atan2(-sb * R_h[2][0], sb * R_h[2][2])
            a = math.atan2(-sb * R_h[0][1], sb * R_h[1][1])
            q = [_wrap(v) for v in (-sgn * a, b + sgn * _Q, cc, knee, pitch5, roll6)]
            score = _excess(q, side, body) + 1e-9 * (2 * ab + hb)
            if score < best_score:
                best, best_score = q, score
    return list(best)  # type: ignore[arg-type]


def bryant(R):
    # type: (list[list[float]]) -> list[float]
    """The Bryant angles (lambda, mu, nu) of R = Rx(lambda) Ry(mu) Rz(nu) [rad]."""
    mu = math.asin(max(-1.0, min(1.0, R[0][2])))
    return [math.atan2(-R[1][2], R[2][2]), mu, math.atan2(-R[0][1], R[0][0])]


def from_bryant(a):
    # type: (list[float]) -> list[list[float]]
    return mul(mul(rx(a[0]), ry(a[1])), rz(a[2]))


def coupled_ik(torso, support, free, support_side, grounded, body, weights=(1.0, 1.0, 1.0)):
    # type: (Any, Any, Any, str, float, dict[str, Any], tuple[float, float, float]) -> tuple[list[float], list[float]]
    """The legs' angles (left 6, right 6) [rad] for the poses (R, p) of the torso, the support
    ankle and the free ankle in the world: the support leg exactly, the free ankle's position
    exactly and its orientation (Bryant-angle change ``delta``, ``weights``) and the torso's
    yaw changed as little as possible so that both legs share one HipYawPitch; the free
    foot weighs up to :data:`GROUNDED_GAIN` more as ``grounded`` (0: in the air, 1: on the
    floor) grows (:func:`naogait.kinematics.coupled_ik.solve_coupled` for one sample)."""
    free_side = "right" if support_side == "left" else "left"
    a_star = bryant(free[0])
    scale = 1.0 + GROUNDED_GAIN * grounded
    winv = [1.0 / max(w * scale, 1e-9) for w in weights] + [1.0 / W_TORSO_YAW]

    frames = {}  # type: dict[float, tuple[Any, Any, list[float]]]

    def legs(x):
        # type: (list[float]) -> tuple[list[float], list[float]]
        if x[3] not in frames:  # the support leg depends on the torso's yaw only
            R_ti = transpose(mul(rz(x[3]), torso[0]))
            p_ti = [-v for v in apply(R_ti, torso[1])]
            p_s = apply(R_ti, support[1])
            at = [p_s[i] + p_ti[i] for i in range(3)]
            frames[x[3]] = (R_ti, p_ti, leg_ik(mul(R_ti, support[0]), at, support_side, body))
        R_ti, p_ti, q_s = frames[x[3]]
        R_f = from_bryant([a_star[i] + x[i] for i in range(3)])
        p_f = apply(R_ti, free[1])
        at = [p_f[i] + p_ti[i] for i in range(3)]
        return list(q_s), leg_ik(mul(R_ti, R_f), at, free_side, body)

    def mismatch(x):
        # type: (list[float]) -> float
        q_s, q_f = legs(x)
        return q_f[0] - q_s[0]

    x = [0.0, 0.0, 0.0, 0.0]
    for _ in range(MAX_ITER):
        g = mismatch(x)
        if abs(g) < TOL:
            break
        J = []
        for i in range(4):
            xi = list(x)
            xi[i] += FD_STEP
            J.append((mismatch(xi) - g) / FD_STEP)
        JW = [J[i] * winv[i] for i in range(4)]
        denom = sum(JW[i] * J[i] for i in range(4))
        denom = 1e-300 if abs(denom) < 1e-300 else denom
        r = (sum(J[i] * x[i] for i in range(4)) - g) / denom
        x = [JW[i] * r for i in range(4)]
    q_s, q_f = legs(x)
    q_f[0] = q_s[0]  # equal to within TOL; make the coupling exact
    return (q_s, q_f) if support_side == "left" else (q_f, q_s)
