"""Smooth motion through knots: the thesis's pelvis law (6.1), generalised to any footsteps.

A coordinate (the pelvis's horizontal position, its heading) passes through one knot per
support exchange: ``p_0`` at the start of the first step and ``p_k`` when step k lands, with
velocity ``v_k`` there (zero at the first and last knot). Between knots j and j + 1 (duration
T, displacement D, normalised time u) it follows a combination of cycloidal profiles with zero
acceleration at both ends, so that position, velocity and acceleration are continuous:

    start (first step):  p = p_j + (v_1 T / 2) h(u) + (D - v_1 T / 2) c(u)
    stop (last step):    p = p_{j+1} - (v_j T / 2) h(1 - u) - (D - v_j T / 2) c(1 - u)
    cruise:              p = p_j + (v_j T / 2) g(u) + (v_{j+1} T / 2) h(u)
                             + (D - (v_j + v_{j+1}) T / 2) c(u)

with h(u) = u - sin(pi u)/pi, g(u) = u + sin(pi u)/pi and c the cycloid (g + h = 2u: equal
knot velocities D / T give the straight line). Knot velocities: between two cruise steps the
chord ``(D_a + D_b) / (T_a + T_b)``; beside the start or stop step, the velocity of the one
cruise neighbour; in a two-step walk ``2 (D_a + D_b) / (T_a + T_b)``. For the thesis's straight
gaits this is (6.1) exactly (docs/gait.md, "Pelvis x").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.gait import profiles


@dataclass(frozen=True)
class KnotPath:
    """Knot times (K,) [s], values (K, d) and velocities (K, d) of a knot-to-knot motion."""

    t: np.ndarray
    p: np.ndarray
    v: np.ndarray


def knot_velocities(t: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Velocities (K, d) at the knots by the rule of the module docstring (K >= 3)."""
    K = len(t)
    T = np.diff(t)
    D = np.diff(p, axis=0)
    n = K - 1  # segments: 0 start, n - 1 stop, the others cruise
    v = np.zeros_like(p, dtype=float)
    for j in range(1, n):
        left_cruise, right_cruise = j - 1 >= 1, j <= n - 2
        if left_cruise and right_cruise:
            v[j] = (D[j - 1] + D[j]) / (T[j - 1] + T[j])
        elif right_cruise:
            v[j] = D[j] / T[j]
        elif left_cruise:
            v[j] = D[j - 1] / T[j - 1]
        else:
            v[j] = 2.0 * (D[0] + D[1]) / (T[0] + T[1])
    return v


def knot_path(t: np.ndarray, p: np.ndarray) -> KnotPath:
    """The path through knots ``p`` (K, d) at times ``t`` (K,), with the rule's velocities."""
    p = np.asarray(p, dtype=float)
    return KnotPath(np.asarray(t, dtype=float), p, knot_velocities(t, p))


def evaluate(path: KnotPath, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Position, velocity and acceleration (N, d) at times t (N,): the first knot's value
    before it, the last one's after it."""
    tk, pk, vk = path.t, path.p, path.v
    n = len(tk) - 1
    j = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, n - 1)
    T = (tk[j + 1] - tk[j])[:, None]
    u = np.clip((t - tk[j]) / T[:, 0], 0.0, 1.0)
    D = pk[j + 1] - pk[j]
    a, b = vk[j] * T / 2.0, vk[j + 1] * T / 2.0
    h = profiles.half_cycloid_start(u)
    g = profiles.half_cycloid_end(u)
    c = profiles.cycloid(u)
    hr = profiles.half_cycloid_start(1.0 - u)
    cr = profiles.cycloid(1.0 - u)
    start, stop = (j == 0)[:, None], (j == n - 1)[:, None]
    out = []
    for order in range(3):
        sign = -1.0 if order == 1 else 1.0  # d/du of f(1 - u) flips the odd derivatives
        cruise = a * g[order][:, None] + b * h[order][:, None] + (D - a - b) * c[order][:, None]
        first = b * h[order][:, None] + (D - b) * c[order][:, None]
        last = -sign * (a * hr[order][:, None] + (D - a) * cr[order][:, None])
        val = np.where(start, first, np.where(stop, last, cruise))
        out.append(val / T**order)
    pos = np.where(start | ~stop, pk[j], pk[j + 1]) + out[0]
    inside = ((t > tk[0]) & (t < tk[-1]))[:, None]
    return pos, out[1] * inside, out[2] * inside
