"""``naogait optimize --method nsga2|tpe|cmaes``: multi-objective, constrained gait search."""

from __future__ import annotations

import argparse
from pathlib import Path

from naogait.cli.common import Interrupted, UsageError, output_dir, sim_config, to_json, write_dir
from naogait.errors import ParameterError
from naogait.files import write_atomic, write_atomic_bytes
from naogait.gait.io import dump_gait
from naogait.gait.params import GaitParams
from naogait.optimize.executors import executor
from naogait.optimize.measure import TrialSet, measure
from naogait.optimize.objective import check_names
from naogait.optimize.objectives import objectives, parse_constraint
from naogait.optimize.pareto import ParetoResult, pareto_search, progress_bar
from naogait.optimize.search import gait_at
from naogait.optimize.space import SPEED_SEARCH

DEFAULT_OBJECTIVES = "speed,delta_w,cost_of_transport"
#: Gaits drawn beside the front for reference.
REFERENCES = ("aldebaran", "double-support", "optimized")


def _bounds(text: str | None) -> list[tuple[float, float]] | None:
    if not text:
        return None
    out = []
    for item in text.split(","):
        lo, sep, hi = item.partition(":")
        try:
            out.append((float(lo), float(hi)))
        except ValueError:
            raise UsageError(f"--bounds expects low:high pairs, got {item!r}") from None
        if not sep:
            raise UsageError(f"--bounds expects low:high pairs, got {item!r}")
    return out


def run_pareto(args: argparse.Namespace, base: GaitParams) -> int:
    names = check_names(
        tuple(n.strip() for n in (args.params or ",".join(SPEED_SEARCH)).split(",") if n.strip())
    )
    objs = objectives([n.strip() for n in (args.objective or DEFAULT_OBJECTIVES).split(",")])
    constraints = [parse_constraint(c) for c in args.constraint]
    needs = any(o.needs_trials for o in objs) or any(c.objective.needs_trials for c in constraints)
    if args.trials is not None and not needs:
        raise UsageError("--trials is for the robust objectives and constraints")
    trials = TrialSet(8 if args.trials is None else args.trials, args.seed) if needs else None
    budget = 200 if args.budget is None else args.budget
    batch = 16 if args.batch is None else args.batch
    cfg = sim_config(args)
    out = output_dir(args.out)
    bounds = _bounds(args.bounds)
    run = executor(args.backend, args.threads, args.address)
    write_dir(out)
    try:
        res = pareto_search(
            base,
            names,
            objs,
            budget,
            bounds,
            constraints,
            args.method,
            batch,
            args.seed,
            out / "results.jsonl",
            run,
            cfg,
            trials,
            progress_bar,
        )
    except KeyboardInterrupt:
        raise Interrupted(
            f"interrupted; every simulated walk so far is kept in {out / 'results.jsonl'} "
            "(run again with the same options to resume)"
        ) from None
    finally:
        run.close()
    if not res.front:
        raise ParameterError(
            "--gait", args.gait, "no evaluated gait was feasible (all fell or broke a limit)"
        )
    _write(res, base, out, budget, cfg, args)
    return 0


def _write(
    res: ParetoResult,
    base: GaitParams,
    out: Path,
    budget: int,
    cfg: object,
    args: argparse.Namespace,
) -> None:
    from naogait.pipeline import resolve
    from naogait.report.figures import png_bytes
    from naogait.report.pareto_figures import front_rows, pareto_figure, pareto_html

    refs_params = [resolve(n).params for n in REFERENCES]
    ref_metrics = measure(refs_params, cfg, args.threads)  # type: ignore[arg-type]
    references = [
        (n, m.speed_m_s, m.delta_w_mm, m.cost_of_transport)
        for n, m in zip(REFERENCES, ref_metrics, strict=True)
    ]
    rows = front_rows(res)
    best = {}
    for o in res.objectives:
        p = res.best(o)
        if p is not None:
            best[o.name] = p
    fig = pareto_figure(res, references)
    text = f"{res.simulated} simulated walks of a {budget}-walk budget"
    info: dict[str, object] = {
        "method": res.method,
        "seed": res.seed,
        "params": list(res.names),
        "objectives": [o.name for o in res.objectives],
        "constraints": [str(c) for c in res.constraints],
        "evaluated": len(res.points),
        "simulated": res.simulated,
        "feasible": sum(p.feasible for p in res.points),
        "front": rows,
        "best": {
            k: {"x": dict(zip(res.names, p.x, strict=True)), **p.metrics.as_dict()}
            for k, p in best.items()
        },
        "references": [
            {"gait": n, "speed_m_s": s, "delta_w_mm": d, "cost_of_transport": c}
            for n, s, d, c in references
        ],
    }
    tomls = {
        f"best_{k}.toml": dump_gait(
            gait_at(base, res.names, p.x),
            f"best-{k.replace('_', '-')}",
            f"{res.method} (seed {res.seed}) over {', '.join(res.names)}: best {k}",
        )
        for k, p in best.items()
    }
    page = pareto_html(res, fig, text, references)
    png = png_bytes(fig)
    write_atomic(out / "front.json", to_json(info))
    write_atomic_bytes(out / "front.png", png)
    write_atomic(out / "front.html", page)
    for name, toml in tomls.items():
        write_atomic(out / name, toml)
    if args.json:
        print(to_json(info))
        return
    print(f"{res.method}: {text}, {info['feasible']} feasible, {len(rows)} on the front")
    for k, p in best.items():
        m = p.metrics
        cot = "-" if m.cost_of_transport is None else f"{m.cost_of_transport:.2f}"
        print(
            f"  best {k:18s} speed {m.speed_m_s:.3f} m/s, delta_w* {m.delta_w_mm:.1f} mm, "
            f"CoT {cot}  -> {out / f'best_{k}.toml'}"
        )
    print(f"front: {out / 'front.html'}")
