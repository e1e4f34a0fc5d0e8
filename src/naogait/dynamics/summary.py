"""Summary of a walk's model dynamics for reports and the command line (JSON-ready)."""

from __future__ import annotations

import numpy as np

from naogait.dynamics.gait_dynamics import GaitDynamics
from naogait.model import constants as c


def dynamics_summary(d: GaitDynamics) -> dict[str, object]:
    """ZMP margins, the two ZMP forms' agreement, peak torques and joints over their limit."""
    return {
        "samples": len(d.t),
        "zmp_margin_min_m": float(d.margin.min()),
        "zmp_margin_mean_m": float(d.margin.mean()),
        "zmp_outside_fraction": float(np.mean(d.margin < 0.0)),
        "zmp_forms_max_difference_m": float(np.abs(d.zmp - d.zmp_centroidal).max()),
        "peak_torque_n_m": {
            n: float(np.abs(d.tau[:, j]).max()) for j, n in enumerate(c.JOINT_NAMES)
        },
        "torque_over_limit": [
            n for j, n in enumerate(c.JOINT_NAMES) if np.abs(d.tau[:, j]).max() > c.MAX_TORQUE[j]
        ],
    }
