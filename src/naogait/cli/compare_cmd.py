"""``naogait compare [GAITS...]``: the main job (thesis chapter 7) with its HTML report."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from naogait.cli.common import (
    UsageError,
    add_force,
    add_json,
    add_sim_args,
    add_threads,
    add_trials,
    check_trials,
    output_dir,
    sim_config,
    to_json,
)
from naogait.cli.engine_args import DEFAULT_VELOCITY, add_engine_flags
from naogait.report.defaults import DEFAULT_GAITS, DEFAULT_TRIALS

if TYPE_CHECKING:
    from naogait.report.main_job import EngineEntry


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "gaits",
        nargs="*",
        default=list(DEFAULT_GAITS),
        help="presets or .toml files (default: the three gaits of chapter 7 and fast)",
    )
    p.add_argument("--out", default="report", help="report directory (default report/)")
    add_threads(p)
    add_trials(p, DEFAULT_TRIALS)
    add_engine_flags(
        p,
        "add the online walk engine's row (docs/engine.md), walking at --velocity",
        f"--engine: the command [m/s, m/s, deg/s] (default {DEFAULT_VELOCITY}, the thesis "
        "gaits' speed)",
    )
    add_json(p, "the comparison (table.json)")
    add_force(p)
    add_sim_args(p)


def _engine(args: argparse.Namespace) -> EngineEntry | None:
    """With --engine: its commands, parameters and name; one line for every misuse."""
    from naogait.cli.engine_args import engine_velocity

    if not args.engine:
        if args.velocity or args.engine_config:
            raise UsageError("compare: --velocity and --engine-config go with --engine")
        return None
    return engine_velocity(args, "compare")


def run(args: argparse.Namespace) -> int:
    from naogait.report.main_job import (
        compare,
        comparison_json,
        comparison_text,
        write_comparison,
    )

    check_trials(args.trials)
    engine = _engine(args)
    folder = output_dir(args.out, args.force, "--out")
    result = compare(
        args.gaits,
        sim_config(args),
        args.threads,
        args.trials,
        not args.no_pushes,
        progress=lambda msg: print(f"naogait: {msg}", file=sys.stderr),
        engine=engine,
    )
    write_comparison(result, folder)
    if args.json:
        print(to_json(comparison_json(result)))
        return 0
    print(comparison_text(result))
    print(f"report: {Path(args.out) / 'index.html'}")
    return 0
