"""``naogait robustness GAIT``: perturbed trials and push limits of a walk."""

from __future__ import annotations

import argparse
import sys

from naogait.cli.common import (
    add_gait_arg,
    add_sim_args,
    add_threads,
    output_dir,
    sim_config,
    to_json,
    write_dir,
)
from naogait.files import write_atomic
from naogait.pipeline import prepare
from naogait.robustness.perturbations import Perturbations, load_perturbations
from naogait.robustness.report import robustness


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("robustness", help="perturbed trials and push limits of a gait")
    add_gait_arg(p)
    p.add_argument("--trials", type=int, default=200, help="perturbed simulations (default 200)")
    p.add_argument("--seed", type=int, default=0, help="random seed of the perturbations")
    add_threads(p)
    p.add_argument(
        "--perturbations",
        metavar="TOML",
        help="switch off or re-range perturbation families (docs/robustness.md)",
    )
    p.add_argument("--no-pushes", action="store_true", help="skip the push-limit search")
    p.add_argument("--out", metavar="DIR", help="write robustness.json and robustness.png here")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    add_sim_args(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    pert = load_perturbations(args.perturbations) if args.perturbations else Perturbations()
    cfg = sim_config(args)
    out = output_dir(args.out) if args.out else None
    g = prepare(args.gait)
    rep = robustness(
        g,
        args.trials,
        args.seed,
        pert,
        cfg,
        args.threads,
        not args.no_pushes,
        lambda msg: print(f"naogait: {msg}", file=sys.stderr),
    )
    info = rep.summary()
    text = to_json(info)
    if out is not None:
        write_dir(out)
        write_atomic(out / "robustness.json", text)
        from naogait.report.figures import save
        from naogait.report.robustness_figures import robustness_figure

        save(robustness_figure([rep]), out / "robustness.png")
    if args.json:
        print(text)
        return 0
    lo, hi = rep.survival_ci95
    print(
        f"{g.name}: survived {rep.survived}/{rep.trials} perturbed trials "
        f"({100 * rep.survival_rate:.0f} %, 95 % CI {100 * lo:.0f}-{100 * hi:.0f} %); "
        f"failures: {rep.failures() or 'none'}"
    )
    if rep.pushes is not None:
        worst = rep.pushes.worst()
        print("largest survived push [N s]: " + ", ".join(f"{d} {v:.2f}" for d, v in worst.items()))
    return 0
