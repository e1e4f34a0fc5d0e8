"""The report of a multi-objective search: ``front.json`` (the front, the best point per
objective, the thesis gaits as references), ``front.png`` / ``front.html`` (the figure and the
table) and ``best_<objective>.toml`` (gait files every verb reads)."""

from __future__ import annotations

from pathlib import Path
from typing import Final

from naogait.files import to_json, write_atomic, write_atomic_bytes
from naogait.gait.io import dump_gait
from naogait.gait.params import GaitParams
from naogait.optimize.measure import measure
from naogait.optimize.pareto import ParetoResult
from naogait.optimize.search import gait_at
from naogait.pipeline import resolve
from naogait.report.figures import png_bytes
from naogait.report.pareto_figures import front_rows, pareto_figure, pareto_html
from naogait.sim.config import SimConfig

#: Gaits drawn beside the front for reference.
REFERENCES: Final = ("aldebaran", "double-support", "optimized")


def write_front(
    res: ParetoResult,
    base: GaitParams,
    out: Path,
    budget: int,
    cfg: SimConfig | None = None,
    threads: int = 2,
) -> dict[str, object]:
    """Measure the reference gaits, write the report files into ``out`` (atomically) and
    return what ``front.json`` holds."""
    ref_metrics = measure([resolve(n).params for n in REFERENCES], cfg, threads)
    references = [
        (n, m.speed_m_s, m.delta_w_mm, m.cost_of_transport)
        for n, m in zip(REFERENCES, ref_metrics, strict=True)
    ]
    best = {o.name: p for o in res.objectives if (p := res.best(o)) is not None}
    fig = pareto_figure(res, references)
    summary = f"{res.simulated} simulated walks of a {budget}-walk budget"
    info: dict[str, object] = {
        "method": res.method,
        "seed": res.seed,
        "params": list(res.names),
        "objectives": [o.name for o in res.objectives],
        "constraints": [str(c) for c in res.constraints],
        "evaluated": len(res.points),
        "simulated": res.simulated,
        "summary": summary,
        "feasible": sum(p.feasible for p in res.points),
        "front": front_rows(res),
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
    png = png_bytes(fig)  # rendered once: the file and the page
    page = pareto_html(res, png, summary, references)
    write_atomic(out / "front.json", to_json(info))
    write_atomic_bytes(out / "front.png", png)
    write_atomic(out / "front.html", page)
    for name, toml in tomls.items():
        write_atomic(out / name, toml)
    return info


__all__ = ["REFERENCES", "write_front"]
