"""``naogait compare [GAITS...]``: the main job (thesis chapter 7) with its HTML report."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from naogait.cli.common import (
    UsageError,
    add_sim_args,
    add_threads,
    output_dir,
    sim_config,
    to_json,
)
from naogait.report.compare import text_table
from naogait.report.main_job import DEFAULT_GAITS, DEFAULT_TRIALS, compare, write_comparison


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("compare", help="simulate and compare gaits; write report/index.html")
    p.add_argument(
        "gaits",
        nargs="*",
        default=list(DEFAULT_GAITS),
        help="presets or .toml files (default: the three gaits of chapter 7 and fast)",
    )
    p.add_argument("--out", default="report", help="report directory (default report/)")
    add_threads(p)
    p.add_argument(
        "--trials",
        type=int,
        default=DEFAULT_TRIALS,
        help=f"perturbed trials per gait (default {DEFAULT_TRIALS}; 0: no robustness)",
    )
    p.add_argument("--no-pushes", action="store_true", help="skip the push-limit search")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    add_sim_args(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    folder = output_dir(args.out)
    if args.trials < 0:
        raise UsageError("--trials must be >= 0 (0: no robustness trials)")
    result = compare(
        args.gaits,
        sim_config(args),
        args.threads,
        args.trials,
        not args.no_pushes,
        progress=lambda msg: print(f"naogait: {msg}", file=sys.stderr),
    )
    write_comparison(result, folder)
    if args.json:
        print(to_json({"rows": result.rows, "explanation": result.explanation}))
        return 0
    print(text_table(result.rows))
    print(result.explanation)
    print(f"report: {Path(args.out) / 'index.html'}")
    return 0
