"""Geometric feasibility of a sampled gait: leg reach and foot clearance.

* Reach: the distance from each hip centre to its ankle must lie between the folded leg
  (knee at its limit) and the stretched leg (thigh + tibia = 202.9 mm), less a margin.
* Floor: no corner of a swinging sole may go below the floor.
"""

from __future__ import annotations

import math
from typing import Final

import numpy as np

from naogait.errors import ParameterError
from naogait.gait.trajectory import GaitTrajectory
from naogait.model import constants as c

LEG_MAX: Final = c.THIGH_LENGTH + c.TIBIA_LENGTH  # [m]
_KNEE_MAX = c.JOINTS["LKneePitch"].upper
LEG_MIN: Final = math.sqrt(
    c.THIGH_LENGTH**2
    + c.TIBIA_LENGTH**2
    + 2 * c.THIGH_LENGTH * c.TIBIA_LENGTH * math.cos(_KNEE_MAX)
)
REACH_MARGIN: Final = 1e-4  # keep the knee off the singular straight leg [m]


def hip_centres(traj: GaitTrajectory) -> dict[str, np.ndarray]:
    """World positions of the left/right hip centres [m], (N, 3) each."""
    T = traj.T_world_pelvis
    out = {}
    for side, y in (("left", c.HIP_OFFSET_Y), ("right", -c.HIP_OFFSET_Y)):
        offset = np.array([0.0, y, -c.HIP_AXES_INTERSECTION_Z])
        out[side] = T[:, :3, 3] + T[:, :3, :3] @ offset
    return out


def leg_lengths(traj: GaitTrajectory) -> dict[str, np.ndarray]:
    """Hip-centre-to-ankle distance of each leg [m], (N,)."""
    hips = hip_centres(traj)
    return {
        side: np.linalg.norm(
            hips[side] - (traj.lfoot if side == "left" else traj.rfoot).pos, axis=1
        )
        for side in ("left", "right")
    }


def lowest_sole_point(traj: GaitTrajectory) -> np.ndarray:
    """Height of the lowest sole corner of either foot [m], (N,)."""
    low = np.full(len(traj.t), np.inf)
    for side in ("left", "right"):
        T = traj.T_world_sole(side)
        corners = np.c_[c.sole_polygon(side), np.zeros(4), np.ones(4)]  # (4, 4)
        z = np.einsum("nj,kj->nk", T[:, 2, :], corners)
        low = np.minimum(low, z.min(axis=1))
    return low


def check(traj: GaitTrajectory) -> None:
    """Raise :class:`ParameterError` naming the parameter that makes the gait infeasible."""
    for side, length in leg_lengths(traj).items():
        k = int(np.argmax(length))
        if length[k] > LEG_MAX - REACH_MARGIN:
            name = "z_pini" if k == 0 else "dx_p"
            value = getattr(traj.params, name)
            raise ParameterError(
                name,
                value,
                f"the {side} leg would need {length[k] * 1e3:.1f} mm at t = {traj.t[k]:.2f} s "
                f"but reaches {LEG_MAX * 1e3:.1f} mm (shorten the step dx_p or the sway dy_p, "
                "or lower z_pini)",
            )
        k = int(np.argmin(length))
        if length[k] < LEG_MIN + REACH_MARGIN:
            raise ParameterError(
                "z_pini",
                traj.params.z_pini,
                f"the {side} leg would fold to {length[k] * 1e3:.1f} mm at t = {traj.t[k]:.2f} s,"
                f" below its {LEG_MIN * 1e3:.1f} mm minimum (raise z_pini or lower dz_f)",
            )
    low = lowest_sole_point(traj)
    k = int(np.argmin(low))
    if low[k] < -1e-9:
        raise ParameterError(
            "dz_f",
            traj.params.dz_f,
            f"a sole corner goes {-low[k] * 1e3:.2f} mm below the floor at t = {traj.t[k]:.2f} s "
            "(raise the lift dz_f or reduce the foot rotations)",
        )
