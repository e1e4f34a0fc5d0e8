"""``naogait gait PRESET|FILE.toml``: sample a gait, plot it, export it, summarise it."""

from __future__ import annotations

import argparse
from dataclasses import fields

import numpy as np

from naogait.cli.common import to_json
from naogait.files import write_atomic
from naogait.gait import feasibility
from naogait.gait.export_csv import gait_csv
from naogait.gait.io import dump_gait
from naogait.gait.params import ANGLE_FIELDS, LENGTH_FIELDS, GaitParams, Staged
from naogait.gait.presets import PRESETS, load_gait
from naogait.gait.trajectory import DEFAULT_RATE, GaitTrajectory, generate


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("gait", help="sample a gait (preset or TOML file): plot, CSV, summary")
    p.add_argument("gait", help=f"preset ({', '.join(PRESETS)}) or path to a .toml gait file")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="sampling rate [Hz]")
    p.add_argument("--plot", metavar="PNG", help="write the figure (like thesis Figs. 2.7-2.12)")
    p.add_argument("--csv", metavar="FILE", help="write the sampled poses as CSV (SI units)")
    p.add_argument("--toml", metavar="FILE", help="write the gait back as a TOML file")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run)


def params_table(p: GaitParams) -> dict[str, object]:
    """Parameters in the thesis's units (mm, deg, s) for reports."""
    out: dict[str, object] = {}
    for f in fields(p):
        v = getattr(p, f.name)
        k = 1e3 if f.name in LENGTH_FIELDS else np.degrees(1.0) if f.name in ANGLE_FIELDS else 1.0
        if isinstance(v, Staged):
            out[f.name] = {
                s: float(x * k)
                for s, x in zip(("start", "cruise", "stop"), v.values(), strict=True)
            }
        elif isinstance(v, float):
            out[f.name] = float(v * k)
        else:
            out[f.name] = v
    return out


def summary(traj: GaitTrajectory, name: str) -> dict[str, object]:
    p = traj.params
    lengths = feasibility.leg_lengths(traj)
    return {
        "gait": name,
        "steps": p.ns,
        "duration_s": p.duration,
        "distance_m": p.distance,
        "mean_speed_m_s": p.distance / p.duration,
        "samples": len(traj.t),
        "footprints": [
            {"side": f.side, "x_m": f.x, "y_m": f.y, "t_s": f.t} for f in traj.footprints
        ],
        "max_leg_extension_m": float(max(v.max() for v in lengths.values())),
        "units": "parameters in mm, deg, s (thesis units)",
        "parameters": params_table(p),
    }


def run(args: argparse.Namespace) -> int:
    params, meta = load_gait(args.gait)
    traj = generate(params, args.rate)
    feasibility.check(traj)
    name = meta.get("name", args.gait)
    if args.plot:
        from naogait.report.figures import save
        from naogait.report.gait_figures import gait_figure

        save(gait_figure(traj, f"{name}: {meta.get('description', '')}"), args.plot)
    if args.csv:
        write_atomic(args.csv, gait_csv(traj))
    if args.toml:
        write_atomic(args.toml, dump_gait(params, name, meta.get("description", "")))
    info = summary(traj, name)
    if args.json:
        print(to_json(info))
    else:
        print(
            f"{name}: {params.ns} steps, {params.duration:.2f} s, "
            f"{params.distance * 1e3:.1f} mm walked "
            f"({1e3 * params.distance / params.duration:.1f} mm/s), {len(traj.t)} samples"
        )
        for what in ("plot", "csv", "toml"):
            if getattr(args, what):
                print(f"wrote {getattr(args, what)}")
    return 0
