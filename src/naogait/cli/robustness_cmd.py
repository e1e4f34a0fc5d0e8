"""``naogait robustness GAIT``: perturbed trials and push limits of a walk."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from naogait.cli.common import (
    add_force,
    add_json,
    add_seed,
    add_sim_args,
    add_threads,
    interrupted,
    output_dir,
    sim_config,
    to_json,
)
from naogait.cli.engine_args import add_engine_args, engine_setup
from naogait.cli.outputs import new_dir

if TYPE_CHECKING:
    from naogait.robustness.perturbations import Perturbations
    from naogait.robustness.report import RobustnessReport
    from naogait.sim.config import SimConfig

TRIALS_FILE = "trials.jsonl"


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_engine_args(p, "preset or a .toml gait or plan file (or --engine: 10-s walks)")
    p.add_argument("--trials", type=int, default=200, help="perturbed simulations (default 200)")
    add_seed(p, "the perturbations")
    add_threads(p)
    p.add_argument(
        "--perturbations",
        metavar="TOML",
        help="switch off or re-range perturbation families (docs/robustness.md)",
    )
    p.add_argument("--no-pushes", action="store_true", help="skip the push-limit search")
    p.add_argument(
        "--out",
        metavar="DIR",
        help=f"write robustness.json, robustness.png and the finished trials ({TRIALS_FILE}: "
        "an interrupted run resumes from them) here",
    )
    add_json(p, "the result")
    add_force(p)
    add_sim_args(p)


def run(args: argparse.Namespace) -> int:
    from naogait.robustness.perturbations import Perturbations, load_perturbations

    pert = load_perturbations(args.perturbations) if args.perturbations else Perturbations()
    eng = engine_setup(args, "robustness")
    cfg = sim_config(args)
    out = None
    if args.out:
        resume = eng is None and (Path(args.out) / TRIALS_FILE).exists()
        out = output_dir(args.out, args.force or resume, "--out")
    if out is None:
        return _report(args, _measure(args, eng, pert, cfg, None), cfg)
    with new_dir(out):
        return _report(args, _measure(args, eng, pert, cfg, out), cfg, out)


def _measure(
    args: argparse.Namespace,
    eng: tuple[Any, Any, str] | None,
    pert: Perturbations,
    cfg: SimConfig,
    out: Path | None,
) -> RobustnessReport:
    """The trials and push limits of the GAIT (resumable from --out) or of the engine."""
    log = lambda msg: print(f"naogait: {msg}", file=sys.stderr)  # noqa: E731
    if eng is not None:
        from naogait.engine.evaluate import engine_robustness

        commands, params, name = eng
        return engine_robustness(
            commands, args.trials, args.seed, pert, params, cfg, args.threads,
            not args.no_pushes, log, name,
        )  # fmt: skip
    from naogait.pipeline import prepare
    from naogait.robustness.report import robustness

    keep = out / TRIALS_FILE if out is not None else None
    g = prepare(args.gait)
    try:
        return robustness(
            g, args.trials, args.seed, pert, cfg, args.threads, not args.no_pushes, log, keep
        )
    except KeyboardInterrupt as exc:
        raise interrupted(exc, keep, "perturbed trials") from None


def _report(
    args: argparse.Namespace, rep: RobustnessReport, cfg: SimConfig, out: Path | None = None
) -> int:
    from naogait.files import write_atomic
    from naogait.sim.summary import run_label

    info = rep.summary() | run_label(cfg, "engine" if args.engine else "")
    text = to_json(info)
    if out is not None:
        write_atomic(out / "robustness.json", text)
        from naogait.report.figures import save
        from naogait.report.robustness_figures import robustness_figure

        save(robustness_figure([rep]), out / "robustness.png")
    if args.json:
        print(text)
        return 0
    lo, hi = rep.survival_ci95
    print(
        f"{rep.name}: survived {rep.survived}/{rep.trials} perturbed trials "
        f"({100 * rep.survival_rate:.0f} %, 95 % CI {100 * lo:.0f}-{100 * hi:.0f} %); "
        f"failures: {_failures(rep.failures())}"
    )
    if rep.pushes is not None:
        worst = rep.pushes.worst()
        print("largest survived push [N s]: " + ", ".join(f"{d} {v:.2f}" for d, v in worst.items()))
    return 0


def _failures(counts: dict[str, int]) -> str:
    """``{"fell forward": 3, ...}`` as people read it: "3 fell forward, 1 fell left"."""
    return ", ".join(f"{n} {cause}" for cause, n in counts.items()) or "none"
