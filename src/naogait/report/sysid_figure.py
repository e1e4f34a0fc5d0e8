"""The identification figure: per fitted joint, the measured encoder angle beside the stand
model's with the fitted numbers (``naogait sysid --plot``)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure


def sysid_figure(fits: Sequence[Any]) -> Figure:
    """One panel per :class:`~naogait.sysid.fit.JointFit`: measured and simulated angle [deg]
    over the joint's segment, its residual in the title."""
    cols = min(3, len(fits))
    rows = math.ceil(len(fits) / cols)
    fig = Figure(figsize=(4.2 * cols, 2.6 * rows), layout="constrained")
    for k, f in enumerate(fits):
        ax = fig.add_subplot(rows, cols, k + 1)
        ax.plot(f.t, np.degrees(f.measured), lw=1.0, label="measured")
        ax.plot(f.t, np.degrees(f.simulated), lw=1.0, ls="--", label="simulated (fit)")
        ax.set_title(f"{f.joint}: RMS {math.degrees(f.rms):.3f} deg, "
                     f"{f.latency_ticks * 10} ms", fontsize=9)  # fmt: skip
        ax.set_xlabel("t [s]")
        ax.set_ylabel("angle [deg]")
        if k == 0:
            ax.legend(fontsize=8)
    return fig


def one_foot_figure(fits: Sequence[Any]) -> Figure:
    """One panel per :class:`~naogait.sysid.loaded.LoadedFit`: the measured sag [mrad]
    against the joint's load [N m] on one foot, and the fitted line (slope 1/kp)."""
    cols = min(5, len(fits))
    rows = math.ceil(len(fits) / cols)
    fig = Figure(figsize=(3.2 * cols, 2.8 * rows), layout="constrained")
    for k, f in enumerate(fits):
        ax = fig.add_subplot(rows, cols, k + 1)
        ax.plot(f.torque, f.sag * 1e3, ".", ms=1.0, alpha=0.4, label="measured")
        order = np.argsort(f.torque)
        ax.plot(f.torque[order], f.predicted[order] * 1e3, lw=1.0, label="fit")
        flag = "" if f.trusted else " (not linear)"
        ax.set_title(f"{f.joint}: kp {f.kp:.0f}{flag}", fontsize=9)
        ax.set_xlabel("load [N m]")
        ax.set_ylabel("sag [mrad]")
        if k == 0:
            ax.legend(fontsize=8)
    return fig


__all__ = ["one_foot_figure", "sysid_figure"]
