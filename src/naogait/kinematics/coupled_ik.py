"""The 11-DOF leg inverse kinematics of the Nao: one HipYawPitch angle for both legs.

Per sample, the support leg realises the pelvis (torso) pose exactly, which fixes the shared
HipYawPitch angle h. The free leg then keeps its foot *position* exactly and changes the foot
orientation as little as possible so that its own HipYawPitch equals h:

    min_delta  sum_i w_i delta_i^2    s.t.  HYP_free(a* + delta) = h

where a* are the desired Bryant angles (lambda, mu, nu) of the free foot (the thesis's (5.5)
objective with w = (1, 1, 1); the elementary gait leaves the foot yaw free, w = (1, 1, 0)).
Solved by minimum-norm Gauss-Newton on the one constraint (the fixed points are exactly the
KKT points), vectorised over samples; samples that do not converge are retried warm-started
from their nearest converged neighbour's correction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.kinematics.leg_ik import leg_ik
from naogait.model import constants as c
from naogait.spatial import bryant_angles, rotation

#: Weights of (5.5) and of the elementary gait (free-foot yaw left free).
WEIGHTS_5_5 = (1.0, 1.0, 1.0)
WEIGHTS_FREE_YAW = (1.0, 1.0, 0.0)
_FD_STEP = 1e-7  # finite-difference step on the Bryant angles and the torso yaw [rad]
#: Weight of the torso's yaw against the free foot's angles (1, 1, 1) in the air: there the
#: foot takes almost all of the correction, as in the thesis's (5.5).
W_TORSO_YAW = 20.0
#: How much heavier a free foot on the floor weighs than one in the air: on the floor the
#: torso takes almost all of the correction (the foot stays where it was planned).
GROUNDED_GAIN = 1.0e4
#: Height of the free sole above the floor [m] over which it counts as grounded, e^(-h/H).
GROUNDED_HEIGHT = 0.002


@dataclass(frozen=True)
class CoupledIK:
    """Result of :func:`solve_coupled` (arrays of N samples).

    Attributes:
        q_left, q_right: leg angles [rad], (N, 6) each, NAOqi order HipYawPitch..AnkleRoll,
            with q_left[:, 0] == q_right[:, 0] exactly.
        residual: weighted free-foot orientation error sum w_i delta_i^2 [rad^2], (N,)
            (the "error cuadratico" of Figs. 5.15 and 5.27).
        delta: Bryant-angle change of the free foot [rad], (N, 3).
        hyp_mismatch: HipYawPitch(free) - HipYawPitch(support) of the uncoupled 12-DOF
            solution [rad], (N,) (the theta7* - theta7 of (5.2)).
        converged: (N,) bool.
        torso_yaw: the torso's turn from its planned pose about the floor normal [rad], (N,)
            (zero unless the solve relaxes it, ``grounded``).
    """

    q_left: np.ndarray
    q_right: np.ndarray
    residual: np.ndarray
    delta: np.ndarray
    hyp_mismatch: np.ndarray
    converged: np.ndarray
    torso_yaw: np.ndarray


def _relative(T_world_torso: np.ndarray, T_world_x: np.ndarray) -> np.ndarray:
    return np.linalg.solve(T_world_torso, T_world_x)


def _free_target(T_inv_torso: np.ndarray, R_world: np.ndarray, p_world: np.ndarray) -> np.ndarray:
    T = np.zeros((len(R_world), 4, 4))
    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = R_world, p_world, 1.0
    return T_inv_torso @ T


def _yawed(T: np.ndarray, K: np.ndarray, psi: np.ndarray) -> np.ndarray:
    """``T`` (N, 4, 4) turned by ``psi`` (N,) [rad] about the vertical through its origin
    (``K`` the cross-product matrix of the floor normal, Rodrigues' formula)."""
    s, c1 = np.sin(psi)[:, None, None], (1.0 - np.cos(psi))[:, None, None]
    out = T.copy()
    out[:, :3, :3] = (np.eye(3) + s * K + c1 * (K @ K)) @ T[:, :3, :3]
    return out


def solve_coupled(
    T_world_torso: np.ndarray,
    T_world_lankle: np.ndarray,
    T_world_rankle: np.ndarray,
    support_left: np.ndarray,
    weights: tuple[float, float, float] = WEIGHTS_5_5,
    t: np.ndarray | None = None,
    tol: float = 1e-12,
    max_iter: int = 40,
    grounded: np.ndarray | None = None,
    normal: np.ndarray | None = None,
    neighbours: bool = True,
) -> CoupledIK:
    """Solve the coupled legs for N samples.

    Args:
        T_world_torso: NAOqi torso frame in the world, (N, 4, 4).
        T_world_lankle, T_world_rankle: ankle frames (45.19 mm above the soles), (N, 4, 4).
        support_left: (N,) bool, True where the left foot is the support foot.
        weights: (w_lambda, w_mu, w_nu) >= 0 of the free-foot orientation error.
        t: sample times [s] for error messages.
        tol: convergence tolerance on the HipYawPitch mismatch [rad].
        grounded: (N,) in [0, 1], how near the floor the free foot is (1: on it), or None.
            Given, the torso's yaw about the floor ``normal`` becomes a fourth variable
            (weight :data:`W_TORSO_YAW`) and the free foot's weights grow by up to
            :data:`GROUNDED_GAIN` as it nears the floor: a foot on the floor keeps its planned
            orientation and the torso turns instead (docs/inverse-kinematics.md, "Turning").
            None: the thesis's (5.5), the torso exactly as planned.
        normal: unit floor normal in the world (3,); default +z.
        neighbours: warm-start a sample that did not converge from the nearest one that did
            (the samples of one trajectory); False for samples that are independent worlds.
    """
    n = len(T_world_torso)
    sl = np.asarray(support_left, dtype=bool)
    T_s = np.where(sl[:, None, None], T_world_lankle, T_world_rankle)
    T_f = np.where(sl[:, None, None], T_world_rankle, T_world_lankle)
    sides: tuple[c.Side, c.Side] = ("left", "right")
    tt = None if t is None else np.asarray(t)
    a_star = bryant_angles(T_f[:, :3, :3])
    p_f = T_f[:, :3, 3]
    w = np.asarray(weights, dtype=float)
    relax = grounded is not None
    nz = np.array([0.0, 0.0, 1.0]) if normal is None else np.asarray(normal, dtype=float)
    K = np.array([[0.0, -nz[2], nz[1]], [nz[2], 0.0, -nz[0]], [-nz[1], nz[0], 0.0]])
    scale = 1.0 + GROUNDED_GAIN * np.asarray(grounded) if relax else np.ones(n)
    winv = np.c_[
        1.0 / np.maximum(w[None, :] * scale[:, None], 1e-9),
        np.full(n, 1.0 / W_TORSO_YAW if relax else 0.0),
    ]

    memo: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}

    def legs(x: np.ndarray, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(support leg, free leg) angles (k, 6) for x = (delta (3), torso yaw) (k, 4); the
        last evaluation is kept (the first iterate and the final legs repeat it)."""
        key = x.tobytes() + idx.tobytes()
        if key in memo:
            return memo[key]
        memo.clear()
        memo[key] = _legs(x, idx)
        return memo[key]

    def _legs(x: np.ndarray, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        T_t = _yawed(T_world_torso[idx], K, x[:, 3]) if relax else T_world_torso[idx]
        T_inv = np.linalg.inv(T_t)
        q_s, q_f = np.empty((len(idx), 6)), np.empty((len(idx), 6))
        free = _free_target(T_inv, rotation(a_star[idx] + x[:, :3]), p_f[idx])
        support = T_inv @ T_s[idx]
        for side, mask in zip(sides, (sl[idx], ~sl[idx]), strict=True):
            other: c.Side = "right" if side == "left" else "left"
            ts = None if tt is None else tt[idx][mask]
            if mask.any():
                q_s[mask] = leg_ik(support[mask], side, ts).q
                q_f[mask] = leg_ik(free[mask], other, ts).q
        return q_s, q_f

    def mismatch(x: np.ndarray, idx: np.ndarray) -> np.ndarray:
        q_s, q_f = legs(x, idx)
        return q_f[:, 0] - q_s[:, 0]

    def iterate(x: np.ndarray, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        ok = np.zeros(len(idx), dtype=bool)
        nvar = 4 if relax else 3
        for _ in range(max_iter):
            g = mismatch(x, idx)
            ok = np.abs(g) < tol
            if ok.all():
                break
            J = np.zeros((len(idx), 4))
            for i in range(nvar):
                J[:, i] = (mismatch(x + _FD_STEP * np.eye(4)[i], idx) - g) / _FD_STEP
            JW = J * winv[idx]
            denom = np.einsum("ni,ni->n", JW, J)
            denom = np.where(np.abs(denom) < 1e-300, 1e-300, denom)
            step = JW * ((np.einsum("ni,ni->n", J, x) - g) / denom)[:, None]
            x = np.where(ok[:, None], x, step)
        return x, ok

    all_idx = np.arange(n)
    hyp_mismatch = mismatch(np.zeros((n, 4)), all_idx)
    x, converged = iterate(np.zeros((n, 4)), all_idx)
    bad = np.flatnonzero(~converged)
    if neighbours and len(bad) and converged.any():  # warm start from the nearest converged
        good = np.flatnonzero(converged)
        nearest = good[np.clip(np.searchsorted(good, bad), 0, len(good) - 1)]
        x2, ok2 = iterate(x[nearest], bad)
        x[bad], converged[bad] = x2, ok2
    q_sup, q_free = legs(x, all_idx)
    q_free[:, 0] = q_sup[:, 0]  # equal to within tol; make the coupling exact
    q_left = np.where(sl[:, None], q_sup, q_free)
    q_right = np.where(sl[:, None], q_free, q_sup)
    delta = x[:, :3]
    residual = np.einsum("ni,i,ni->n", delta, w, delta)
    return CoupledIK(q_left, q_right, residual, delta, hyp_mismatch, converged, x[:, 3])


def legs_to_q(q_left: np.ndarray, q_right: np.ndarray, base: np.ndarray) -> np.ndarray:
    """Full (N, 24) NAOqi vectors: legs from the solver, other joints from ``base`` (24,)."""
    q = np.tile(np.asarray(base, dtype=float), (len(q_left), 1))
    for side, ql in (("left", q_left), ("right", q_right)):
        for k, name in enumerate(c.LEG_JOINTS[side]):
            q[:, c.JOINT_INDEX[name]] = ql[:, k]
    return q
