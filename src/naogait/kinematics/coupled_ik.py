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
_FD_STEP = 1e-7  # finite-difference step on the Bryant angles [rad]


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
    """

    q_left: np.ndarray
    q_right: np.ndarray
    residual: np.ndarray
    delta: np.ndarray
    hyp_mismatch: np.ndarray
    converged: np.ndarray


def _relative(T_world_torso: np.ndarray, T_world_x: np.ndarray) -> np.ndarray:
    return np.linalg.solve(T_world_torso, T_world_x)


def _free_target(T_inv_torso: np.ndarray, R_world: np.ndarray, p_world: np.ndarray) -> np.ndarray:
    T = np.zeros((len(R_world), 4, 4))
    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = R_world, p_world, 1.0
    return T_inv_torso @ T


def solve_coupled(
    T_world_torso: np.ndarray,
    T_world_lankle: np.ndarray,
    T_world_rankle: np.ndarray,
    support_left: np.ndarray,
    weights: tuple[float, float, float] = WEIGHTS_5_5,
    t: np.ndarray | None = None,
    tol: float = 1e-12,
    max_iter: int = 40,
) -> CoupledIK:
    """Solve the coupled legs for N samples.

    Args:
        T_world_torso: NAOqi torso frame in the world, (N, 4, 4).
        T_world_lankle, T_world_rankle: ankle frames (45.19 mm above the soles), (N, 4, 4).
        support_left: (N,) bool, True where the left foot is the support foot.
        weights: (w_lambda, w_mu, w_nu) >= 0 of the free-foot orientation error.
        t: sample times [s] for error messages.
        tol: convergence tolerance on the HipYawPitch mismatch [rad].
    """
    n = len(T_world_torso)
    sl = np.asarray(support_left, dtype=bool)
    T_inv = np.linalg.inv(T_world_torso)
    T_s = np.where(sl[:, None, None], T_world_lankle, T_world_rankle)
    T_f = np.where(sl[:, None, None], T_world_rankle, T_world_lankle)
    q_sup = np.empty((n, 6))
    sides: tuple[c.Side, c.Side] = ("left", "right")
    for side, mask in zip(sides, (sl, ~sl), strict=True):
        if mask.any():
            q_sup[mask] = leg_ik(
                _relative(T_world_torso[mask], T_s[mask]),
                side,
                None if t is None else np.asarray(t)[mask],
            ).q
    h = q_sup[:, 0]
    a_star = bryant_angles(T_f[:, :3, :3])
    p_f = T_f[:, :3, 3]
    w = np.asarray(weights, dtype=float)
    winv = 1.0 / np.maximum(w, 1e-9)
    tt = None if t is None else np.asarray(t)

    def free_q(delta: np.ndarray, idx: np.ndarray) -> np.ndarray:
        out = np.empty((len(idx), 6))
        target = _free_target(T_inv[idx], rotation(a_star[idx] + delta), p_f[idx])
        for side, mask in zip(sides, (~sl[idx], sl[idx]), strict=True):
            if mask.any():
                out[mask] = leg_ik(target[mask], side, None if tt is None else tt[idx][mask]).q
        return out

    def iterate(delta: np.ndarray, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        ok = np.zeros(len(idx), dtype=bool)
        for _ in range(max_iter):
            g = free_q(delta, idx)[:, 0] - h[idx]
            ok = np.abs(g) < tol
            if ok.all():
                break
            J = np.stack(
                [
                    (free_q(delta + _FD_STEP * np.eye(3)[i], idx)[:, 0] - h[idx] - g) / _FD_STEP
                    for i in range(3)
                ],
                axis=1,
            )
            JW = J * winv
            denom = np.einsum("ni,ni->n", JW, J)
            denom = np.where(np.abs(denom) < 1e-300, 1e-300, denom)
            step = JW * ((np.einsum("ni,ni->n", J, delta) - g) / denom)[:, None]
            delta = np.where(ok[:, None], delta, step)
        return delta, ok

    all_idx = np.arange(n)
    hyp_mismatch = free_q(np.zeros((n, 3)), all_idx)[:, 0] - h
    delta, converged = iterate(np.zeros((n, 3)), all_idx)
    bad = np.flatnonzero(~converged)
    if len(bad) and converged.any():  # warm start from the nearest converged neighbour
        good = np.flatnonzero(converged)
        nearest = good[np.clip(np.searchsorted(good, bad), 0, len(good) - 1)]
        d2, ok2 = iterate(delta[nearest], bad)
        delta[bad], converged[bad] = d2, ok2
    q_free = free_q(delta, all_idx)
    q_free[:, 0] = h  # equal to within tol; make the coupling exact
    q_left = np.where(sl[:, None], q_sup, q_free)
    q_right = np.where(sl[:, None], q_free, q_sup)
    residual = np.einsum("ni,i,ni->n", delta, w, delta)
    return CoupledIK(q_left, q_right, residual, delta, hyp_mismatch, converged)


def legs_to_q(q_left: np.ndarray, q_right: np.ndarray, base: np.ndarray) -> np.ndarray:
    """Full (N, 24) NAOqi vectors: legs from the solver, other joints from ``base`` (24,)."""
    q = np.tile(np.asarray(base, dtype=float), (len(q_left), 1))
    for side, ql in (("left", q_left), ("right", q_right)):
        for k, name in enumerate(c.LEG_JOINTS[side]):
            q[:, c.JOINT_INDEX[name]] = ql[:, k]
    return q
