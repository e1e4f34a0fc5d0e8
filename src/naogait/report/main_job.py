"""The main job (``naogait compare``, ``make demo``): simulate gaits, tabulate, report."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from naogait.files import to_json, write_atomic
from naogait.pipeline import GaitLike, GaitRun, run_many
from naogait.report.compare import explanation, table
from naogait.sim.config import SimConfig

#: The gaits of the thesis's chapter 7, compared by default.
DEFAULT_GAITS = ("aldebaran", "double-support", "optimized")


@dataclass(frozen=True)
class Comparison:
    """The runs, the table (one row per gait) and the explanation of a comparison."""

    runs: list[GaitRun]
    rows: list[dict[str, object]]
    explanation: str


def compare(
    gaits: Sequence[GaitLike] = DEFAULT_GAITS,
    cfg: SimConfig | None = None,
    threads: int = 2,
) -> Comparison:
    """Simulate and compare gaits (thesis chapter 7)."""
    runs = run_many(list(gaits), cfg, threads)
    rows = table(runs, cfg)
    return Comparison(runs, rows, explanation(rows))


def write_comparison(c: Comparison, folder: str | Path) -> list[Path]:
    """``index.html`` (self-contained) and ``table.json`` into ``folder`` (created)."""
    from naogait.report.compare_html import html_report

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    return [
        write_atomic(out / "index.html", html_report(c.runs, c.rows)),
        write_atomic(out / "table.json", to_json({"rows": c.rows, "explanation": c.explanation})),
    ]
