"""Current figures like the thesis's Figs. 7.12-7.15: per leg over time, per step, per joint
and in total; of a real-robot log, beside naogait's estimate, or of simulated walks.

The simulated curves are *estimated motor currents from simulated torques*: each figure says
so, with the estimate's assumptions (:data:`ESTIMATE_NOTE`).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from naogait.model import constants as c
from naogait.report.figures import new_figure

#: What the simulated currents are, printed beside every figure that shows them.
ESTIMATE_NOTE = (
    "Simulated curves: estimated motor current from the simulated joint torques, "
    "I = |tau_motor| / k_t + I0 with tau_motor = tau / (N eta) when the motor drives the "
    "joint and tau eta / N when the joint back-drives it (gear ratio N from the V5 data; "
    "k_t = 6.8 mN m/A legs, 4.3 arms/head; eta = 0.8; I0 = 0.05/0.03 A: estimates, no "
    "torque constant is published). The robot's own walk has position servos without "
    "torque feedforward and NAOqi's feedback; the board's idle current is not included."
)


def currents_figure(
    t: np.ndarray,
    current: dict[str, np.ndarray],
    per_step: list[dict[str, float]],
    simulated: dict[str, float] | None = None,
) -> Figure:
    """A current log: per leg over time, per step and leg, per joint (measured beside the
    simulated estimate), and in total."""
    joints = [j for j in c.JOINT_NAMES if j in current]
    legs = [j for j in c.ALL_LEG_JOINTS if j in current]
    charge = {j: float(np.sum(current[j] * np.gradient(t))) for j in joints}
    fig = new_figure(12.0, 8.0)
    ax = fig.add_subplot(2, 2, 1)
    for side in ("L", "R"):
        total = sum((current[j] for j in legs if j.startswith(side)), np.zeros(len(t)))
        ax.plot(t, total, lw=0.8, label=f"{'left' if side == 'L' else 'right'} leg")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("current [A]")
    ax.legend()
    ax.set_title("leg currents (Figs. 7.12/7.13)", fontsize=9)
    ax = fig.add_subplot(2, 2, 2)
    if per_step:
        for side in ("left", "right"):
            ax.plot([d[side] for d in per_step], marker=".", label=side)
        ax.set_xlabel("step")
        ax.set_ylabel("charge [A s]")
        ax.legend()
    ax.set_title("charge per step", fontsize=9)
    ax = fig.add_subplot(2, 2, 3)
    x = np.arange(len(joints))
    ax.bar(x - 0.2, [charge[j] for j in joints], 0.4, label="measured")
    if simulated:
        ax.bar(
            x + 0.2,
            [simulated.get(j if j != "RHipYawPitch" else "LHipYawPitch", 0.0) for j in joints],
            0.4,
            label="estimated (simulation)",
        )
    ax.set_xticks(x, joints, rotation=90, fontsize=6)
    ax.set_ylabel("charge [A s]")
    ax.legend(fontsize=7)
    ax.set_title("per joint (Fig. 7.14)", fontsize=9)
    ax = fig.add_subplot(2, 2, 4)
    ax.bar(
        ["measured", *(["estimated"] if simulated else [])],
        [sum(charge.values()), *([sum(simulated.values())] if simulated else [])],
    )
    ax.set_ylabel("charge [A s]")
    ax.set_title("total (Fig. 7.15)", fontsize=9)
    if simulated:
        fig.text(0.01, 0.001, ESTIMATE_NOTE, fontsize=5, wrap=True, va="bottom")
    return fig
