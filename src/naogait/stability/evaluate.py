"""Stability of simulated and model walks: the ZMP sources the thesis compares."""

from __future__ import annotations

import numpy as np

from naogait.dynamics.gait_dynamics import GaitDynamics
from naogait.gait.trajectory import GaitTrajectory
from naogait.sim.result import SimResult, _rot
from naogait.stability.indices import StabilityReport, step_indices


def sim_sole_poses(r: SimResult) -> dict[str, np.ndarray]:
    """World poses of the simulated soles, (M, 4, 4) per side."""
    out = {}
    for k, side in enumerate(("left", "right")):
        T = np.tile(np.eye(4), (len(r.t), 1, 1))
        T[:, :3, :3] = _rot(r.sole_quat[:, k])
        T[:, :3, 3] = r.sole_pos[:, k]
        out[side] = T
    return out


def sim_stability(r: SimResult, traj: GaitTrajectory, source: str = "contact") -> StabilityReport:
    """Indices of a simulated walk from the contact ZMP (``contact``) or the FSR ZMP (``fsr``),
    on the simulated soles, up to a fall."""
    zmp = r.zmp_contact if source == "contact" else r.zmp_fsr
    valid = r.t < r.t_fall if r.fell else None
    return step_indices(r.t, zmp, sim_sole_poses(r), traj.schedule, valid)


def model_stability(d: GaitDynamics, traj: GaitTrajectory) -> StabilityReport:
    """Indices of the model ZMP (Newton-Euler) on the planned soles."""
    soles = {side: traj.T_world_sole(side) for side in ("left", "right")}
    return step_indices(d.t, d.zmp, soles, traj.schedule)


def zmp_rms_from_model(r: SimResult, d: GaitDynamics) -> float:
    """RMS distance [m] of the simulated contact ZMP from the model ZMP (interpolated to the
    simulation's times) over the walk, up to a fall."""
    model = np.stack([np.interp(r.t, d.t, d.zmp[:, i]) for i in range(2)], axis=1)
    walk = r.t <= r.t_fall if r.fell else np.ones(len(r.t), bool)  # never empty
    diff = r.zmp_contact[walk] - model[walk]
    return float(np.sqrt(np.mean(np.sum(diff**2, axis=1))))
