"""The report's summary page (``report/index.html``): the verdict first, then the 3D replay,
the tables (grouped, sortable, in words and units), the findings in short paragraphs and the
figures that compare the gaits; each gait's card (:mod:`naogait.report.gait_page`) is linked.
The figures are embedded palette PNGs, the replay packed; inside a report folder the 3D
viewer's script is shared (``assets/``), alone the page inlines it."""

from __future__ import annotations

import html
import re
from collections.abc import Sequence

import numpy as np

from naogait.pipeline import GaitRun
from naogait.report.columns import SORT_SCRIPT, html_tables
from naogait.report.compare import energy_explanation, findings, orderings
from naogait.report.figures import img_tag, new_figure
from naogait.report.verdict import verdict_html
from naogait.robustness.report import RobustnessReport
from naogait.sim.config import SimConfig

#: The pages' style: tables that fit the page (or scroll inside it), figures that shrink.
PAGE_STYLE = (
    "body{font-family:sans-serif;max-width:1200px;margin:auto;padding:0 12px;line-height:1.4}"
    "table.naogait-table{border-collapse:collapse;margin:6px 0 14px;max-width:100%;"
    "display:block;overflow-x:auto}"  # a narrow window scrolls the table, not the page
    "table.naogait-table td,table.naogait-table th{border:1px solid #bbb;padding:3px 7px;"
    "font-size:13px;text-align:right}"
    "table.naogait-table td:first-child,table.naogait-table th{text-align:left}"
    "table.naogait-table th{background:#eef1f5;font-weight:600}"
    "table.card{display:inline-table;vertical-align:top;margin-right:14px}"
    "table.card caption{font-weight:600;text-align:left;padding:4px 0}"
    "img{max-width:100%}.conditions{color:#555;font-size:13px}"
)


def gait_file(name: str) -> str:
    """The file name of a gait's page in ``gaits/`` (letters, digits, '-', '_', '.')."""
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") + ".html"


def conditions(rows: list[dict[str, object]], cfg: SimConfig | None = None) -> str:
    """How the walks were simulated: each gait's run (open loop, closed loop, engine), the
    servos, the sole, naogait's version and the simulation model's digest."""
    from naogait.sim.summary import run_label

    if not rows:
        return ""
    label = run_label(cfg or SimConfig())
    r = rows[0]
    servos = (
        "PD servos + torque feedforward (ideal tracking)"
        if r.get("feedforward")
        else "PD servos on the angles only (as the robot)"
    )
    sole = "the measured sole outline" if r.get("sole") == "measured" else "the thesis's rectangle"
    runs = sorted({str(x.get("run")) for x in rows})
    return (
        f"Simulated: {', '.join(runs)}; {servos}; {sole}; robot {label['robot']}; "
        f"naogait {label['naogait']}, "
        f"simulation model {label['model_digest']}."
    )


def robustness_text(robust: list[RobustnessReport], rows: list[dict[str, object]]) -> str:
    """Which gait is most robust, and whether that agrees with delta_w*."""
    from naogait.report.compare import ordering

    stablest = ordering(rows, "delta_w_sim")[-1]
    best = max(
        robust, key=lambda r: (r.survival_rate, min(r.pushes.worst().values()) if r.pushes else 0)
    )
    return (
        f"{robust[0].trials} perturbed trials per gait (default perturbations). Most robust: "
        f"{best.name}; most stable by δw* of the contact ZMP: {stablest} — "
        + ("the two agree." if best.name == stablest else "they disagree.")
    )


def indices_figure(runs: list[GaitRun]) -> str:
    """δk* per step of each foot, and δw*, of the model and the contact ZMP (Figs. 7.6-7.8)."""
    fig = new_figure(12.0, 3.6)
    for k, side in enumerate(("right", "left")):
        ax = fig.add_subplot(1, 3, k + 1)
        for g in runs:
            for rep, ls, lab in ((g.model, "-", "model"), (g.contact, ":", "contact")):
                st = [s for s in rep.steps if s.support == side]
                ax.plot([s.step for s in st], [s.delta_k * 1e3 for s in st], ls, marker=".",
                        label=f"{g.name} ({lab})")  # fmt: skip
        ax.set_title(f"δk* per step, {side} foot [mm] (Figs. 7.6/7.7)", fontsize=9)
        ax.set_xlabel("step")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    ax = fig.add_subplot(1, 3, 3)
    x = np.arange(len(runs))
    for j, (side, off) in enumerate((("right", -0.2), ("left", 0.2))):
        for src, dx, alpha in (("model", -0.1, 1.0), ("contact", 0.1, 0.5)):
            vals = [getattr(g, src).delta_w[side] * 1e3 for g in runs]
            ax.bar(x + off + dx, vals, 0.2, label=f"{src} {side}", color=f"C{j}", alpha=alpha)
    ax.set_xticks(x, [g.name for g in runs], fontsize=8)
    ax.set_title("δw* [mm] (Fig. 7.8)", fontsize=9)
    ax.legend(fontsize=6)
    return img_tag(fig, "stability indices")


