"""``naogait optimize`` and ``naogait sensitivity``: chapter 7's optimisation, and more."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from naogait.cli.common import UsageError, add_servo_args, sim_config, to_json
from naogait.files import write_atomic
from naogait.gait.io import dump_gait
from naogait.gait.presets import load_gait
from naogait.optimize.objective import CANDIDATES
from naogait.optimize.search import DEFAULT_BOUNDS, search
from naogait.optimize.sensitivity import sensitivity
from naogait.optimize.thesis_method import thesis_optimisation


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("optimize", help="optimise gait parameters with the simulation in the loop")
    p.add_argument("--gait", default="double-support", help="base gait (preset or .toml)")
    p.add_argument(
        "--method",
        choices=("paraboloid", "de"),
        default="paraboloid",
        help="paraboloid: the thesis's 7-point fit; de: differential evolution",
    )
    p.add_argument(
        "--params",
        default="dy_p,dz_f",
        help="comma-separated gait parameters (paraboloid: two; default the chapter-7 W1, W2);"
        f" default bounds exist for {', '.join(CANDIDATES)}",
    )
    p.add_argument(
        "--bounds",
        default="",
        help="de: low:high per parameter in thesis units, comma-separated (e.g. 30:60,15:30)",
    )
    p.add_argument("--budget", type=int, default=30, help="simulated walks (de)")
    p.add_argument("--threads", type=int, default=2, help="parallel simulations")
    p.add_argument("--out", default="optimize", help="output directory")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    add_servo_args(p)
    p.set_defaults(run=run)
    s = sub.add_parser("sensitivity", help="rank the chapter-7 candidates by their effect")
    s.add_argument("--gait", default="double-support", help="base gait (preset or .toml)")
    s.add_argument("--threads", type=int, default=2, help="parallel simulations")
    s.add_argument("--plot", metavar="PNG", help="write the ranking figure")
    s.add_argument("--no-pairs", action="store_true", help="one at a time only")
    s.add_argument("--json", action="store_true", help="print the result as JSON")
    add_servo_args(s)
    s.set_defaults(run=run_sensitivity)


def _bounds(text: str, names: tuple[str, ...]) -> list[tuple[float, float]]:
    if not text:
        missing = [n for n in names if n not in DEFAULT_BOUNDS]
        if missing:
            raise UsageError(f"--bounds is needed for {', '.join(missing)} (no default bounds)")
        return [DEFAULT_BOUNDS[n] for n in names]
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
    if len(out) != len(names):
        raise UsageError(f"--bounds has {len(out)} pairs for {len(names)} parameters")
    return out


def run(args: argparse.Namespace) -> int:
    base, _ = load_gait(args.gait)
    names = tuple(n.strip() for n in args.params.split(",") if n.strip())
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.method == "paraboloid":
        if len(names) != 2:
            raise UsageError("--method paraboloid needs exactly two --params")
        res = thesis_optimisation(
            base, (names[0], names[1]), threads=args.threads, cfg=sim_config(args)
        )
        info: dict[str, object] = {
            "method": "paraboloid",
            "params": names,
            "points": res.points,
            "objectives_mm": [e.objective for e in res.evaluations],
            "b": res.fit.b,
            "f_eps": res.fit.f_eps,
            "optimum": res.fit.optimum,
            "optimum_objective_mm": res.optimum_evaluation.objective,
            "optimum_fell": res.optimum_evaluation.fell,
        }
        best = res.optimum
    else:
        bounds = _bounds(args.bounds, names)
        sr = search(
            base,
            names,
            bounds,
            args.budget,
            args.threads,
            out / "results.jsonl",
            cfg=sim_config(args),
        )
        info = {
            "method": "de",
            "params": names,
            "best_x": sr.best_x,
            "best_objective_mm": sr.best.objective,
            "simulated": sr.evaluations,
        }
        best = sr.best_params
    write_atomic(
        out / "best.toml",
        dump_gait(best, "optimized-search", f"{args.method} over {', '.join(names)}"),
    )
    write_atomic(out / "result.json", to_json(info))
    if args.json:
        print(to_json(info))
    else:
        for k, v in info.items():
            print(f"{k}: {np.round(v, 4).tolist() if isinstance(v, np.ndarray) else v}")
        print(f"best gait: {out / 'best.toml'}")
    return 0


def run_sensitivity(args: argparse.Namespace) -> int:
    base, _ = load_gait(args.gait)
    res = sensitivity(base, threads=args.threads, pairs=not args.no_pairs, cfg=sim_config(args))
    ranking = res.ranking()
    if args.plot:
        from naogait.report.figures import new_figure, save

        fig = new_figure(7.0, 4.0)
        ax = fig.add_subplot(1, 1, 1)
        ax.bar([n for n, _ in ranking], [v for _, v in ranking])
        ax.set_ylabel("change of mean delta_w* [mm]")
        ax.set_title("sensitivity of the stability index (thesis 7.1.2)")
        save(fig, args.plot)
    info = {
        "base_objective_mm": res.base.objective,
        "ranking": ranking,
        "pairs": {f"{a}+{b}": [e.objective for e in ev] for (a, b), ev in res.pairs.items()},
    }
    if args.json:
        print(to_json(info))
    else:
        print(f"base delta_w* (mean of feet): {res.base.objective:.1f} mm")
        for name, v in ranking:
            print(f"  {name:10s} {v:7.2f} mm")
    return 0
