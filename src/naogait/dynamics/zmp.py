"""Zero-moment point: from the ground wrench (the thesis's (3.135)-(3.136), corrected) and from
the centroidal dynamics (its split between the feet: :mod:`naogait.dynamics.load_split`).

Floor: the plane z = 0 of the world frame. All positions [m], forces [N], moments [N m].
"""

from __future__ import annotations

import numpy as np

from naogait.model import constants as c


def zmp_from_wrench(force: np.ndarray, moment_origin: np.ndarray) -> np.ndarray:
    """ZMP on the floor of a ground wrench given about the world origin, (N, 3) -> (N, 2).

    Setting the horizontal moment about p = (x, y, 0) to zero: x = -M_y / F_z, y = M_x / F_z.
    """
    return np.stack([-moment_origin[:, 1], moment_origin[:, 0]], axis=1) / force[:, 2:3]


def zmp_thesis(f: np.ndarray, tau: np.ndarray, p_j: np.ndarray, p_z: float = 0.0) -> np.ndarray:
    """(3.135)-(3.136) for one contact wrench (f, tau) measured at the point p_j, floor at p_z:

    x = (-tau_y - (p_jz - p_z) f_x + p_jx f_z) / f_z
    y = (+tau_x - (p_jz - p_z) f_y + p_jy f_z) / f_z     (the thesis prints -tau_x: wrong)
    """
    h = p_j[:, 2] - p_z
    x = (-tau[:, 1] - h * f[:, 0] + p_j[:, 0] * f[:, 2]) / f[:, 2]
    y = (tau[:, 0] - h * f[:, 1] + p_j[:, 1] * f[:, 2]) / f[:, 2]
    return np.stack([x, y], axis=1)


def zmp_centroidal(
    com: np.ndarray, com_acc: np.ndarray, hdot: np.ndarray, mass: float
) -> np.ndarray:
    """ZMP from the rate of change of linear momentum m a_com and of angular momentum about
    the COM, Hdot: with F = m (a_com - g),
    x = c_x - (c_z F_x + Hdot_y) / F_z,  y = c_y - (c_z F_y - Hdot_x) / F_z."""
    F = mass * (com_acc - np.array([0.0, 0.0, -c.GRAVITY]))
    x = com[:, 0] - (com[:, 2] * F[:, 0] + hdot[:, 1]) / F[:, 2]
    y = com[:, 1] - (com[:, 2] * F[:, 1] - hdot[:, 0]) / F[:, 2]
    return np.stack([x, y], axis=1)
