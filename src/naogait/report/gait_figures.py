"""Figures of a gait like the thesis's Figs. 2.7-2.12: 3-D paths, pelvis and feet over time."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from naogait.gait.trajectory import GaitTrajectory
from naogait.report.figures import new_figure

_STAGE_COLOURS = ("#eeeeee", "#dde8f6", "#ffffff", "#f6e3dd", "#eeeeee")


def _stages(ax: Axes, traj: GaitTrajectory) -> None:
    """Shade the stages (before, start, cruise, stop, after) and mark step boundaries."""
    s = traj.schedule
    edges = [0.0, s.t_start[0], s.t_end[0], s.t_start[-1], s.t_end[-1], s.duration]
    for i in range(5):
        if edges[i + 1] > edges[i]:
            ax.axvspan(edges[i], edges[i + 1], color=_STAGE_COLOURS[i], zorder=0, lw=0)
    for t in s.t_end[:-1]:
        ax.axvline(t, color="0.75", lw=0.5, zorder=0)
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)


def gait_figure(traj: GaitTrajectory, title: str = "") -> Figure:
    """One figure: 3-D paths; pelvis position and angles; feet positions and angles."""
    fig = new_figure(13.0, 11.0)
    grid = fig.add_gridspec(3, 2)
    ax3 = fig.add_subplot(grid[0, 0], projection="3d")
    P, L, R = traj.pelvis.pos * 1e3, traj.lfoot.pos * 1e3, traj.rfoot.pos * 1e3
    ax3.plot(P[:, 0], P[:, 1], P[:, 2], label="pelvis O_P")
    ax3.plot(L[:, 0], L[:, 1], L[:, 2], label="left ankle")
    ax3.plot(R[:, 0], R[:, 1], R[:, 2], label="right ankle")
    for fp in traj.footprints:
        ax3.scatter([fp.x * 1e3], [fp.y * 1e3], [0.0], s=8, color="k")
    ax3.set_xlabel("x [mm]")
    ax3.set_ylabel("y [mm]")
    ax3.set_zlabel("z [mm]")
    ax3.set_title("paths (dots: footprints)")
    ax3.legend(fontsize=7)

    ax = fig.add_subplot(grid[0, 1])
    ax.plot(P[:, 0], P[:, 1], "C0", L[:, 0], L[:, 1], "C1", R[:, 0], R[:, 1], "C2")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("top view")
    ax.grid(alpha=0.3)

    t = traj.t
    panels = [
        (grid[1, 0], traj.pelvis.pos * 1e3, ("x", "y", "z"), "pelvis position [mm]"),
        (grid[1, 1], np.degrees(traj.pelvis.ang), ("λ", "μ", "ν"), "pelvis angles [deg]"),
    ]
    for spec, data, names, label in panels:
        ax = fig.add_subplot(spec)
        _stages(ax, traj)
        for k in range(3):
            ax.plot(t, data[:, k], label=names[k])
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    ax = fig.add_subplot(grid[2, 0])
    _stages(ax, traj)
    for k, name in enumerate("xyz"):
        ax.plot(t, L[:, k], f"C{k}", label=f"left {name}")
        ax.plot(t, R[:, k], f"C{k}--", label=f"right {name}")
    ax.set_ylabel("ankle positions [mm]")
    ax.legend(fontsize=7, ncol=2)
    ax = fig.add_subplot(grid[2, 1])
    _stages(ax, traj)
    for k, name in enumerate(("λ", "μ", "ν")):
        ax.plot(t, np.degrees(traj.lfoot.ang[:, k]), f"C{k}", label=f"left {name}")
        ax.plot(t, np.degrees(traj.rfoot.ang[:, k]), f"C{k}--", label=f"right {name}")
    ax.set_ylabel("foot angles [deg]")
    ax.legend(fontsize=7, ncol=2)
    if title:
        fig.suptitle(title)
    return fig