def charge_figure(runs: list[GaitRun]) -> str:
    """Estimated charge per leg motor and in total (Figs. 7.14/7.15)."""
    from naogait.report.card_figures import LEG_MOTORS

    fig = new_figure(12.0, 3.2)
    ax = fig.add_subplot(1, 3, (1, 2))
    motors = runs[0].sim.energy.motors
    legs = [j for j, n in enumerate(motors) if n in LEG_MOTORS]
    for k, g in enumerate(runs):
        ax.bar(np.arange(len(legs)) + 0.8 * k / len(runs), g.sim.energy.charge[legs],
               0.8 / len(runs), label=g.name)  # fmt: skip
    ax.set_xticks(np.arange(len(legs)), [motors[j] for j in legs], rotation=60, fontsize=6)
    ax.set_title("charge per leg motor [A s] (Fig. 7.14)", fontsize=9)
    ax.legend(fontsize=7)
    ax = fig.add_subplot(1, 3, 3)
    ax.bar([g.name for g in runs], [g.sim.energy.total_charge for g in runs])
    ax.set_title("total charge [A s] (Fig. 7.15)", fontsize=9)
    ax.tick_params(axis="x", labelsize=7)
    return img_tag(fig, "charge")


def html_report(
    runs: list[GaitRun],
    rows: list[dict[str, object]],
    robust: list[RobustnessReport] | None = None,
    cfg: SimConfig | None = None,
    cards: bool = False,
    extra: Sequence[dict[str, object]] = (),
    nav: str = "",
    more_cards: Sequence[str] = (),
) -> str:
    """The summary page: self-contained, or with ``cards`` a page of the report folder
    (:func:`naogait.report.main_job.write_comparison`) that links each gait's card in
    ``gaits/`` (and ``more_cards``: the names of the walks that are not gaits whose pages are
    there too, the engine card) and shares the 3D viewer's script
    (:data:`~naogait.report.replay_html.ASSET`). ``extra``: replay data of walks that are not
    gaits (the engine's), after the gaits'; ``nav``: HTML above the title (the robot
    selector)."""
    from naogait.model.robot import robot as robot_of
    from naogait.report.replay import replay_data
    from naogait.report.replay_html import ASSET, replay_section, three_version

    esc = html.escape
    links = ""
    if cards:
        links = (
            "<p>Gait cards (one page per walk): "
            + " · ".join(
                f'<a href="gaits/{esc(gait_file(n))}">{esc(n)}</a>'
                for n in [*(g.name for g in runs), *more_cards]
            )
            + "</p>"
        )
    order = "".join(f"<li>{esc(x)}</li>" for x in orderings(rows))
    found = "".join(f"<p>{esc(x)}</p>" for x in findings(rows))
    figs = [("Stability indices δk* and δw*", indices_figure(runs))]
    if robust:
        from naogait.report.robustness_figures import robustness_figure

        figs.insert(0, ("Robustness: survival and push limits (docs/robustness.md)",
                        img_tag(robustness_figure(robust), "robustness")
                        + f"<p>{esc(robustness_text(robust, rows))}</p>"))  # fmt: skip
    figs.append(("Estimated charge (docs/simulation.md)", charge_figure(runs)))
    figures = "".join(f"<h3>{esc(t)}</h3>{body}" for t, body in figs)
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>naogait: gait comparison</title>
<style>{PAGE_STYLE}</style></head><body>
{nav}
<h1>{esc(robot_of((cfg or SimConfig()).robot).description.split(",")[0])}: gait comparison
(thesis chapter 7)</h1>
<p class="conditions">{esc(conditions(rows, cfg))}</p>
<h2 id="verdict">Verdict</h2>
{verdict_html(rows)}
{links}
<h2>The walks in 3D</h2>
{replay_section([*(replay_data(g, cfg=cfg) for g in runs), *extra], ASSET if cards else "")}
<h2>The tables</h2>
<p>δw* (7.4): the stability index of the thesis, from four ZMPs — the model ZMP (Newton-Euler
on the planned motion), the simulated contact ZMP (where the ZMP physically is), the simulated
FSRs under a rigid sole, and the FSR values Webots for Nao infers (naoqisim), the way the thesis
computed its Table 7.3. Click a heading to sort.</p>
{html_tables(rows)}
<h2>Findings</h2>
<p>Least to most stable:</p><ul>{order}</ul>
{found}
<p>{esc(energy_explanation(rows))}</p>
<h2>Figures</h2>
{figures}
<p class="conditions">3D: {esc(three_version())} (MIT licence).</p>
{SORT_SCRIPT}
</body></html>
"""


__all__ = ["PAGE_STYLE", "conditions", "gait_file", "html_report", "robustness_text"]
