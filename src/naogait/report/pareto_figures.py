"""The Pareto front of a multi-objective search: figure, table and a self-contained page."""

from __future__ import annotations

import base64
import html
import math

from matplotlib.figure import Figure

from naogait.optimize.pareto import ParetoResult, Point
from naogait.report.figures import new_figure

#: Reference points drawn on the figure: (label, speed [m/s], delta_w* [mm], CoT).
Reference = tuple[str, float, float, float | None]
#: The front table's objective columns in words and units.
HEADINGS = {
    "index": "point",
    "speed_m_s": "speed [m/s]",
    "delta_w_mm": "δw* [mm]",
    "cost_of_transport": "cost of transport [-]",
    "survival": "survival [share of trials]",
    "energy_j": "energy [J]",
}


def heading(key: str) -> str:
    """A front-table column in words and units: an objective, or a gait parameter in the
    thesis's units (:data:`naogait.report.gait_page.PARAMETERS`)."""
    from naogait.report.gait_page import PARAMETERS

    if key in HEADINGS:
        return HEADINGS[key]
    if key in PARAMETERS:
        label, unit = PARAMETERS[key]
        return f"{label} [{unit}]" if unit else label
    return key


def front_rows(res: ParetoResult) -> list[dict[str, object]]:
    """One row per front point: the variables (thesis units) and every objective's value."""
    rows = []
    for k in res.front:
        p = res.points[k]
        row: dict[str, object] = {"index": k}
        row |= {n: round(v, 4) for n, v in zip(res.names, p.x, strict=True)}
        row |= _values(p)
        rows.append(row)
    return rows


def _values(p: Point) -> dict[str, object]:
    m = p.metrics
    cot = m.cost_of_transport
    return {
        "speed_m_s": round(m.speed_m_s, 4),
        "delta_w_mm": round(m.delta_w_mm, 2),
        "cost_of_transport": None if cot is None else round(cot, 3),
        "survival": None if m.survival is None else round(m.survival, 3),
        "energy_j": round(m.energy_j, 1),
    }


def pareto_figure(res: ParetoResult, references: list[Reference] | None = None) -> Figure:
    """Speed against delta_w* coloured by the cost of transport: every feasible point (light),
    the front (ringed), infeasible points (grey crosses) and the reference gaits."""
    fig = new_figure(9.0, 6.0)
    ax = fig.add_subplot(1, 1, 1)
    feas = [p for p in res.points if p.feasible and p.metrics.cost_of_transport is not None]
    bad = [p for p in res.points if not p.feasible]
    if bad:
        ax.plot(
            [p.metrics.speed_m_s for p in bad],
            [min(p.metrics.delta_w_mm, 200.0) for p in bad],
            "x",
            color="0.75",
            ms=4,
            label=f"infeasible ({len(bad)})",
        )
    if feas:
        sc = ax.scatter(
            [p.metrics.speed_m_s for p in feas],
            [p.metrics.delta_w_mm for p in feas],
            c=[p.metrics.cost_of_transport for p in feas],
            cmap="viridis",
            s=14,
            alpha=0.6,
        )
        fig.colorbar(sc, ax=ax, label="cost of transport")
    front = [res.points[k] for k in res.front]
    if front:
        ax.scatter(
            [p.metrics.speed_m_s for p in front],
            [p.metrics.delta_w_mm for p in front],
            facecolors="none",
            edgecolors="k",
            s=50,
            label=f"front ({len(front)})",
        )
    for k, (label, speed, dw, _cot) in enumerate(references or []):
        ax.plot([speed], [dw], "s", color=f"C{k + 1}", ms=7, label=label)
    ax.set_xlabel("simulated forward speed [m/s]")
    ax.set_ylabel("delta_w* (contact ZMP) [mm]")
    ax.set_title(
        f"{res.method}: {len(res.points)} walks, {len(res.front)} on the front", fontsize=10
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return fig


def pareto_html(
    res: ParetoResult, png: bytes, budget_text: str, references: list[Reference] | None = None
) -> str:
    """A page with the figure (``png``: :func:`pareto_figure` rendered once, also written as
    ``front.png``), the front's table and the reference gaits."""
    rows = front_rows(res)
    cols = list(rows[0]) if rows else ["index"]

    def cell(v: object) -> str:
        if v is None:
            return "-"
        if isinstance(v, float) and not math.isfinite(v):
            return "-"
        return html.escape(str(v))

    from naogait.report.columns import SORT_SCRIPT

    img = base64.b64encode(png).decode()
    head = "".join(f"<th>{html.escape(heading(c))}</th>" for c in cols)
    body = "".join(
        "<tr>" + "".join(f"<td>{cell(r.get(c))}</td>" for c in cols) + "</tr>" for r in rows
    )
    refs = "".join(
        f"<tr><td>{html.escape(n)}</td><td>{s:.4f}</td><td>{d:.2f}</td><td>{cell(c)}</td></tr>"
        for n, s, d, c in references or []
    )
    objectives = ", ".join(f"{o.name} ({o.sense})" for o in res.objectives)
    constraints = (
        ", ".join(str(c) for c in res.constraints) or "none besides no fall and the limits"
    )
    return f"""<!doctype html><html><head><meta charset="utf-8"><title>naogait Pareto front</title>
<style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse;font-size:12px}}
td,th{{border:1px solid #ccc;padding:3px 6px;text-align:right}}</style></head><body>
<h1>Pareto front</h1>
<p>Method {html.escape(res.method)}, seed {res.seed}; objectives {html.escape(objectives)};
constraints {html.escape(constraints)}; {html.escape(budget_text)}.</p>
<img alt="Pareto front" src="data:image/png;base64,{img}"/>
<h2>The front ({len(rows)} gaits; click a heading to sort)</h2>
<table class="sortable"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>
<h2>Reference gaits</h2><table><tr><th>gait</th><th>speed [m/s]</th><th>δw* [mm]</th>
<th>cost of transport [-]</th></tr>{refs}</table>{SORT_SCRIPT}</body></html>
"""


__all__ = ["HEADINGS", "front_rows", "heading", "pareto_figure", "pareto_html"]
