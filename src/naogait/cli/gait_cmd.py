"""``naogait gait PRESET|FILE.toml``: sample a gait or plan, plot it, export it, summarise it."""

from __future__ import annotations

import argparse

from naogait.cli.common import add_force, add_gait_arg, add_json, add_rate, output_file, to_json
from naogait.cli.outputs import PLOT_SUFFIXES


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_gait_arg(p)
    add_rate(p)
    p.add_argument("--plot", metavar="PNG", help="write the figure (like thesis Figs. 2.7-2.12)")
    p.add_argument("--csv", metavar="FILE", help="write the sampled poses as CSV (SI units)")
    p.add_argument("--toml", metavar="FILE", help="write the gait back as a TOML file")
    add_json(p, "the summary")
    add_force(p)


def run(args: argparse.Namespace) -> int:
    from naogait.files import write_atomic
    from naogait.gait.export_csv import gait_csv
    from naogait.gait.io import dump_gait
    from naogait.gait.summary import gait_summary
    from naogait.pipeline import prepare

    for flag, suffixes in (("plot", PLOT_SUFFIXES), ("csv", (".csv",)), ("toml", (".toml",))):
        if getattr(args, flag):
            output_file(getattr(args, flag), args.force, f"--{flag}", suffixes, [args.gait])
    g = prepare(args.gait, args.rate)
    traj, spec = g.trajectory, g.spec
    if args.plot:
        from naogait.report.figures import save
        from naogait.report.gait_figures import gait_figure

        save(gait_figure(traj, f"{spec.name}: {spec.description}"), args.plot)
    if args.csv:
        write_atomic(args.csv, gait_csv(traj))
    if args.toml:
        plan = spec.plan if spec.explicit_plan else None
        write_atomic(args.toml, dump_gait(spec.params, spec.name, spec.description, plan=plan))
    info = gait_summary(traj, spec.name)
    if args.json:
        print(to_json(info))
        return 0
    print(
        f"{spec.name}: {info['steps']} steps, {spec.plan.duration:.2f} s, "
        f"{float(info['distance_m']) * 1e3:.1f} mm walked "  # type: ignore[arg-type]
        f"({float(info['mean_speed_m_s']) * 1e3:.1f} mm/s), {len(traj.t)} samples"  # type: ignore[arg-type]
    )
    for what in ("plot", "csv", "toml"):
        if getattr(args, what):
            print(f"wrote {getattr(args, what)}")
    return 0
