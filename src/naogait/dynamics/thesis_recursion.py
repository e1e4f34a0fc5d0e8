"""The thesis's own Newton-Euler forward recursion (B.1)-(B.6), in the thesis's conventions.

This exists to reproduce the sample expansions printed in the thesis ((3.2), (3.14),
(B.255)-(B.258), (B.267)-(B.269)) as regression tests: MDH frames of Table 2.1, lengths in
millimetres, the *reoriented* (primed) appendix-B data as printed, the recursion started from
``^0p''_0 = (0, 0, -g)`` and the thesis's body-to-frame assignment (link i attached to frame i).
These conventions reproduce the printed numbers exactly but are not physically right (gravity
sign, mixed units, the support foot moving with theta_1; see docs/dynamics.md); naogait's
inverse dynamics is :mod:`naogait.dynamics.newton_euler`.
"""

from __future__ import annotations

import numpy as np

from naogait.model import mdh
from naogait.model.inertial import load_printed


def _R(alpha: float, theta: np.ndarray) -> np.ndarray:
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    R = np.zeros((len(theta), 3, 3))
    R[:, 0, 0], R[:, 0, 1] = ct, -st
    R[:, 1, 0], R[:, 1, 1], R[:, 1, 2] = ca * st, ca * ct, -sa
    R[:, 2, 0], R[:, 2, 1], R[:, 2, 2] = sa * st, sa * ct, ca
    return R


def thesis_forward(
    theta: np.ndarray, dtheta: np.ndarray, ddtheta: np.ndarray, g: float, n_links: int = 4
) -> dict[str, list[np.ndarray]]:
    """(B.1)-(B.6) for links 1..n_links of the support leg, vectorised over N samples.

    Args:
        theta, dtheta, ddtheta: thesis angles theta_1..theta_n [rad, rad/s, rad/s^2], (N, n).
        g: the gravity constant as the thesis uses it (9.81 or 9810).
    Returns:
        lists (index i - 1 for link i) of ``p_dd`` (^ip''_i), ``s_dd`` (^is''_i), ``f_hat``,
        ``n_hat``, each (N, 3), in the thesis's mixed units.
    """
    records = {r["link"]: r for r in load_printed()}
    theta, dtheta, ddtheta = (np.atleast_2d(x) for x in (theta, dtheta, ddtheta))
    n = len(theta)
    w, wd = np.zeros((n, 3)), np.zeros((n, 3))
    pdd = np.tile([0.0, 0.0, -g], (n, 1))
    ez = np.array([0.0, 0.0, 1.0])
    out: dict[str, list[np.ndarray]] = {"p_dd": [], "s_dd": [], "f_hat": [], "n_hat": []}
    for i in range(n_links):
        row = mdh.LEG_ROWS[i]
        p_hat = 1e3 * np.array([row.d, -row.r * np.sin(row.alpha), row.r * np.cos(row.alpha)])
        RT = np.swapaxes(_R(row.alpha, theta[:, i]), 1, 2)
        pdd = np.einsum(
            "nij,nj->ni", RT, pdd + np.cross(wd, p_hat) + np.cross(w, np.cross(w, p_hat))
        )  # (B.3)
        w_prev = np.einsum("nij,nj->ni", RT, w)
        w = w_prev + ez * dtheta[:, i : i + 1]  # (B.1)
        wd = (
            np.einsum("nij,nj->ni", RT, wd)
            + ez * ddtheta[:, i : i + 1]
            + np.cross(w_prev, ez * dtheta[:, i : i + 1])
        )  # (B.2)
        rec = records[str(i + 1)]
        s_hat = np.array(rec["com_frame_mm"])
        inertia = np.array(rec["inertia_frame_kgm2"])
        sdd = pdd + np.cross(wd, s_hat) + np.cross(w, np.cross(w, s_hat))  # (B.4)
        out["p_dd"].append(pdd)
        out["s_dd"].append(sdd)
        out["f_hat"].append(rec["mass_kg"] * sdd)  # (B.5)
        out["n_hat"].append(
            np.einsum("ij,nj->ni", inertia, wd) + np.cross(w, np.einsum("ij,nj->ni", inertia, w))
        )  # (B.6)
    return out
