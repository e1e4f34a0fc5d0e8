"""Simulation figures: FSR forces (Figs. 6.11-6.14), ZMP paths, estimated currents."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from naogait.gait.schedule import Footprint
from naogait.model import constants as c
from naogait.report.figures import new_figure
from naogait.report.zmp_figures import zmp_path_axes
from naogait.sim.result import SimResult


def sim_figure(
    r: SimResult, footprints: tuple[Footprint, ...], title: str, model_zmp: np.ndarray | None = None
) -> Figure:
    fig = new_figure(13.0, 12.0)
    grid = fig.add_gridspec(4, 2)
    names = c.FSR_NAMES["left"] + c.FSR_NAMES["right"]
    for k, side in enumerate(("left", "right")):
        ax = fig.add_subplot(grid[0, k])
        for j in range(4):
            ax.plot(r.t, r.fsr[:, 4 * k + j], lw=0.8, label=names[4 * k + j])
        ax.axhline(25.0, color="r", lw=0.6, ls="--")
        ax.set_title(f"{side} foot FSR (clipped at 25 N)", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("N")
        ax.legend(fontsize=7, ncol=2)
        ax.grid(alpha=0.3)
    paths = {"ZMP (contacts)": r.zmp_contact, "ZMP (FSR)": r.zmp_fsr}
    if model_zmp is not None:
        paths["model ZMP"] = model_zmp
    zmp_path_axes(fig.add_subplot(grid[1, :]), footprints, paths, "ZMP paths")
    ax = fig.add_subplot(grid[2, 0])
    ax.plot(r.t, np.degrees(r.torso_tilt))
    if r.fell:
        ax.axvline(r.t_fall, color="r", label=f"fall at {r.t_fall:.2f} s")
        ax.legend(fontsize=8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("torso tilt [deg]")
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[2, 1])
    ax.plot(r.torso_pos[:, 0] * 1e3, r.torso_pos[:, 1] * 1e3)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("torso path (straight line: y = 0)", fontsize=9)
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[3, 0])
    for j, name in enumerate(r.energy.motors):
        if name[1:] in ("HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll"):
            ax.plot(r.t[: len(r.energy.current)], r.energy.current[:, j], lw=0.7, label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("estimated current [A]")
    ax.legend(fontsize=6, ncol=2)
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[3, 1])
    ax.bar(range(len(r.energy.motors)), r.energy.charge)
    ax.set_xticks(range(len(r.energy.motors)), r.energy.motors, rotation=90, fontsize=6)
    ax.set_ylabel("charge [A s]")
    ax.grid(alpha=0.3, axis="y")
    fig.suptitle(title)
    return fig
