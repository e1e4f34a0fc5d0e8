"""Joint-angle figures like the thesis's Figs. 6.5-6.8 (angles with limits) and the coupled-IK
residual of Figs. 5.15/5.27."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.report.figures import new_figure


def joints_figure(jt: JointTrajectory, title: str = "") -> Figure:
    """Leg joints (both legs), arm joints, and the IK residual over time."""
    fig = new_figure(15.0, 13.0)
    groups = [
        list(c.LEG_JOINTS["left"]),
        list(c.LEG_JOINTS["right"]),
        list(c.ARM_JOINTS["left"]),
        list(c.ARM_JOINTS["right"]),
    ]
    grid = fig.add_gridspec(8, 4)
    for col, names in enumerate(groups):
        for row, name in enumerate(names):
            ax = fig.add_subplot(grid[row, col])
            j = c.JOINT_INDEX[name]
            ax.plot(jt.t, np.degrees(jt.q[:, j]), lw=1.2)
            for lim in (c.LOWER[j], c.UPPER[j]):
                ax.axhline(np.degrees(lim), color="r", lw=0.8, ls="--")
            ax.set_title(name, fontsize=8)
            ax.tick_params(labelsize=7)
            span = np.degrees(jt.q[:, j])
            pad = max(5.0, 0.2 * float(np.ptp(span)))
            lo, hi = float(span.min()) - pad, float(span.max()) + pad
            # show a limit when it is near the motion (within 30 deg), as Figs. 6.5-6.8 do
            lo = (
                min(lo, np.degrees(c.LOWER[j]) - 2)
                if span.min() - np.degrees(c.LOWER[j]) < 30
                else lo
            )
            hi = (
                max(hi, np.degrees(c.UPPER[j]) + 2)
                if np.degrees(c.UPPER[j]) - span.max() < 30
                else hi
            )
            ax.set_ylim(lo, hi)
            ax.grid(alpha=0.3)
            if row == len(names) - 1:
                ax.set_xlabel("t [s]", fontsize=7)
            if col == 0:
                ax.set_ylabel("deg", fontsize=7)
    ax = fig.add_subplot(grid[6:, 2:])
    mismatch = np.zeros(len(jt.t)) if jt.ik is None else jt.ik.hyp_mismatch
    ax.plot(jt.t, jt.ik_error**2, label="free-foot orientation error (5.5) [rad²]")
    ax.plot(jt.t, mismatch**2, label="12-DOF HipYawPitch mismatch² (5.2) [rad²]")
    ax.set_xlabel("t [s]")
    ax.set_yscale("symlog", linthresh=1e-8)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title("coupled IK (one HipYawPitch motor)", fontsize=9)
    ax = fig.add_subplot(grid[6:, :2])
    ax.plot(jt.t, np.degrees(jt.q[:, c.JOINT_INDEX["LHipYawPitch"]]), label="HipYawPitch (shared)")
    ax.plot(jt.t, np.degrees(mismatch), label="12-DOF mismatch")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("deg")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    if title:
        fig.suptitle(title)
    return fig
