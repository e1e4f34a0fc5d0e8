"""Normalised cycloidal motion profiles and their derivatives, vectorised.

Each function takes a normalised time u (array, any shape) and returns (value, d/du, d2/du2).
Values are clipped to the profile's domain [0, 1]: before it the profile holds its start
value, after it its end value, with zero derivatives.

* :func:`cycloid`: the cycloidal displacement c(u) = u - sin(2 pi u) / (2 pi), 0 -> 1 with zero
  velocity and zero acceleration at both ends (the classic cam law; impact-free).
* :func:`bump`: rise 0 -> 1 over [0, 1/2] and return 1 -> 0 over [1/2, 1], each a cycloid;
  zero velocity and acceleration at both ends and at the crest.
* :func:`half_cycloid_start`: the start shape of the thesis's (6.1), u - sin(pi u)/pi, defined
  on [0, 1] only (the stop shape is its time reversal).
"""

from __future__ import annotations

import math

import numpy as np

Profile = tuple[np.ndarray, np.ndarray, np.ndarray]
_TAU = 2.0 * math.pi


def _clip(u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    u = np.asarray(u, dtype=float)
    inside = (u > 0.0) & (u < 1.0)
    return np.clip(u, 0.0, 1.0), inside


def cycloid(u: np.ndarray) -> Profile:
    """c(u) = u - sin(2 pi u) / (2 pi), with c(0) = 0, c(1) = 1."""
    uc, inside = _clip(u)
    value = uc - np.sin(_TAU * uc) / _TAU
    d1 = np.where(inside, 1.0 - np.cos(_TAU * uc), 0.0)
    d2 = np.where(inside, _TAU * np.sin(_TAU * uc), 0.0)
    return value, d1, d2


def bump(u: np.ndarray) -> Profile:
    """Cycloidal rise to 1 at u = 1/2 and cycloidal return to 0 at u = 1."""
    uc, _ = _clip(u)
    rising = uc <= 0.5
    v = np.where(rising, 2.0 * uc, 2.0 - 2.0 * uc)
    cv, c1, c2 = cycloid(v)
    return cv, np.where(rising, 2.0 * c1, -2.0 * c1), 4.0 * c2


def half_cycloid_start(u: np.ndarray) -> Profile:
    """u - sin(pi u) / pi: from rest, ends at slope 2 with zero curvature (start of (6.1))."""
    uc = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return (
        uc - np.sin(math.pi * uc) / math.pi,
        1.0 - np.cos(math.pi * uc),
        math.pi * np.sin(math.pi * uc),
    )


def half_cycloid_end(u: np.ndarray) -> Profile:
    """u + sin(pi u) / pi: starts at slope 2 with zero curvature and ends at rest (the time
    reversal of :func:`half_cycloid_start`); with it, half_cycloid_start + half_cycloid_end
    = 2u exactly."""
    uc = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return (
        uc + np.sin(math.pi * uc) / math.pi,
        1.0 + np.cos(math.pi * uc),
        -math.pi * np.sin(math.pi * uc),
    )
