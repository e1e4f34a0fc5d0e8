"""The one fall test of naogait: of a recorded walk, of a running world, of a perturbed trial.

A robot has fallen when its torso tilts more than ``fall_tilt`` from the world vertical (the
upright of a robot standing on a slope is vertical, not normal to the floor), or when the torso
origin's height above the floor, measured along the floor's normal, drops below ``fall_height``
of its height at release. Both in :class:`~naogait.sim.config.SimConfig` (45 deg, 0.6 by
default). Before naogait 0.3 the closed loop and the trials measured the height along the
world z axis: on a 5-deg slope a torso 10 cm downhill of its start was 0.9 cm "lower".
"""

from __future__ import annotations

import numpy as np

from naogait.sim.config import SimConfig


def height_above_floor(torso_pos: np.ndarray, start: np.ndarray, Rf: np.ndarray) -> np.ndarray:
    """Torso height above the floor [m] (...,) of torso positions (..., 3), for a torso that
    started at ``start`` (3,) (or one start per position, (..., 3)) with its feet on the floor
    through the world origin whose frame is ``Rf`` (3, 3): the start height plus the rise
    along the floor normal."""
    n = Rf[:, 2]
    start = np.asarray(start, dtype=float)
    return np.asarray(torso_pos) @ n - start @ n + start[..., 2]


def torso_up(torso_quat: np.ndarray) -> np.ndarray:
    """The vertical component of the torso's z axis (...,) from quaternions (..., 4) (w, x,
    y, z): cos of its tilt from the world vertical."""
    q = np.asarray(torso_quat)
    x, y = q[..., 1], q[..., 2]
    return 1.0 - 2.0 * (x * x + y * y)


def fallen(
    torso_pos: np.ndarray,
    torso_quat: np.ndarray,
    start: np.ndarray,
    cfg: SimConfig,
    Rf: np.ndarray,
) -> np.ndarray:
    """(...,) bool: the torso tilts more than ``cfg.fall_tilt`` from the vertical, or is lower
    than ``cfg.fall_height`` of its start height above the floor (see the module docstring).

    Args:
        torso_pos: torso origins [m] (..., 3) (world).
        torso_quat: torso orientations (w, x, y, z) (..., 4).
        start: the torso origin at release [m] (3,), or one per position (..., 3).
        cfg: the fall thresholds.
        Rf: the floor frame in the world (3, 3) (identity on a flat floor).
    """
    start = np.asarray(start, dtype=float)
    low = height_above_floor(torso_pos, start, Rf) < cfg.fall_height * start[..., 2]
    return (torso_up(torso_quat) < np.cos(cfg.fall_tilt)) | low


__all__ = ["fallen", "height_above_floor", "torso_up"]
