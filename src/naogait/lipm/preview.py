"""Cart-table ZMP preview control (Kajita et al. 2003), vectorised over time.

The cart-table model of one horizontal axis: state x = (c, c', c'') of the centre of mass
[m, m/s, m/s^2] at height z_c [m], input the jerk u [m/s^3], output the ZMP
p = c - z_c / g c''. Discretised exactly at the sample time dt:

    x[k+1] = A x[k] + B u[k],   p[k] = C x[k],
    A = [[1, dt, dt^2/2], [0, 1, dt], [0, 0, 1]],  B = (dt^3/6, dt^2/2, dt),  C = (1, 0, -z_c/g).

The controller minimises sum Q (p - p_ref)^2 + R u^2 with the reference known ``preview``
samples ahead. With P the solution of the discrete Riccati equation (``scipy.linalg.
solve_discrete_are``) for the weight Q C^T C, S = R + B^T P B and A_c = A - B K:

    u[k] = -K x[k] + sum_{j=1..N} f_j p_ref[k + j],   K = B^T P A / S,
    f_j = B^T (A_c^T)^(j-1) C^T Q / S.

(The optimal LQ tracking law with preview, without the integrator of Katayama's form:
the reference is known exactly, so there is no steady offset to integrate.) The preview sum
is a sliding dot product and the closed loop x[k+1] = A_c x[k] + B w[k] a linear filter
(``scipy.signal.lfilter`` on its transfer functions), so no Python loop runs per sample.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_discrete_are
from scipy.signal import lfilter, ss2tf

from naogait.model import constants as c


@dataclass(frozen=True)
class PreviewGains:
    """Gains of one preview controller: ``K`` (3,), preview gains ``f`` (N,), the model."""

    dt: float
    z_c: float
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    K: np.ndarray
    f: np.ndarray


def cart_table(dt: float, z_c: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The discrete cart-table model (A, B, C) at sample time ``dt`` [s], CoM height ``z_c``
    [m]."""
    A = np.array([[1.0, dt, dt * dt / 2.0], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    B = np.array([dt**3 / 6.0, dt * dt / 2.0, dt])
    C = np.array([1.0, 0.0, -z_c / c.GRAVITY])
    return A, B, C


def preview_gains(
    dt: float, z_c: float, preview_s: float, q: float = 1.0, r: float = 1e-6
) -> PreviewGains:
    """Feedback and preview gains for sample time ``dt`` [s], CoM height ``z_c`` [m], a
    horizon of ``preview_s`` [s], weights ``q`` (ZMP error) and ``r`` (jerk)."""
    A, B, C = cart_table(dt, z_c)
    P = solve_discrete_are(A, B[:, None], q * np.outer(C, C), np.array([[r]]))
    S = r + B @ P @ B
    K = (B @ P @ A) / S
    Ac = A - np.outer(B, K)
    n = max(1, round(preview_s / dt))
    f = np.empty(n)
    v = C * q  # (A_c^T)^(j-1) C^T Q, j = 1
    for j in range(n):  # over the horizon (a few hundred), once per gait
        f[j] = B @ v / S
        v = Ac.T @ v
    return PreviewGains(dt, z_c, A, B, C, K, f)


@dataclass(frozen=True)
class CartMotion:
    """The cart-table's motion along one axis: CoM position, velocity, acceleration [m, m/s,
    m/s^2] and its ZMP [m], shape (N,) each."""

    c: np.ndarray
    cd: np.ndarray
    cdd: np.ndarray
    p: np.ndarray


def track(gains: PreviewGains, p_ref: np.ndarray, c0: float | None = None) -> CartMotion:
    """The CoM motion tracking ``p_ref`` (N,) [m], sampled every ``gains.dt``, from rest at
    ``c0`` [m] (default p_ref[0]); the reference is held at its last value past its end."""
    p_ref = np.asarray(p_ref, dtype=float)
    c0 = float(p_ref[0]) if c0 is None else float(c0)
    r = p_ref - c0  # rest at c0 is an equilibrium of A: shift it to the origin
    n = len(gains.f)
    padded = np.concatenate([r[1:], np.full(n, r[-1])])
    w = np.lib.stride_tricks.sliding_window_view(padded, n)[: len(r)] @ gains.f
    Ac = gains.A - np.outer(gains.B, gains.K)
    num, den = ss2tf(Ac, gains.B[:, None], np.eye(3), np.zeros((3, 1)))
    x = np.stack([lfilter(num[i], den, w) for i in range(3)], axis=1)
    p = x @ gains.C
    return CartMotion(x[:, 0] + c0, x[:, 1], x[:, 2], p + c0)


__all__ = ["CartMotion", "PreviewGains", "cart_table", "preview_gains", "track"]
