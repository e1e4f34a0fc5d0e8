"""A point and frame moving over time, with its first and second time derivatives."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.spatial import rot_z, rotation, transform


@dataclass(frozen=True)
class Track:
    """A point and frame over time: position [m] (N, 3) in the world with its first and second
    time derivatives; orientation ``base @ Rz(yaw) @ Rx(lambda) Ry(mu) Rz(nu)`` with the
    heading ``yaw`` [rad] (N,) about the base's z axis and the oscillation angles
    ``ang`` = (lambda, mu, nu) [rad] (N, 3), each with its derivatives; ``base`` (3, 3) is
    the floor frame for the feet and the identity for the pelvis."""

    pos: np.ndarray
    vel: np.ndarray
    acc: np.ndarray
    ang: np.ndarray
    ang_vel: np.ndarray
    ang_acc: np.ndarray
    yaw: np.ndarray
    yaw_vel: np.ndarray
    yaw_acc: np.ndarray
    base: np.ndarray

    @property
    def R(self) -> np.ndarray:
        """Orientations (N, 3, 3)."""
        return self.base @ rot_z(self.yaw) @ rotation(self.ang)


def poses(track: Track) -> np.ndarray:
    """Homogeneous transforms of a track, (N, 4, 4)."""
    return transform(track.R, track.pos)
