"""A gait's page ("gait card", ``report/gaits/NAME.html``, ``naogait report GAIT``): what a
team prints before trying the gait on a robot. Its figures from the comparison's row, its
parameters in words and units (mm, degrees, s), the footprints and ZMP paths, the leg joints
with their limits, the planned torques with the servo limits, survival and the push polar
with the capturability bounds, the estimated energy, and the posture sequence."""

from __future__ import annotations

import html
import math
from dataclasses import fields

from naogait.gait.params import STAGED_FIELDS, GaitParams, Staged
from naogait.pipeline import GaitRun
from naogait.report.columns import Row, tables
from naogait.report.figures import img_tag
from naogait.robustness.report import RobustnessReport
from naogait.sim.config import SimConfig

#: A gait parameter in words and the unit it is shown in: "mm", "deg" or "s" (or "").
PARAMETERS: dict[str, tuple[str, str]] = {
    "ns": ("steps", ""),
    "T1": ("start step duration", "s"),
    "T2": ("cruise step duration", "s"),
    "T3": ("stop step duration", "s"),
    "Td": ("double support at each step's start", "s"),
    "T_before": ("both feet down before the first step", "s"),
    "T_after": ("both feet down after the last step", "s"),
    "first_swing": ("first swing foot", ""),
    "x_pini": ("pelvis start x", "mm"),
    "y_pini": ("pelvis start y", "mm"),
    "z_pini": ("pelvis height", "mm"),
    "lambda_pini": ("pelvis start roll", "deg"),
    "mu_pini": ("pelvis start pitch", "deg"),
    "nu_pini": ("pelvis start yaw", "deg"),
    "dx_p": ("advance per cruise step", "mm"),
    "dy_p": ("pelvis lateral sway (W1)", "mm"),
    "dz_p": ("pelvis vertical oscillation", "mm"),
    "dlambda_p": ("pelvis roll oscillation", "deg"),
    "dmu_p": ("pelvis pitch oscillation", "deg"),
    "dnu_p": ("pelvis yaw oscillation", "deg"),
    "y_fini": ("ankles either side of the walking line", "mm"),
    "dy_f": ("free foot lateral excursion", "mm"),
    "dz_f": ("free foot lift (W2)", "mm"),
    "dlambda_f": ("free foot roll oscillation", "deg"),
    "dmu_f": ("free foot pitch oscillation", "deg"),
    "dnu_f": ("free foot yaw oscillation", "deg"),
    "free_foot_yaw": ("free foot yaw left to the IK", ""),
}
_SCALE = {"mm": 1e3, "deg": 180.0 / math.pi, "s": 1.0, "": 1.0}
#: The cards' figures: 80 dpi, 16 colours (a card of a 10-s walk about 150 KB; the report's
#: size budget, 1 MB a walk-minute, holds for walks of 9 s and longer).
CARD_DPI = 80.0
CARD_COLOURS = 16


def _img(fig: object, alt: str) -> str:
    return img_tag(fig, alt, CARD_DPI, CARD_COLOURS)  # type: ignore[arg-type]


def parameters_html(p: GaitParams) -> str:
    """The parameters as a table: name in words, unit, the start/cruise/stop values (one value
    for the parameters without stages)."""
    rows = []
    for f in fields(p):
        label, unit = PARAMETERS[f.name]
        v = getattr(p, f.name)
        if f.name in STAGED_FIELDS and isinstance(v, Staged):
            vals = [f"{x * _SCALE[unit]:.1f}" for x in v.values()]
        elif isinstance(v, bool) or isinstance(v, str):
            vals = [str(v)] * 3
        else:
            vals = [f"{float(v) * _SCALE[unit]:.{0 if f.name == 'ns' else 2}f}"] * 3
        cells = "".join(f"<td>{x}</td>" for x in vals)
        rows.append(
            f"<tr><td>{html.escape(label)}</td><td><code>{f.name}</code></td>"
            f"<td>{unit or '-'}</td>{cells}</tr>"
        )
    return (
        '<table class="naogait-table"><thead><tr><th>parameter</th><th>key</th><th>unit</th>'
        "<th>start</th><th>cruise</th><th>stop</th></tr></thead><tbody>"
        + "".join(rows)
        + "</tbody></table>"
    )


def figures_html(row: Row) -> str:
    """The row's figures as one two-column table per group (heading, value)."""
    out = []
    for group, cols in tables([row]):
        cols = cols[1:]  # the gait is the page's title
        body = "".join(
            f"<tr><th>{html.escape(c.heading())}</th><td>{html.escape(c.text(row))}</td></tr>"
            for c in cols
        )
        out.append(
            f'<table class="naogait-table card"><caption>{html.escape(group)}</caption>'
            f"<tbody>{body}</tbody></table>"
        )
    return '<div class="cards">' + "".join(out) + "</div>"


def gait_page(
    g: GaitRun,
    row: Row,
    robust: RobustnessReport | None = None,
    cfg: SimConfig | None = None,
    conditions: str = "",
    back: str = "../index.html",
) -> str:
    """The gait card of one simulated gait (self-contained HTML; ``back`` links the
    comparison, "" for none)."""
    from naogait.report.card_figures import (
        energy_card_figure,
        legs_figure,
        torques_figure,
        zmp_card_figure,
    )
    from naogait.report.compare_html import PAGE_STYLE
    from naogait.report.energy_figures import ESTIMATE_NOTE
    from naogait.report.sticks import draw_sticks

    sections = [
        ("Footprints and ZMP paths", _img(zmp_card_figure(g), "ZMP paths")),
        ("Leg joints with their limits", _img(legs_figure(g), "leg joints")),
        ("Planned torques with the servo limits", _img(torques_figure(g, cfg), "torques")),
    ]
    if robust is not None:
        from naogait.report.robustness_figures import robustness_figure

        sections.append(
            ("Survival and push limits", _img(robustness_figure([robust]), "robustness"))
        )
    sections.append(
        (
            "Energy",
            _img(energy_card_figure(g), "energy")
            + f"<p><small>{html.escape(ESTIMATE_NOTE)}</small></p>",
        )
    )
    from naogait.report.figures import new_figure

    fig = new_figure(11.0, 3.4)
    draw_sticks(fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2), g.traj, g.joints)
    sections.append(("Posture sequence (the thesis's MDH model)", _img(fig, "postures")))
    body = "".join(f"<h2>{html.escape(t)}</h2>{content}" for t, content in sections)
    link = f'<p><a href="{html.escape(back)}">← the comparison</a></p>' if back else ""
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>naogait: {html.escape(g.name)} (gait card)</title>
<style>{PAGE_STYLE}</style></head><body>
{link}<h1>{html.escape(g.name)}: gait card</h1>
<p>{html.escape(g.description)}</p>
<p class="conditions">{html.escape(conditions)}</p>
<h2>Figures</h2>{figures_html(row)}
<h2>Parameters</h2>{parameters_html(g.traj.params)}
{body}
</body></html>
"""


__all__ = ["PARAMETERS", "figures_html", "gait_page", "parameters_html"]
