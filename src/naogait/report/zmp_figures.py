"""ZMP figures like the thesis's Figs. 7.3-7.5: ZMP path over the footprints; torques; margin."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from naogait.dynamics.gait_dynamics import GaitDynamics
from naogait.dynamics.margin import sole_corners
from naogait.gait.schedule import Footprint
from naogait.model import constants as c
from naogait.report.figures import new_figure
from naogait.spatial import rot_z


def draw_footprints(ax: Axes, footprints: tuple[Footprint, ...]) -> None:
    """Sole rectangles of every footprint, in mm, on a top view."""
    for fp in footprints:
        T = np.eye(4)
        T[:3, :3] = rot_z(fp.yaw)
        T[:3, 3] = (fp.x, fp.y, 0.0)
        corners = sole_corners(T[None], "left" if fp.side == "left" else "right")[0] * 1e3
        colour = "tab:blue" if fp.side == "left" else "tab:red"
        ax.add_patch(Polygon(corners, closed=True, fill=False, ec=colour, lw=0.8, alpha=0.7))


def zmp_path_axes(
    ax: Axes, footprints: tuple[Footprint, ...], paths: dict[str, np.ndarray], title: str
) -> None:
    """ZMP paths [m] (N, 2) over the footprints on ``ax``."""
    draw_footprints(ax, footprints)
    for k, (label, p) in enumerate(paths.items()):
        ax.plot(p[:, 0] * 1e3, p[:, 1] * 1e3, lw=1.0, color=f"C{k + 2}", label=label)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def zmp_figure(d: GaitDynamics, footprints: tuple[Footprint, ...], title: str) -> Figure:
    """Model ZMP and COM paths over the footprints, leg torques and the ZMP margin."""
    t, zmp, com, tau, margin = d.t, d.zmp, d.com, d.tau, d.margin
    fig = new_figure(13.0, 10.0)
    grid = fig.add_gridspec(3, 2)
    zmp_path_axes(
        fig.add_subplot(grid[0, :]),
        footprints,
        {"model ZMP": zmp, "COM (ground projection)": com[:, :2]},
        "ZMP path",
    )
    ax = fig.add_subplot(grid[1, 0])
    for side, col in (("left", 0), ("right", 1)):
        for k, name in enumerate(c.LEG_JOINTS[side]):
            ax.plot(
                t,
                tau[:, c.JOINT_INDEX[name]],
                f"C{k}",
                ls="-" if col == 0 else "--",
                lw=0.9,
                label=name,
            )
    ax.set_xlabel("t [s]")
    ax.set_ylabel("leg joint torque [N m]")
    ax.legend(fontsize=6, ncol=2)
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[1, 1])
    for side in ("left", "right"):
        for name in c.ARM_JOINTS[side] + (c.HEAD_JOINTS if side == "left" else ()):
            ax.plot(t, tau[:, c.JOINT_INDEX[name]], lw=0.8, label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("arm/head joint torque [N m]")
    ax.legend(fontsize=6, ncol=2)
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[2, :])
    ax.plot(t, margin * 1e3)
    ax.axhline(0.0, color="r", lw=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("ZMP margin [mm] (> 0 inside)")
    ax.grid(alpha=0.3)
    fig.suptitle(title)
    return fig
