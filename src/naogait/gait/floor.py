"""The floor a walk is planned on: a plane through the world origin, inclined by ``slope`` [rad]
with its steepest ascent toward the horizontal direction ``direction`` [rad] (0: uphill along
+x, the walking direction; 90 deg: uphill to the left).

Floor frame F: origin at the world origin, z the floor normal n, x the world x axis projected
on the floor (for a flat floor, F is the world frame). ZMPs, sole polygons and the stability
indices of a walk on a slope are computed in F's plane (docs/gait.md, "Slopes").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np

from naogait.errors import ParameterError
from naogait.spatial import axis_angle

#: The steepest slope naogait plans a walk on [rad] (docs/gait.md, "Slopes": the ankle pitch
#: and roll ranges and the friction of a Nao sole).
MAX_SLOPE: Final = math.radians(10.0)


@dataclass(frozen=True)
class Floor:
    """An inclined plane through the origin: ``slope`` [rad] >= 0, ``direction`` of the
    steepest ascent [rad] about world z."""

    slope: float = 0.0
    direction: float = 0.0

    def __post_init__(self) -> None:
        for name in ("slope", "direction"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ParameterError(name, v, "must be a finite angle")
        if not 0.0 <= self.slope <= MAX_SLOPE:
            raise ParameterError(
                "slope",
                self.slope,
                f"must be between 0 and {math.degrees(MAX_SLOPE):.0f} deg: the ankles cannot "
                "hold the robot upright on a steeper floor",
                f"{math.degrees(self.slope):.6g} deg",
            )

    @property
    def flat(self) -> bool:
        return self.slope == 0.0

    @property
    def R_world_floor(self) -> np.ndarray:
        """Rotation (3, 3) of the floor frame F in the world: z = the floor normal."""
        if self.flat:
            return np.eye(3)
        axis = np.array([-math.sin(self.direction), math.cos(self.direction), 0.0])
        # tilt the world's z about the horizontal axis normal to the ascent, uphill side up
        R_tilt = axis_angle(axis, -self.slope)
        x = R_tilt @ np.array([1.0, 0.0, 0.0])
        n = R_tilt @ np.array([0.0, 0.0, 1.0])
        # x axis: world x projected on the plane
        ex = np.array([1.0, 0.0, 0.0]) - n[0] * n
        ex = ex / np.linalg.norm(ex) if np.linalg.norm(ex) > 1e-9 else x
        ey = np.cross(n, ex)
        return np.stack([ex, ey, n], axis=1)

    @property
    def normal(self) -> np.ndarray:
        """Unit floor normal in the world, (3,)."""
        return self.R_world_floor[:, 2].copy()

    def height(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Floor height [m] under world points (x, y) [m]."""
        g = math.tan(self.slope)
        return g * (
            np.asarray(x) * math.cos(self.direction) + np.asarray(y) * math.sin(self.direction)
        )

    def to_floor(self, p_world: np.ndarray) -> np.ndarray:
        """World points (..., 3) [m] in floor coordinates (..., 3) (z = height above it)."""
        return np.asarray(p_world) @ self.R_world_floor

    def on_floor_xy(self, p_world: np.ndarray) -> np.ndarray:
        """World points (..., 3) [m] as 2-D coordinates in the floor plane (..., 2) [m]."""
        return self.to_floor(p_world)[..., :2]

    def zmp_from_wrench(self, force: np.ndarray, moment_origin: np.ndarray) -> np.ndarray:
        """ZMP on this floor of a ground wrench given about the world origin, as world points
        (N, 3) [m]: the point p of the plane where the wrench's moment is normal to the floor,
        ``p = (n x M_O) / (n . F)`` (for a flat floor, x = -M_y / F_z, y = M_x / F_z)."""
        n = self.normal
        return np.cross(n, moment_origin) / (force @ n)[:, None]
