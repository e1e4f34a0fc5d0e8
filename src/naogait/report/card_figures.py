"""The figures of a gait card (:mod:`naogait.report.gait_page`): footprints and ZMP paths,
the leg joints with their limits, the leg motors' planned torques with their servo limits,
and the estimated currents and charge. Angles in degrees, torques in N m, times in s."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from naogait.dynamics.servo_load import motor_torques, servo_arrays
from naogait.model import constants as c
from naogait.pipeline import GaitRun
from naogait.report.figures import new_figure
from naogait.sim.config import SimConfig

#: The leg motors (RHipYawPitch is LHipYawPitch's: one motor), left then right.
LEG_MOTORS: tuple[str, ...] = tuple(n for n in c.MOTOR_NAMES if n in set(c.ALL_LEG_JOINTS))


def zmp_card_figure(g: GaitRun) -> Figure:
    """The planned footprints with the model ZMP and the simulated contact ZMP."""
    from naogait.report.zmp_figures import zmp_path_axes

    fig = new_figure(11.0, 3.4)
    zmp_path_axes(
        fig.add_subplot(1, 1, 1),
        g.traj.footprints,
        {"model ZMP": g.dynamics.zmp, "simulated ZMP (contacts)": g.sim.zmp_contact},
        f"{g.name}: ZMP paths over the footprints",
    )
    return fig


def _grid(names: tuple[str, ...]) -> tuple[Figure, list]:  # type: ignore[type-arg]
    """A 11 x 3.6-inch figure of 6 panels a row, laid out once by hand (the constrained layout
    of 12 panels took 0.45 s of the 1.1 s a figure)."""
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(11.0, 3.6), dpi=100)
    cols = 6
    rows = -(-len(names) // cols)
    axes = [fig.add_subplot(rows, cols, k + 1) for k in range(len(names))]
    fig.subplots_adjust(left=0.04, right=0.99, bottom=0.08, top=0.84, wspace=0.38, hspace=0.5)
    return fig, axes


def legs_figure(g: GaitRun) -> Figure:
    """The 12 leg joints, planned and simulated [deg], with the joint limits (dashed red)
    where the motion comes within 30 deg of them."""
    jt, r = g.joints, g.sim
    names = tuple(c.LEG_JOINTS["left"]) + tuple(c.LEG_JOINTS["right"])
    fig, axes = _grid(names)
    for ax, name in zip(axes, names, strict=True):
        j = c.JOINT_INDEX[name]
        plan, sim = np.degrees(jt.q[:, j]), np.degrees(r.q[:, j])
        ax.plot(jt.t, plan, lw=1.0, label="planned")
        ax.plot(r.t, sim, lw=0.8, ls="--", label="simulated")
        for lim in (np.degrees(c.LOWER[j]), np.degrees(c.UPPER[j])):
            if min(abs(lim - plan.min()), abs(lim - plan.max())) < 30.0:
                ax.axhline(lim, color="r", lw=1.4, ls="--")
        ax.set_title(name, fontsize=7)
        ax.tick_params(labelsize=6)
    fig.axes[0].legend(fontsize=5)
    fig.suptitle("leg joints [deg] over time [s]; dashed red: joint limits", fontsize=9)
    return fig


def torques_figure(g: GaitRun, cfg: SimConfig | None = None) -> Figure:
    """The leg motors' planned torques [N m] (Newton-Euler on the planned motion, the servo
    feedforward) against each servo's limit (dashed red, +-)."""
    servo = (cfg or SimConfig()).servo
    tau = motor_torques(g.joints, *servo_arrays(servo))
    fig, axes = _grid(LEG_MOTORS)
    for ax, name in zip(axes, LEG_MOTORS, strict=True):
        k = c.MOTOR_NAMES.index(name)
        limit = servo.joint_torque_limit(name)
        ax.plot(g.joints.t, tau[:, k], lw=1.0)
        ax.axhline(limit, color="r", lw=1.4, ls="--")
        ax.axhline(-limit, color="r", lw=1.4, ls="--")
        peak = float(np.abs(tau[:, k]).max())
        ax.set_title(f"{name} (peak {peak:.2f}/{limit:.2f})", fontsize=6)
        ax.tick_params(labelsize=6)
    fig.suptitle("planned motor torque [N m] over time [s]; dashed red: servo limit", fontsize=9)
    return fig


def energy_card_figure(g: GaitRun) -> Figure:
    """Estimated current of each leg over time [A] and charge per leg motor [A s]."""
    e, t = g.sim.energy, g.sim.t
    fig = new_figure(11.0, 3.0)
    ax = fig.add_subplot(1, 2, 1)
    for side, label in (("L", "left leg"), ("R", "right leg")):
        legs = [k for k, n in enumerate(e.motors) if n.startswith(side) and n in LEG_MOTORS]
        cur = e.current[:, legs].sum(axis=1)
        ax.plot(t[: len(cur)], cur, lw=0.8, label=label)
    ax.set_xlabel("t [s]", fontsize=8)
    ax.set_ylabel("estimated current [A]", fontsize=8)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax = fig.add_subplot(1, 2, 2)
    legs = [k for k, n in enumerate(e.motors) if n in LEG_MOTORS]
    ax.bar(np.arange(len(legs)), e.charge[legs])
    ax.set_xticks(np.arange(len(legs)), [e.motors[k] for k in legs], rotation=90, fontsize=6)
    ax.set_ylabel("charge [A s]", fontsize=8)
    return fig


__all__ = ["LEG_MOTORS", "energy_card_figure", "legs_figure", "torques_figure", "zmp_card_figure"]
