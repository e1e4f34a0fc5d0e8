"""``naogait zmp GAIT``: model ZMP (Newton-Euler), joint torques and ZMP margin of a gait."""

from __future__ import annotations

import argparse

import numpy as np

from naogait.cli.common import to_json
from naogait.cli.joints_cmd import joints_for
from naogait.dynamics.gait_dynamics import GaitDynamics, gait_dynamics
from naogait.gait.presets import PRESETS
from naogait.gait.trajectory import DEFAULT_RATE
from naogait.model import constants as c


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("zmp", help="model ZMP, joint torques and ZMP margin of a gait")
    p.add_argument("gait", help=f"preset ({', '.join(PRESETS)}) or .toml gait file")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="sampling rate [Hz]")
    p.add_argument("--plot", metavar="PNG", help="write the ZMP/torque/margin figure")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run)


def dynamics_summary(d: GaitDynamics) -> dict[str, object]:
    return {
        "samples": len(d.t),
        "zmp_margin_min_m": float(d.margin.min()),
        "zmp_margin_mean_m": float(d.margin.mean()),
        "zmp_outside_fraction": float(np.mean(d.margin < 0.0)),
        "zmp_forms_max_difference_m": float(np.abs(d.zmp - d.zmp_centroidal).max()),
        "peak_torque_n_m": {
            n: float(np.abs(d.tau[:, j]).max()) for j, n in enumerate(c.JOINT_NAMES)
        },
        "torque_over_limit": [
            n for j, n in enumerate(c.JOINT_NAMES) if np.abs(d.tau[:, j]).max() > c.MAX_TORQUE[j]
        ],
    }


def run(args: argparse.Namespace) -> int:
    traj, jt, name = joints_for(args.gait, args.rate, 0.0)
    d = gait_dynamics(traj, jt)
    if args.plot:
        from naogait.report.figures import save
        from naogait.report.zmp_figures import zmp_figure

        save(
            zmp_figure(
                d.t,
                d.zmp,
                d.com,
                d.tau,
                d.margin,
                traj.footprints,
                f"{name}: model ZMP (Newton-Euler)",
            ),
            args.plot,
        )
    info = {"gait": name} | dynamics_summary(d)
    if args.json:
        print(to_json(info))
        return 0
    print(
        f"{name}: ZMP margin min {d.margin.min() * 1e3:.1f} mm, mean "
        f"{d.margin.mean() * 1e3:.1f} mm, outside the support polygon "
        f"{100 * np.mean(d.margin < 0):.1f} % of the time"
    )
    over = info["torque_over_limit"]
    print(f"joints over their torque limit: {', '.join(over) if over else 'none'}")  # type: ignore[arg-type]
    return 0
