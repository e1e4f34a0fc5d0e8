"""The online walk engine's page of a report ("engine card", ``report/gaits/NAME.html``): the
engine has no plan to print, so its card is its walk — the row's figures, the commands and
how many steps each took to be walked (:mod:`naogait.engine.response`), the footprints it
took beside those its commands first asked for, its settings in words and units, and with
trials the survival and push limits with the capturability bounds."""

from __future__ import annotations

import html
import math
from collections.abc import Sequence
from dataclasses import fields

import numpy as np

from naogait.engine.params import RANGES, EngineParams
from naogait.engine.response import CommandResponse
from naogait.model import constants as c
from naogait.model.sole import DEFAULT_SOLE, sole
from naogait.report.columns import Row
from naogait.report.figures import img_tag, new_figure
from naogait.report.gait_page import CARD_COLOURS, CARD_DPI, figures_html
from naogait.robustness.report import RobustnessReport

#: A footstep: side, x, y [m], yaw [rad].
Footstep = tuple[str, float, float, float]


def _img(fig: object, alt: str) -> str:
    return img_tag(fig, alt, CARD_DPI, CARD_COLOURS)  # type: ignore[arg-type]


def commands_html(responses: Sequence[CommandResponse]) -> str:
    """The commands (from t [s]; vx, vy [m/s], turn [deg/s] as the engine walks them), the
    last stride's velocity before the next one, and the steps each took."""
    rows = []
    for r in responses:
        (vx, vy, w), (rx, ry, rw) = r.commanded, r.reached
        took = {0: "held without a step", -1: "not reached"}.get(r.steps, f"{r.steps} steps")
        cells = [f"{r.t:.1f}", f"{vx:.3f}", f"{vy:.3f}", f"{math.degrees(w):.1f}",
                 f"{rx:.3f}", f"{ry:.3f}", f"{math.degrees(rw):.1f}", took]  # fmt: skip
        rows.append("<tr>" + "".join(f"<td>{html.escape(x)}</td>" for x in cells) + "</tr>")
    head = ("from [s]", "vx [m/s]", "vy [m/s]", "turn [deg/s]", "walked vx", "walked vy",
            "walked turn", "reached after")  # fmt: skip
    return (
        '<table class="naogait-table"><thead><tr>'
        + "".join(f"<th>{h}</th>" for h in head)
        + "</tr></thead><tbody>"
        + "".join(rows)
        + "</tbody></table>"
    )


def settings_html(p: EngineParams) -> str:
    """The engine's settings: key, value, what it is (with its unit)."""
    rows = "".join(
        f"<tr><td><code>{f.name}</code></td><td>{getattr(p, f.name):g}</td>"
        f"<td>{html.escape(RANGES[f.name][2])}</td></tr>"
        for f in fields(p)
    )
    return (
        '<table class="naogait-table"><thead><tr><th>setting</th><th>value</th>'
        f"<th>what (unit)</th></tr></thead><tbody>{rows}</tbody></table>"
    )


def footprints_figure(taken: Sequence[Footstep], planned: Sequence[Footstep]) -> object:
    """The soles it took (filled, left blue, right red) over those its commands first asked
    for (grey outlines), top view [m]."""
    fig = new_figure(8.0, 4.2)
    ax = fig.add_subplot(1, 1, 1)
    outline = {s: sole(DEFAULT_SOLE).polygon(s) for s in ("left", "right")}
    for steps, filled in ((planned, False), (taken, True)):
        for side, x, y, yaw in steps:
            poly = outline["left" if side == "left" else "right"]
            cy, sy = math.cos(yaw), math.sin(yaw)
            pts = np.c_[
                x + cy * poly[:, 0] - sy * poly[:, 1], y + sy * poly[:, 0] + cy * poly[:, 1]
            ]
            colour = ("tab:blue" if side == "left" else "tab:red") if filled else "0.6"
            ax.fill(pts[:, 0], pts[:, 1], fc=colour if filled else "none", ec=colour,
                    alpha=0.5 if filled else 1.0, lw=0.8)  # fmt: skip
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{len(taken)} footprints taken (filled) and {len(planned)} first asked for "
                 "(grey)", fontsize=9)  # fmt: skip
    return fig


def engine_page(
    name: str,
    row: Row,
    responses: Sequence[CommandResponse],
    params: EngineParams,
    steps: tuple[Sequence[Footstep], Sequence[Footstep]],
    robust: RobustnessReport | None = None,
    conditions: str = "",
    back: str = "../index.html",
) -> str:
    """The engine card (module docstring; self-contained HTML; ``steps``: the footprints
    taken and first asked for; ``back`` links the comparison, "" for none)."""
    from naogait.report.compare_html import PAGE_STYLE

    sections = [
        ("Commands, and the steps each took", commands_html(responses)),
        ("Footprints taken and first asked for", _img(footprints_figure(*steps), "footprints")),
    ]
    if robust is not None:
        from naogait.report.robustness_figures import robustness_figure

        sections.append(
            ("Survival and push limits", _img(robustness_figure([robust]), "robustness"))
        )
    sections.append(("Settings (docs/engine.md)", settings_html(params)))
    body = "".join(f"<h2>{html.escape(t)}</h2>{content}" for t, content in sections)
    link = f'<p><a href="{html.escape(back)}">← the comparison</a></p>' if back else ""
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>naogait: {html.escape(name)} (engine card)</title>
<style>{PAGE_STYLE}</style></head><body>
{link}<h1>{html.escape(name)}: engine card</h1>
<p>The online walk engine (docs/engine.md): no plan, footsteps chosen at every support
exchange from the commands and the measured state. Its {c.N_JOINTS} joints' targets come
from the engine every 10 ms; what follows is its simulated walk.</p>
<p class="conditions">{html.escape(conditions)}</p>
<h2>Figures</h2>{figures_html(row)}
{body}
</body></html>
"""


__all__ = ["commands_html", "engine_page", "footprints_figure", "settings_html"]
