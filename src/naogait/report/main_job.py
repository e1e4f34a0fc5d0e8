"""The main job (``naogait compare``, ``make demo``): simulate gaits, tabulate, report."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from naogait.engine.motion import Command
from naogait.engine.params import EngineParams
from naogait.files import to_json, write_atomic
from naogait.pipeline import GaitLike, GaitRun, run_many
from naogait.report.compare import explanation, table, verdict
from naogait.report.defaults import DEFAULT_GAITS, DEFAULT_TRIALS
from naogait.robustness.report import RobustnessReport, robustness
from naogait.sim.config import SimConfig


@dataclass(frozen=True)
class Comparison:
    """The runs, the table (one row per gait), the explanation and the robustness reports of
    a comparison (empty when no trials were asked)."""

    runs: list[GaitRun]
    rows: list[dict[str, object]]
    explanation: str
    robustness: list[RobustnessReport]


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
    if engine is not None:
        rows.append(_engine_row(engine, cfg, threads, trials, pushes, seed, progress, reports))
    text = " ".join(t for t in (explanation(rows), verdict(rows)) if t)
    return Comparison(runs, rows, text, reports)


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
) -> dict[str, object]:
    """The engine's row (and its robustness report, appended to ``reports``)."""
    from naogait.engine.evaluate import engine_robustness
    from naogait.report.engine_row import engine_row

    commands, params, name = engine
    row = engine_row(commands, name, params, cfg)
    if trials > 0:
        rep = engine_robustness(
            commands, trials, seed, None, params, cfg, threads, pushes, progress, name
        )
        reports.append(rep)
        row |= robustness_columns(rep)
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


def write_comparison(c: Comparison, folder: str | Path) -> list[Path]:
    """``index.html`` (self-contained) and ``table.json`` into ``folder`` (created)."""
    from naogait.report.compare_html import html_report

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    return [
        write_atomic(out / "index.html", html_report(c.runs, c.rows, c.robustness)),
        write_atomic(out / "table.json", to_json({"rows": c.rows, "explanation": c.explanation})),
    ]
