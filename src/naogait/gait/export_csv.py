"""A sampled gait as CSV text: time, labels, pelvis and ankle poses (SI units)."""

from __future__ import annotations

import io

import numpy as np

from naogait.gait.trajectory import PHASES, STAGE_LABELS, GaitTrajectory

_COORDS = ("x", "y", "z", "lambda", "mu", "nu")


def gait_csv(traj: GaitTrajectory) -> str:
    """CSV with columns t [s], phase, stage, then pelvis/lfoot/rfoot x y z [m] and
    lambda mu nu [rad] (Bryant angles, R = Rx Ry Rz)."""
    header = ["t", "phase", "stage"] + [
        f"{who}_{k}" for who in ("pelvis", "lankle", "rankle") for k in _COORDS
    ]
    numbers = np.hstack([np.c_[tr.pos, tr.ang] for tr in (traj.pelvis, traj.lfoot, traj.rfoot)])
    out = io.StringIO()
    out.write(",".join(header) + "\n")
    for k in range(len(traj.t)):
        row = ",".join(f"{v:.9g}" for v in numbers[k])
        out.write(f"{traj.t[k]:.6f},{PHASES[traj.phase[k]]},{STAGE_LABELS[traj.stage[k]]},{row}\n")
    return out.getvalue()
