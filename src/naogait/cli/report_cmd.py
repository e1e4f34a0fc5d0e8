"""``naogait report GAIT``: one gait's card (a self-contained HTML page): its figures,
parameters in words and units, ZMP paths, joints and torques against their limits, survival
and push limits, energy (:mod:`naogait.report.gait_page`)."""

from __future__ import annotations

import argparse
import sys

from naogait.cli.common import (
    add_force,
    add_seed,
    add_sim_args,
    add_threads,
    add_trials,
    check_trials,
    sim_config,
)
from naogait.cli.outputs import output_file
from naogait.report.defaults import DEFAULT_TRIALS


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("gait", help="preset or .toml gait file")
    p.add_argument(
        "--out", metavar="PAGE.html", help="the page to write (default GAIT-card.html here)"
    )
    add_threads(p)
    add_trials(p, DEFAULT_TRIALS, "")
    add_seed(p, "the perturbations")
    add_force(p)
    add_sim_args(p)


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from naogait.files import write_atomic
    from naogait.report.compare_html import gait_file

    check_trials(args.trials)
    name = Path(args.gait).stem if args.gait.endswith(".toml") else args.gait
    out = args.out or gait_file(f"{name}-card")
    page = output_file(out, args.force, "--out", (".html",), (args.gait,))
    from naogait.report.main_job import compare, gait_card

    c = compare(
        [args.gait],
        sim_config(args),
        args.threads,
        args.trials,
        not args.no_pushes,
        args.seed,
        progress=lambda msg: print(f"naogait: {msg}", file=sys.stderr),
    )
    write_atomic(page, gait_card(c))
    r = c.rows[0]
    fell = f"fell at {r['t_fall_s']:.2f} s" if r["fell"] else "walked"
    print(f"{c.runs[0].name}: {fell}, {float(r['speed_m_s']):.3f} m/s; card: {page}")  # type: ignore[arg-type]
    return 0
