"""``naogait analyze RECORDING.csv``: FSR ZMP, delta_k*/delta_w* and currents of a recording."""

from __future__ import annotations

import argparse

from naogait.cli.common import (
    add_force,
    add_json,
    add_sim_args,
    load_recording,
    output_file,
    sim_config,
    to_json,
)
from naogait.cli.outputs import PLOT_SUFFIXES


def add_arguments(a: argparse.ArgumentParser) -> None:
    a.add_argument("recording", help="CSV recorded by the exported script")
    a.add_argument(
        "--gait",
        help="the gait that was played: its steps are used and its simulated walk is overlaid",
    )
    a.add_argument("--plot", metavar="PNG", help="write the figure")
    add_json(a, "the analysis")
    add_force(a)
    add_sim_args(a)


def run(args: argparse.Namespace) -> int:
    from naogait.export.analyze import analyze

    if args.plot:
        output_file(args.plot, args.force, "--plot", PLOT_SUFFIXES, [args.recording])
    rec = load_recording(args.recording)
    played = None
    if args.gait:
        from naogait.pipeline import prepare

        played = prepare(args.gait)
    res = analyze(rec, schedule=played.trajectory.schedule if played else None)
    info = {
        "samples": len(res.t),
        "steps": len(res.swings),
        "delta_w_mm": {k: v * 1e3 for k, v in res.stability.delta_w.items()},
        "delta_k_mm": [s.delta_k * 1e3 for s in res.stability.steps],
        "charge_total_a_s": float(res.charge.sum()),
        "charge_per_step_a_s": res.charge_per_step.sum(axis=1),
    }
    if args.plot:
        from naogait.report.analysis_figures import analysis_figure
        from naogait.report.figures import save

        sim = None
        if played is not None:
            from naogait.sim.playback import simulate

            sim = simulate(played.joints, sim_config(args))
        save(analysis_figure(res, sim), args.plot)
    if args.json:
        print(to_json(info))
    else:
        dw = res.stability.delta_w
        print(
            f"{len(res.swings)} steps, delta_w* right {dw['right'] * 1e3:.1f} mm, left "
            f"{dw['left'] * 1e3:.1f} mm, total charge {res.charge.sum():.1f} A s"
        )
    return 0
