"""``naogait pushes GAIT``: the push benchmark of a walk against its capturability bounds."""

from __future__ import annotations

import argparse
import sys

from naogait.cli.common import (
    UsageError,
    add_force,
    add_json,
    add_sim_args,
    add_threads,
    output_dir,
    sim_config,
    to_json,
)
from naogait.cli.engine_args import add_engine_args, engine_setup
from naogait.cli.outputs import new_dir


def _names(text: str, valid: tuple[str, ...], what: str) -> tuple[str, ...]:
    names = tuple(x.strip() for x in text.split(",") if x.strip())
    bad = [x for x in names if x not in valid]
    if bad or not names:
        raise UsageError(f"{what} {bad[0] if bad else text!r}: valid are {', '.join(valid)}")
    return names


def add_arguments(p: argparse.ArgumentParser) -> None:
    from naogait.pushes.benchmark import BENCHMARK_PHASES, DIRECTIONS, DURATION, PHASES

    add_engine_args(p, "preset or a .toml gait or plan file (or --engine)")
    p.add_argument(
        "--phases",
        default=",".join(BENCHMARK_PHASES),
        help=f"comma-separated phases of the middle step (default all: {', '.join(PHASES)})",
    )
    p.add_argument(
        "--directions",
        default=",".join(DIRECTIONS),
        help="comma-separated push directions in the heading frame (default all 8)",
    )
    p.add_argument(
        "--duration", type=float, default=DURATION, help=f"push duration [s] (default {DURATION})"
    )
    add_threads(p)
    p.add_argument("--out", metavar="DIR", help="write pushes.json and pushes.png here")
    add_json(p, "the result")
    add_force(p)
    add_sim_args(p)


def run(args: argparse.Namespace) -> int:
    from naogait.pipeline import prepare
    from naogait.pushes.benchmark import DIRECTIONS, PHASES, benchmark, check_duration

    phases = _names(args.phases, tuple(PHASES), "--phases: unknown phase")
    dirs = _names(args.directions, tuple(DIRECTIONS), "--directions: unknown direction")
    check_duration(args.duration)
    eng = engine_setup(args, "pushes")
    cfg = sim_config(args)
    out = output_dir(args.out, args.force, "--out") if args.out else None
    report = lambda msg: print(f"naogait: {msg}", file=sys.stderr)  # noqa: E731
    directions = {d: DIRECTIONS[d] for d in dirs}
    if eng is not None:
        from naogait.engine.pushes import engine_pushes

        commands, params, name = eng
        b = engine_pushes(
            commands, params, cfg, phases, directions, args.duration, args.threads, report, name
        )
    else:
        g = prepare(args.gait)
        b = benchmark(g, cfg, phases, directions, args.duration, args.threads, report)
    from naogait.sim.summary import run_label

    text = to_json(b.summary() | run_label(cfg, "engine" if eng is not None else ""))
    if out is not None:
        from naogait.files import write_atomic
        from naogait.report.figures import save
        from naogait.report.push_figures import push_figure

        with new_dir(out):
            write_atomic(out / "pushes.json", text)
            save(push_figure(b), out / "pushes.png")
    if args.json:
        print(text)
        return 0
    print(f"{b.gait} ({b.run}): largest survived push [N s] (LIPM bound, any number of steps)")
    width = max(len(d) for d in dirs)
    print(" " * (width + 2) + "  ".join(f"{ph:>20}" for ph in phases))
    for d in dirs:
        cells = [f"{b.limits[d][ph]:9.2f} ({b.bounds_by_phase[ph][d]['N']:5.2f})" for ph in phases]
        print(f"{d:<{width}}  " + "  ".join(f"{c:>20}" for c in cells))
    wd, wp, wv = b.weakest()
    print(f"weakest: {wd} during {wp.replace('_', ' ')}, {wv:.2f} N s")
    return 0
