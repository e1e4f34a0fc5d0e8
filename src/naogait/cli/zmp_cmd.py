"""``naogait zmp GAIT``: model ZMP (Newton-Euler), joint torques and ZMP margin of a gait."""

from __future__ import annotations

import argparse

import numpy as np

from naogait.cli.common import add_gait_arg, to_json
from naogait.dynamics.gait_dynamics import gait_dynamics
from naogait.dynamics.summary import dynamics_summary
from naogait.gait.trajectory import DEFAULT_RATE
from naogait.pipeline import prepare


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("zmp", help="model ZMP, joint torques and ZMP margin of a gait")
    add_gait_arg(p)
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="sampling rate [Hz]")
    p.add_argument("--plot", metavar="PNG", help="write the ZMP/torque/margin figure")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    g = prepare(args.gait, args.rate)
    d = gait_dynamics(g.trajectory, g.joints)
    if args.plot:
        from naogait.report.figures import save
        from naogait.report.zmp_figures import zmp_figure

        save(
            zmp_figure(d, g.trajectory.footprints, f"{g.name}: model ZMP (Newton-Euler)"), args.plot
        )
    info = {"gait": g.name} | dynamics_summary(d)
    if args.json:
        print(to_json(info))
        return 0
    print(
        f"{g.name}: ZMP margin min {d.margin.min() * 1e3:.1f} mm, mean "
        f"{d.margin.mean() * 1e3:.1f} mm, outside the support polygon "
        f"{100 * np.mean(d.margin < 0):.1f} % of the time"
    )
    over = info["torque_over_limit"]
    print(f"joints over their torque limit: {', '.join(over) if over else 'none'}")  # type: ignore[arg-type]
    return 0
