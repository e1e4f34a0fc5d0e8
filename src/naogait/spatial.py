"""Rotations and rigid transforms, vectorised over samples (the one place naogait keeps them).

Conventions:

* Bryant angles (lambda, mu, nu) [rad], the thesis's orientation coordinates:
  ``R = Rx(lambda) Ry(mu) Rz(nu)`` (:func:`rotation`, :func:`bryant_angles`);
* roll-pitch-yaw (roll, pitch, yaw) [rad] of ``R = Rz(yaw) Ry(pitch) Rx(roll)``, as NAOqi and
  ROS print orientations (:func:`rpy`);
* quaternions (w, x, y, z), MuJoCo's order (:func:`quat_to_matrix`, :func:`matrix_to_quat`);
* homogeneous transforms (..., 4, 4) named ``T_a_b``: frame b seen from frame a.
"""

from __future__ import annotations

import numpy as np


def rotation(ang: np.ndarray) -> np.ndarray:
    """Bryant angles (lambda, mu, nu) [rad] -> R = Rx(lambda) Ry(mu) Rz(nu), (N, 3) -> (N, 3, 3)."""
    ang = np.atleast_2d(np.asarray(ang, dtype=float))
    cl, sl = np.cos(ang[:, 0]), np.sin(ang[:, 0])
    cm, sm = np.cos(ang[:, 1]), np.sin(ang[:, 1])
    cn, sn = np.cos(ang[:, 2]), np.sin(ang[:, 2])
    R = np.empty((len(ang), 3, 3))
    R[:, 0, 0], R[:, 0, 1], R[:, 0, 2] = cm * cn, -cm * sn, sm
    R[:, 1, 0] = cl * sn + sl * sm * cn
    R[:, 1, 1] = cl * cn - sl * sm * sn
    R[:, 1, 2] = -sl * cm
    R[:, 2, 0] = sl * sn - cl * sm * cn
    R[:, 2, 1] = sl * cn + cl * sm * sn
    R[:, 2, 2] = cl * cm
    return R


def bryant_angles(R: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rotation` for |mu| < 90 deg, (N, 3, 3) -> (N, 3) [rad]."""
    mu = np.arcsin(np.clip(R[:, 0, 2], -1.0, 1.0))
    lam = np.arctan2(-R[:, 1, 2], R[:, 2, 2])
    nu = np.arctan2(-R[:, 0, 1], R[:, 0, 0])
    return np.stack([lam, mu, nu], axis=1)


def rpy(R: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw [rad] of R = Rz(yaw) Ry(pitch) Rx(roll), (..., 3, 3) -> (..., 3)."""
    return np.stack(
        [
            np.arctan2(R[..., 2, 1], R[..., 2, 2]),
            np.arcsin(np.clip(-R[..., 2, 0], -1.0, 1.0)),
            np.arctan2(R[..., 1, 0], R[..., 0, 0]),
        ],
        axis=-1,
    )


def yaw(R: np.ndarray) -> np.ndarray:
    """Heading [rad] of rotations (..., 3, 3): the angle of their x axis about world z."""
    return np.arctan2(R[..., 1, 0], R[..., 0, 0])


def rot_z(angle: np.ndarray | float) -> np.ndarray:
    """Rotations about z by ``angle`` [rad], (...) -> (..., 3, 3)."""
    a = np.asarray(angle, dtype=float)
    ca, sa = np.cos(a), np.sin(a)
    R = np.zeros((*a.shape, 3, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 1, 0], R[..., 1, 1] = ca, -sa, sa, ca
    R[..., 2, 2] = 1.0
    return R


def axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation (3, 3) of ``angle`` [rad] about the unit ``axis`` (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    norm = float(np.linalg.norm(k))
    if norm == 0.0 or angle == 0.0:
        return np.eye(3)
    k = k / norm
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * (K @ K)


def quat_to_matrix(quat: np.ndarray) -> np.ndarray:
    """Unit quaternions (w, x, y, z), (..., 4) -> rotations (..., 3, 3)."""
    q = np.asarray(quat, dtype=float)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty((*q.shape[:-1], 3, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 0, 2] = (
        1 - 2 * (y * y + z * z),
        2 * (x * y - w * z),
        2 * (x * z + w * y),
    )
    R[..., 1, 0], R[..., 1, 1], R[..., 1, 2] = (
        2 * (x * y + w * z),
        1 - 2 * (x * x + z * z),
        2 * (y * z - w * x),
    )
    R[..., 2, 0], R[..., 2, 1], R[..., 2, 2] = (
        2 * (x * z - w * y),
        2 * (y * z + w * x),
        1 - 2 * (x * x + y * y),
    )
    return R


def matrix_to_quat(R: np.ndarray) -> np.ndarray:
    """Rotations (..., 3, 3) -> unit quaternions (w, x, y, z) with w >= 0, (..., 4)
    (Shepperd's method: each sample uses its numerically largest component)."""
    R = np.asarray(R, dtype=float)
    m = R.reshape(-1, 3, 3)
    d0, d1, d2 = m[:, 0, 0], m[:, 1, 1], m[:, 2, 2]
    # 4 q_i^2 for i = w, x, y, z
    sq = np.stack([1 + d0 + d1 + d2, 1 + d0 - d1 - d2, 1 - d0 + d1 - d2, 1 - d0 - d1 + d2], 1)
    best = np.argmax(sq, axis=1)
    s = 2.0 * np.sqrt(np.maximum(sq[np.arange(len(m)), best], 1e-300))
    a = m[:, 2, 1] - m[:, 1, 2]
    b = m[:, 0, 2] - m[:, 2, 0]
    c = m[:, 1, 0] - m[:, 0, 1]
    xy = m[:, 0, 1] + m[:, 1, 0]
    xz = m[:, 0, 2] + m[:, 2, 0]
    yz = m[:, 1, 2] + m[:, 2, 1]
    cand = np.stack(
        [
            np.stack([s * s / 4, a, b, c], 1),
            np.stack([a, s * s / 4, xy, xz], 1),
            np.stack([b, xy, s * s / 4, yz], 1),
            np.stack([c, xz, yz, s * s / 4], 1),
        ],
        1,
    )
    q = cand[np.arange(len(m)), best] / s[:, None]
    q *= np.where(q[:, :1] < 0.0, -1.0, 1.0)
    return q.reshape(*R.shape[:-2], 4)


def transform(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Homogeneous transforms from rotations (N, 3, 3) and translations (N, 3) [m]."""
    R = np.asarray(R, dtype=float)
    p = np.asarray(p, dtype=float)
    n = np.broadcast_shapes(R.shape[:-2], p.shape[:-1])
    T = np.zeros((*n, 4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = p
    T[..., 3, 3] = 1.0
    return T


def wrap_angle(a: np.ndarray | float) -> np.ndarray:
    """Angles [rad] wrapped into (-pi, pi]."""
    a = np.asarray(a, dtype=float)
    return np.pi - np.mod(np.pi - a, 2.0 * np.pi)


def tilt(R: np.ndarray) -> np.ndarray:
    """Angle [rad] between the body z axis of rotations (..., 3, 3) and the world vertical."""
    return np.arccos(np.clip(np.asarray(R)[..., 2, 2], -1.0, 1.0))
