"""The thesis's paraboloid fit (7.6)-(7.9).

``f_t = b0 + (b1 - W1)^2 + (b2 - W2)^2`` (unit curvature) is fitted to n experiments
(W1_i, W2_i, F_e,i) by minimising ``f_eps = mean(|f_t - F_e|) + std(|f_t - F_e|)`` (7.7)-(7.8).
The objective is not smooth: the solver starts from the linear least-squares fit (exact when the
data are a unit paraboloid), then runs Nelder-Mead from that point and from a ring of perturbed
starting points, keeping the best. The optimum of the gait is the vertex (b1, b2) (7.9).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

#: Table 7.2 of the thesis: W1 = pelvis lateral displacement, W2 = foot lift [mm]; F_t, F_eR, F_eL.
TABLE_7_2 = np.array(
    [
        [40.0, 22.0, 26.41653, 45.77961, 46.40965],
        [44.0, 25.0, 32.800632, 46.029265, 44.399896],
        [35.0, 25.0, 63.575637, 44.101046, 43.325886],
        [39.5, 25.0, 27.938135, 44.639338, 45.247607],
        [45.0, 23.0, 37.339932, 46.131921, 45.207151],
        [39.5, 20.0, 37.834997, 48.743218, 48.372288],
        [47.0, 21.0, 62.459787, 47.690671, 44.802612],
    ]
)
THESIS_B = (22.733936, 41.209723, 23.489686)


@dataclass(frozen=True)
class ParaboloidFit:
    """b = (b0, b1, b2) (units of F, W1, W2); f_eps of (7.7); the optimum (W1, W2) = (b1, b2)."""

    b: tuple[float, float, float]
    f_eps: float

    @property
    def optimum(self) -> tuple[float, float]:
        return self.b[1], self.b[2]


def surface(b: np.ndarray, W: np.ndarray) -> np.ndarray:
    """f_t of (7.6) for W (n, 2)."""
    return b[0] + (b[1] - W[:, 0]) ** 2 + (b[2] - W[:, 1]) ** 2


def f_eps(b: np.ndarray, W: np.ndarray, F: np.ndarray) -> float:
    """(7.7)-(7.8): mean + population std of the absolute errors."""
    e = np.abs(surface(np.asarray(b, dtype=float), W) - F)
    return float(e.mean() + e.std())


def linear_fit(W: np.ndarray, F: np.ndarray) -> np.ndarray:
    """Least squares of F - W1^2 - W2^2 = (b0 + b1^2 + b2^2) - 2 b1 W1 - 2 b2 W2 (linear)."""
    A = np.c_[np.ones(len(W)), -2 * W[:, 0], -2 * W[:, 1]]
    c0, b1, b2 = np.linalg.lstsq(A, F - W[:, 0] ** 2 - W[:, 1] ** 2, rcond=None)[0]
    return np.array([c0 - b1**2 - b2**2, b1, b2])


def fit(W: np.ndarray, F: np.ndarray, restarts: int = 24, seed: int = 0) -> ParaboloidFit:
    """Minimise (7.7) over b (see the module docstring)."""
    W, F = np.asarray(W, dtype=float), np.asarray(F, dtype=float)
    x0 = linear_fit(W, F)
    rng = np.random.default_rng(seed)
    scale = np.array(
        [
            max(1.0, float(np.ptp(F))),
            max(0.5, float(np.ptp(W[:, 0]))),
            max(0.5, float(np.ptp(W[:, 1]))),
        ]
    )
    starts = [x0] + [x0 + rng.normal(0.0, 0.5, 3) * scale for _ in range(restarts)]
    best = None
    for s in starts:
        res = minimize(
            f_eps,
            s,
            args=(W, F),
            method="Nelder-Mead",
            options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 20000, "maxfev": 40000},
        )
        if best is None or res.fun < best.fun:
            best = res
    assert best is not None
    b = best.x
    return ParaboloidFit((float(b[0]), float(b[1]), float(b[2])), float(best.fun))
