"""``naogait sensitivity``: rank the chapter-7 candidate parameters by their effect on the
simulated delta_w* (one at a time, and in pairs)."""

from __future__ import annotations

import argparse

from naogait.cli.common import add_json, add_sim_args, add_threads, sim_config, to_json


def add_arguments(s: argparse.ArgumentParser) -> None:
    s.add_argument("--gait", default="double-support", help="base gait (preset or .toml)")
    add_threads(s)
    s.add_argument("--plot", metavar="PNG", help="write the ranking figure")
    s.add_argument("--no-pairs", action="store_true", help="one at a time only")
    add_json(s, "the result")
    add_sim_args(s)


def run(args: argparse.Namespace) -> int:
    from naogait.optimize.sensitivity import sensitivity
    from naogait.pipeline import resolve

    base = resolve(args.gait).params
    res = sensitivity(base, threads=args.threads, pairs=not args.no_pairs, cfg=sim_config(args))
    ranking = res.ranking()
    if args.plot:
        from naogait.report.figures import save
        from naogait.report.optimize_figures import sensitivity_figure

        save(sensitivity_figure(res), args.plot)
    info = {
        "base_fell": res.base.fell,
        "base_objective_mm": None if res.base.fell else res.base.objective,
        "ranking": ranking,
        "pairs": {f"{a}+{b}": [e.objective for e in ev] for (a, b), ev in res.pairs.items()},
    }
    if args.json:
        print(to_json(info))
    else:
        if res.base.fell:
            print(
                "base gait falls in simulation: it has no delta_w*; each candidate's effect is "
                "measured on the fall penalty (docs/optimization.md)"
            )
        else:
            print(f"base delta_w* (mean of feet): {res.base.objective:.1f} mm")
        for name, v in ranking:
            print(f"  {name:10s} {v:7.2f} mm")
    return 0
