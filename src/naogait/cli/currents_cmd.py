"""``naogait currents LOG.csv``: joint-current figures (Figs. 7.12-7.15) of a real-robot log,
optionally beside the simulated estimate of the gait that was played."""

from __future__ import annotations

import argparse

import numpy as np

from naogait.cli.common import to_json
from naogait.gait.presets import PRESETS
from naogait.model import constants as c
from naogait.sim.energy import read_current_log

LEGS = tuple(n for side in ("left", "right") for n in c.LEG_JOINTS[side])


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("currents", help="joint currents of a real-robot log (Figs. 7.12-7.15)")
    p.add_argument("log", help="CSV: time [s] and per joint its ElectricCurrent [A]")
    p.add_argument(
        "--gait",
        help=f"the gait played ({', '.join(PRESETS)} or .toml): per-step "
        "charges and the simulated estimate beside the measurement",
    )
    p.add_argument("--plot", metavar="PNG", help="write the figure")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(run=run)


def _charge(t: np.ndarray, i: np.ndarray, a: float, b: float) -> float:
    m = (t >= a) & (t < b)
    return float(np.sum(i[m] * np.gradient(t)[m])) if m.any() else 0.0


def run(args: argparse.Namespace) -> int:
    t, cur = read_current_log(args.log)
    joints = [j for j in c.JOINT_NAMES if j in cur]
    charge = {j: _charge(t, cur[j], -np.inf, np.inf) for j in joints}
    info: dict[str, object] = {
        "joints": joints,
        "charge_a_s": charge,
        "total_charge_a_s": float(sum(charge.values())),
    }
    sim_charge: dict[str, float] = {}
    steps: list[dict[str, float]] = []
    if args.gait:
        from naogait.gait.presets import load_gait
        from naogait.gait.schedule import build_schedule
        from naogait.gait.trajectory import generate
        from naogait.kinematics.joints import gait_joints
        from naogait.sim.playback import simulate

        params, _ = load_gait(args.gait)
        s = build_schedule(params)
        for k in range(params.ns):
            steps.append(
                {
                    side: sum(
                        _charge(t, cur[j], s.t_start[k], s.t_end[k])
                        for j in c.LEG_JOINTS[side]
                        if j in cur
                    )
                    for side in ("left", "right")
                }
            )
        r = simulate(gait_joints(generate(params)))
        sim_charge = dict(zip(r.energy.motors, r.energy.charge.tolist(), strict=True))
        info |= {"charge_per_step_a_s": steps, "simulated_charge_a_s": sim_charge}
    if args.plot:
        from naogait.report.figures import new_figure, save

        fig = new_figure(12.0, 8.0)
        ax = fig.add_subplot(2, 2, 1)
        for side in ("L", "R"):
            total = sum(cur[j] for j in LEGS if j.startswith(side) and j in cur)
            ax.plot(t, total, lw=0.8, label=f"{'left' if side == 'L' else 'right'} leg")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("current [A]")
        ax.legend()
        ax.set_title("leg currents (Figs. 7.12/7.13)", fontsize=9)
        ax = fig.add_subplot(2, 2, 2)
        if steps:
            for side in ("left", "right"):
                ax.plot([d[side] for d in steps], marker=".", label=side)
            ax.set_xlabel("step")
            ax.set_ylabel("charge [A s]")
            ax.legend()
        ax.set_title("charge per step", fontsize=9)
        ax = fig.add_subplot(2, 2, 3)
        x = np.arange(len(joints))
        ax.bar(x - 0.2, [charge[j] for j in joints], 0.4, label="measured")
        if sim_charge:
            ax.bar(
                x + 0.2,
                [sim_charge.get(j if j != "RHipYawPitch" else "LHipYawPitch", 0.0) for j in joints],
                0.4,
                label="simulated estimate",
            )
        ax.set_xticks(x, joints, rotation=90, fontsize=6)
        ax.set_ylabel("charge [A s]")
        ax.legend(fontsize=7)
        ax.set_title("per joint (Fig. 7.14)", fontsize=9)
        ax = fig.add_subplot(2, 2, 4)
        ax.bar(
            ["measured", *(["simulated"] if sim_charge else [])],
            [sum(charge.values()), *([sum(sim_charge.values())] if sim_charge else [])],
        )
        ax.set_ylabel("charge [A s]")
        ax.set_title("total (Fig. 7.15)", fontsize=9)
        save(fig, args.plot)
    if args.json:
        print(to_json(info))
    else:
        print(f"{len(joints)} joints, total charge {info['total_charge_a_s']:.2f} A s")
    return 0
