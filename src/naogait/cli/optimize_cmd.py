"""``naogait optimize`` and ``naogait sensitivity``: chapter 7's optimisation, and more."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from naogait.cli.common import (
    UsageError,
    add_force,
    add_json,
    add_seed,
    add_sim_args,
    add_threads,
    interrupted,
    output_dir,
    sim_config,
    to_json,
    write_dir,
)
from naogait.cli.outputs import new_dir
from naogait.errors import ParameterError
from naogait.files import write_atomic
from naogait.gait.io import dump_gait
from naogait.gait.params import GaitParams
from naogait.optimize.executors import BACKENDS
from naogait.optimize.measure import TrialSet
from naogait.optimize.objective import check_names
from naogait.optimize.objectives import OBJECTIVES, objectives
from naogait.optimize.pareto import METHODS
from naogait.optimize.search import search
from naogait.optimize.space import DEFAULT_BOUNDS, SPEED_SEARCH, bounds_for
from naogait.optimize.thesis_method import thesis_optimisation
from naogait.pipeline import resolve


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--gait", default="double-support", help="base gait (preset or .toml)")
    p.add_argument(
        "--method",
        choices=("paraboloid", "de", *METHODS),
        default="paraboloid",
        help="paraboloid: the thesis's 7-point fit; de: differential evolution; nsga2, tpe, "
        "cmaes: optuna's samplers (multi-objective and constrained, docs/optimization.md)",
    )
    p.add_argument(
        "--params",
        default=None,
        help="comma-separated gait parameters (paraboloid: two, default the chapter-7 W1, W2 "
        f"= dy_p,dz_f; nsga2/tpe/cmaes default {','.join(SPEED_SEARCH)}); default bounds "
        f"exist for {', '.join(DEFAULT_BOUNDS)}",
    )
    p.add_argument(
        "--bounds",
        default=None,
        help="de: low:high per parameter in thesis units, comma-separated (e.g. 30:60,15:30)",
    )
    p.add_argument("--budget", type=int, default=None, help="simulated walks (de; default 30)")
    add_seed(p, "de, nsga2/tpe/cmaes and the trials' draws")
    p.add_argument(
        "--objective",
        default=None,
        help=f"what to optimise, comma-separated for nsga2/tpe: {', '.join(OBJECTIVES)} "
        "(default delta_w; nsga2/tpe: speed,delta_w,cost_of_transport; cmaes: delta_w); robust "
        "and survival "
        "simulate --trials perturbed draws per point, the same draws for every point",
    )
    p.add_argument(
        "--constraint",
        action="append",
        default=[],
        metavar="NAME>=X",
        help="nsga2/tpe/cmaes: a bound on an objective's value, e.g. survival>=0.8 (repeatable)",
    )
    p.add_argument("--batch", type=int, default=None, help="nsga2/tpe/cmaes: walks per batch (16)")
    p.add_argument(
        "--backend",
        choices=BACKENDS,
        default="local",
        help="where the walks run: local threads, or a Ray cluster (naogait[ray])",
    )
    p.add_argument("--address", default=None, help="--backend ray: the cluster (default: local)")
    p.add_argument(
        "--trials",
        type=int,
        default=None,
        help="perturbed trials per point of a robust objective (default 8)",
    )
    add_threads(p)
    p.add_argument(
        "--out",
        default="optimize",
        help="output directory: new, empty, or an earlier search's (it resumes there)",
    )
    add_json(p, "the result")
    add_force(p)
    add_sim_args(p)


def _bounds(text: str | None, names: tuple[str, ...]) -> list[tuple[float, float]]:
    if not text:
        return bounds_for(names)
    out = []
    for item in text.split(","):
        lo, sep, hi = item.partition(":")
        try:
            pair = (float(lo), float(hi))
        except ValueError:
            raise UsageError(f"--bounds expects low:high pairs, got {item!r}") from None
        if not sep:
            raise UsageError(f"--bounds expects low:high pairs, got {item!r}")
        out.append(pair)
    return bounds_for(names, out)


def _names(text: str) -> tuple[str, ...]:
    return check_names(tuple(n.strip() for n in text.split(",") if n.strip()))


def run(args: argparse.Namespace) -> int:
    base = resolve(args.gait).params
    out = output_dir(args.out, args.force or (Path(args.out) / "results.jsonl").exists(), "--out")
    with new_dir(out):
        if args.method in METHODS:
            from naogait.cli.optimize_pareto import run_pareto

            return run_pareto(args, base)
        return _run_single(args, base, out)


def _run_single(args: argparse.Namespace, base: GaitParams, out: Path) -> int:
    for opt in ("constraint", "batch", "address"):
        if getattr(args, opt):
            raise UsageError(f"--{opt} is for --method nsga2, tpe or cmaes")
    if args.backend != "local":
        raise UsageError("--backend is for --method nsga2, tpe or cmaes")
    names = _names(args.params or "dy_p,dz_f")
    if args.objective and "," in args.objective:
        raise UsageError(f"--method {args.method} optimises one objective; use nsga2 for several")
    (objective,) = objectives([args.objective or "delta_w"])
    if args.trials is not None and not objective.needs_trials:
        raise UsageError(f"--trials is for the robust objectives, not {objective.name}")
    trials = (
        TrialSet(8 if args.trials is None else args.trials, args.seed)
        if objective.needs_trials
        else None
    )
    cfg = sim_config(args)
    if args.method == "paraboloid":
        if len(names) != 2:
            raise UsageError("--method paraboloid needs exactly two --params")
        for opt in ("bounds", "budget"):
            if getattr(args, opt) is not None:
                raise UsageError(
                    f"--{opt} is for --method de; the paraboloid uses Table 7.2's points"
                )
        res = thesis_optimisation(
            base,
            (names[0], names[1]),
            threads=args.threads,
            cfg=cfg,
            objective=objective.name,
            trials=trials,
        )
        best_k = int(np.argmin([e.objective for e in res.evaluations]))
        fitted_better = res.optimum_evaluation.objective <= res.evaluations[best_k].objective
        best = res.optimum if fitted_better else res.gaits[best_k]
        best_eval = res.optimum_evaluation if fitted_better else res.evaluations[best_k]
        info: dict[str, object] = {
            "method": "paraboloid",
            "params": names,
            "objective": objective.name,
            "loss_unit": objective.unit,
            "points": res.points,
            "losses": [e.objective for e in res.evaluations],
            "b": res.fit.b,
            "f_eps": res.fit.f_eps,
            "fitted_optimum": res.fit.optimum,
            "fitted_optimum_loss": res.optimum_evaluation.objective,
            "fitted_optimum_fell": res.optimum_evaluation.fell,
            "best_evaluated_point": res.points[best_k],
            "best_evaluated_loss": res.evaluations[best_k].objective,
            "written": "fitted optimum" if fitted_better else "best evaluated point",
        }
    else:
        budget = 30 if args.budget is None else args.budget
        bounds = _bounds(args.bounds, names)
        write_dir(out)
        try:
            sr = search(
                base,
                names,
                bounds,
                budget,
                args.threads,
                out / "results.jsonl",
                args.seed,
                cfg=cfg,
                objective=objective.name,
                trials=trials,
            )
        except KeyboardInterrupt as exc:
            raise interrupted(exc, out / "results.jsonl", "simulated walks") from None
        best, best_eval = sr.best_params, sr.best
        info = {
            "method": "de",
            "params": names,
            "objective": objective.name,
            "loss_unit": objective.unit,
            "best_x": sr.best_x,
            "best_loss": sr.best.objective,
            "simulated": sr.evaluations,
            "written": "best evaluated point",
        }
    if best_eval.fell:
        raise ParameterError(
            "--gait",
            args.gait,
            "every evaluated gait fell (or could not be generated): no best gait written",
        )
    write_dir(out)
    write_atomic(
        out / "best.toml",
        dump_gait(best, "optimized-search", f"{args.method} over {', '.join(names)}"),
    )
    info["best_metrics"] = best_eval.metrics.as_dict()
    write_atomic(out / "result.json", to_json(info))
    if args.json:
        print(to_json(info))
    else:
        for k, v in info.items():
            print(f"{k}: {np.round(v, 4).tolist() if isinstance(v, np.ndarray) else v}")
        print(f"best gait ({info['written']}): {Path(out) / 'best.toml'}")
    return 0
