"""The main job (``naogait compare``, ``make demo``): simulate gaits, tabulate, report."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from naogait.engine.motion import Command
from naogait.engine.params import EngineParams
from naogait.files import to_json, write_atomic
from naogait.pipeline import GaitLike, GaitRun, run_many
from naogait.report.compare import explanation, table
from naogait.report.defaults import DEFAULT_GAITS, DEFAULT_TRIALS
from naogait.report.verdict import verdict
from naogait.robustness.report import RobustnessReport, robustness
from naogait.sim.config import SimConfig


@dataclass(frozen=True)
class Comparison:
    """The runs, the table (one row per gait), the explanation and the robustness reports of
    a comparison (empty when no trials were asked); the simulation settings; and the replay
    data of the walks that are not gaits (the engine's: :mod:`naogait.report.replay`)."""

    runs: list[GaitRun]
    rows: list[dict[str, object]]
    explanation: str
    robustness: list[RobustnessReport]
    cfg: SimConfig | None = None
    extra_walks: tuple[dict[str, object], ...] = ()
    #: the pages of the walks that are not gaits (the engine card): (name, HTML)
    extra_cards: tuple[tuple[str, str], ...] = ()


def compare(
    gaits: Sequence[GaitLike] = DEFAULT_GAITS,
    cfg: SimConfig | None = None,
    threads: int = 2,
    trials: int = DEFAULT_TRIALS,
    pushes: bool = True,
    seed: int = 0,
    progress: Callable[[str], None] | None = None,
    engine: EngineEntry | None = None,
) -> Comparison:
    """Simulate and compare gaits (thesis chapter 7), with ``trials`` perturbed trials and the
    push limits of each (``trials = 0``: none); with ``engine`` (its commands, parameters and
    name) the online walk engine's row after the gaits' (:mod:`naogait.report.engine_row`)."""
    runs = run_many(list(gaits), cfg, threads)
    rows = table(runs, cfg)
    reports: list[RobustnessReport] = []
    if trials > 0:
        for g, row in zip(runs, rows, strict=True):
            rep = robustness(g.prepared, trials, seed, None, cfg, threads, pushes, progress)
            reports.append(rep)
            row |= robustness_columns(rep)
    walks: list[dict[str, object]] = []
    cards: list[tuple[str, str]] = []
    if engine is not None:
        row = _engine_row(engine, cfg, threads, trials, pushes, seed, progress, reports, walks,
                          cards)  # fmt: skip
        rows.append(row)
    text = " ".join(t for t in (explanation(rows), verdict(rows)) if t)
    return Comparison(runs, rows, text, reports, cfg, tuple(walks), tuple(cards))


#: The engine's entry in a comparison: its commands, parameters and name.
EngineEntry = tuple[Sequence[Command], EngineParams, str]


def _engine_row(
    engine: EngineEntry,
    cfg: SimConfig | None,
    threads: int,
    trials: int,
    pushes: bool,
    seed: int,
    progress: Callable[[str], None] | None,
    reports: list[RobustnessReport],
    walks: list[dict[str, object]],
    cards: list[tuple[str, str]],
) -> dict[str, object]:
    """The engine's row (its robustness report appended to ``reports``, its walk's replay
    to ``walks``, its card to ``cards``)."""
    from naogait.engine.evaluate import engine_robustness
    from naogait.report.compare_html import conditions
    from naogait.report.engine_page import engine_page
    from naogait.report.engine_row import engine_row, engine_row_walk
    from naogait.report.replay import engine_replay_data, planned_steps

    commands, params, name = engine
    r = engine_row_walk(commands, params, cfg)
    row = engine_row(commands, name, params, cfg, r)
    data = engine_replay_data(r, name, cfg)
    walks.append(data)
    rep = None
    if trials > 0:
        rep = engine_robustness(
            commands, trials, seed, None, params, cfg, threads, pushes, progress, name
        )
        reports.append(rep)
        row |= robustness_columns(rep)
    walk = r.walk(0, cfg or SimConfig())
    steps = (walk.footsteps, [s for s, _ in planned_steps(r, float(data["duration"]))])
    page = engine_page(name, row, walk.response, params, steps, rep, conditions([row], cfg))
    cards.append((name, page))
    return row


def robustness_columns(rep: RobustnessReport) -> dict[str, object]:
    """The table's robustness columns of one gait."""
    lo, hi = rep.survival_ci95
    out: dict[str, object] = {
        "survival_rate": rep.survival_rate,
        "survival_ci95": (lo, hi),
        "robustness_trials": rep.trials,
    }
    if rep.pushes is not None:
        worst = rep.pushes.worst()
        for d in ("forward", "backward", "left", "right"):
            out[f"max_push_{d}_Ns"] = worst[d]
    return out


def write_comparison(c: Comparison, folder: str | Path, nav: str = "") -> list[Path]:
    """Into ``folder`` (created): ``index.html`` (the summary; ``nav``: HTML at its top, the
    robot selector of :mod:`naogait.report.robots`), the 3D viewer's script it loads
    (``assets/naogait-3d.js``: three.js, shared so that no page carries it), one gait card
    per simulated gait in ``gaits/`` and ``table.json`` (rows with angles in radians, the
    columns in words and units, the verdict, the conditions)."""
    from naogait.report.compare_html import gait_file, html_report
    from naogait.report.replay_html import ASSET, replay_asset

    out = Path(folder)
    (out / "gaits").mkdir(parents=True, exist_ok=True)
    (out / ASSET).parent.mkdir(parents=True, exist_ok=True)
    written = [
        write_atomic(out / "gaits" / gait_file(g.name), gait_card(c, k, "../index.html"))
        for k, g in enumerate(c.runs)
    ] + [write_atomic(out / "gaits" / gait_file(name), page) for name, page in c.extra_cards]
    return [
        write_atomic(
            out / "index.html",
            html_report(
                c.runs,
                c.rows,
                c.robustness,
                c.cfg,
                cards=True,
                extra=c.extra_walks,
                nav=nav,
                more_cards=[name for name, _ in c.extra_cards],
            ),
        ),
        write_atomic(out / ASSET, replay_asset()),
        *written,
        write_atomic(out / "table.json", to_json(comparison_json(c))),
    ]


def comparison_json(c: Comparison) -> dict[str, object]:
    """``table.json`` (and ``compare --json``): the rows (angles in radians), the columns in
    words and units, the verdict, the explanation and how the walks were simulated."""
    from naogait.report.columns import columns_json, json_row
    from naogait.report.compare_html import conditions

    return {
        "rows": [json_row(r) for r in c.rows],
        "columns": columns_json(),
        "verdict": verdict(c.rows),
        "explanation": c.explanation,
        "conditions": conditions(c.rows, c.cfg),
    }


def comparison_text(c: Comparison) -> str:
    """What ``compare`` prints: the verdict (one criterion a line), the tables (angles in
    degrees), the orderings and the findings."""
    from naogait.report.columns import text_tables
    from naogait.report.compare import findings, orderings
    from naogait.report.compare_html import conditions
    from naogait.report.verdict import picks

    lines = [conditions(c.rows, c.cfg), ""]
    p = picks(c.rows)
    if p:
        lines += ["Verdict", *(f"  {x.sentence()}" for x in p), ""]
    lines += [text_tables(c.rows), "", "Least to most stable:"]
    lines += [f"  {x}" for x in orderings(c.rows)]
    return "\n".join([*lines, "", *findings(c.rows)])


def gait_card(c: Comparison, k: int = 0, back: str = "") -> str:
    """The gait card (:mod:`naogait.report.gait_page`) of the comparison's gait ``k`` (what
    ``naogait report GAIT`` writes; ``back``: a link to the comparison, "" for none)."""
    from naogait.report.compare_html import conditions
    from naogait.report.gait_page import gait_page

    g = c.runs[k]
    rep = next((r for r in c.robustness if r.name == g.name), None)
    return gait_page(g, c.rows[k], rep, c.cfg, conditions([c.rows[k]], c.cfg), back)
