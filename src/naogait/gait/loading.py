"""How the body weight is shared between the feet during a gait (the model's assumption).

In single support the standing foot carries everything. When both feet are down the split is
statically indeterminate; naogait assumes a cycloidal transfer from the old support foot to the
new one over each double support, from 1/2 at rest before the walk and back to 1/2 after it
(docs/dynamics.md). The model's per-foot centres of pressure and the simulation's torque
feedforward (docs/simulation.md) both use this share.
"""

from __future__ import annotations

import numpy as np

from naogait.gait import profiles
from naogait.gait.trajectory import PHASES, GaitTrajectory


def load_sharing(traj: GaitTrajectory) -> np.ndarray:
    """Weight share of the left foot per sample, in [0, 1], shape (N,)."""
    s, t = traj.schedule, traj.t
    left = np.where(traj.phase == PHASES.index("left"), 1.0, 0.0)
    support_left = np.array([sw == "right" for sw in s.swing], dtype=float)
    # (start, end, share at start, share at end) of every both-feet-down interval
    spans = [(0.0, float(s.t_lift[0]), 0.5, support_left[0])]
    for k in range(1, traj.params.ns):
        spans.append(
            (float(s.t_start[k]), float(s.t_lift[k]), support_left[k - 1], support_left[k])
        )
    spans.append((float(s.t_end[-1]), float(s.duration), support_left[-1], 0.5))
    for a, b, l0, l1 in spans:
        m = (t >= a) & ((t < b) | ((b >= s.duration) & (t <= b)))
        if b > a and m.any():
            left[m] = l0 + (l1 - l0) * profiles.cycloid((t[m] - a) / (b - a))[0]
    return left
