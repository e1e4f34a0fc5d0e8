"""Stick figures of a walk from the forward model (like the thesis's Figs. 2.13, 5.10-5.14)."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes

from naogait.dynamics.newton_euler import body_motion
from naogait.dynamics.rooted_tree import rooted_tree
from naogait.gait.trajectory import GaitTrajectory
from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.model import fk, tree


def body_points(
    traj: GaitTrajectory, jt: JointTrajectory, idx: np.ndarray
) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """World positions of every body origin (K, B, 3) at samples idx (names in the order of
    :data:`naogait.model.tree.BODIES`), and the (parent, child) edges to draw."""
    names = [b.name for b in tree.BODIES]
    edges = [(names.index(b.parent), names.index(b.name)) for b in tree.BODIES if b.parent]
    soles = {side: traj.T_world_sole(side)[idx] for side in ("left", "right")}
    pts = np.empty((len(idx), len(names), 3))
    z = np.zeros((1, c.N_JOINTS))
    for n, k in enumerate(idx):
        side: c.Side = "left" if jt.support_left[k] else "right"
        tr = rooted_tree(side)
        T = soles[side][n : n + 1] @ fk.T_SOLE_ANKLE
        m = body_motion(tr, T, jt.q[k : k + 1], z, z)
        for b, name in enumerate(tr.bodies):
            pts[n, names.index(name)] = m.p[b, :, 0]
    return pts, edges


def draw_sticks(
    ax_side: Axes, ax_front: Axes, traj: GaitTrajectory, jt: JointTrajectory, count: int = 12
) -> None:
    """Sagittal (x-z) and frontal (y-z) stick figures at ``count`` instants."""
    idx = np.linspace(0, len(jt.t) - 1, count).astype(int)
    pts, edges = body_points(traj, jt, idx)
    colours = np.linspace(0.2, 0.9, len(idx))
    for k, p in enumerate(pts):
        for a, b in edges:
            ax_side.plot(p[[a, b], 0] * 1e3, p[[a, b], 2] * 1e3, color=str(1 - colours[k]), lw=1.0)
            ax_front.plot(p[[a, b], 1] * 1e3, p[[a, b], 2] * 1e3, color=str(1 - colours[k]), lw=1.0)
    for ax, lab in ((ax_side, "x [mm]"), (ax_front, "y [mm]")):
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel(lab)
        ax.set_ylabel("z [mm]")
        ax.grid(alpha=0.3)
    ax_side.set_title("posture sequence, side view", fontsize=9)
    ax_front.set_title("front view", fontsize=9)
