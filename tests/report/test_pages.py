"""The report's pages: the summary opens with the verdict, then the replay, then the tables;
a card per gait, linked; table.json with the columns, the verdict and the conditions (run,
naogait's version, the simulation model's digest); the size budget (1 MB per simulated
walk-minute); no empty push plot without pushes; ``naogait report GAIT``."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from naogait.cli.main import main
from naogait.report.main_job import Comparison, compare, write_comparison
from naogait.version import __version__


@pytest.fixture(scope="module")
def comparison() -> Comparison:
    return compare(["aldebaran", "fast"], trials=4, pushes=False)


@pytest.fixture(scope="module")
def folder(comparison: Comparison, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The report folder, written once for the module's tests (about 9 s)."""
    out = tmp_path_factory.mktemp("report")
    write_comparison(comparison, out)
    return out


def test_summary_verdict_first_and_cards_linked(folder: Path) -> None:
    tmp_path = folder
    page = (tmp_path / "index.html").read_text()
    order = [page.index(s) for s in ('id="verdict"', "naogait-replay", "The tables", "Findings")]
    assert order == sorted(order)
    assert re.search(r"<strong>(aldebaran|fast)</strong> wins \d of \d criteria", page)
    for name in ("aldebaran", "fast"):
        assert f'href="gaits/{name}.html"' in page
        card = (tmp_path / "gaits" / f"{name}.html").read_text()
        assert 'href="../index.html"' in card and f"{name}: gait card" in card
        assert "pelvis lateral sway (W1)" in card and "<code>dy_p</code>" in card
        assert card.count("data:image/png;base64,") == 6  # ZMP, joints, torques, robustness,
        # energy, postures
    info = json.loads((tmp_path / "table.json").read_text())
    assert info["verdict"].startswith("Verdict — ") and info["columns"][0]["key"] == "gait"
    assert f"naogait {__version__}" in info["conditions"] and "open loop" in info["conditions"]
    assert re.search(r"simulation model [0-9a-f]{16}", info["conditions"])
    assert all("heading_error_rad" in r and r["t_fall_s"] is None for r in info["rows"])


def test_pages_hold_the_size_budget(comparison: Comparison, folder: Path) -> None:
    """At most 1 MB per simulated walk-minute in a page (the issue's budget; three.js is the
    folder's shared script, not in a page): measured 0.52 MB/min for the summary of these two
    walks, 0.48 and 0.83 for their cards."""
    tmp_path = folder
    minutes = {str(r["gait"]): float(r["duration_s"]) / 60 for r in comparison.rows}  # type: ignore[arg-type]
    summary = (tmp_path / "index.html").stat().st_size
    assert summary <= 1e6 * sum(minutes.values()), summary
    for name, m in minutes.items():
        size = (tmp_path / "gaits" / f"{name}.html").stat().st_size
        assert size <= 1e6 * m, (name, size)


def test_no_push_search_no_polar_plot(comparison: Comparison) -> None:
    from naogait.report.robustness_figures import robustness_figure

    fig = robustness_figure(comparison.robustness)
    assert len(fig.axes) == 1  # survival only (was an empty polar plot)


def test_report_verb_writes_one_card(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "card.html"
    argv = ["report", "fast", "--trials", "0", "--out", str(out)]
    assert main(argv) == 0
    page = out.read_text()
    assert "fast: gait card" in page and "← the comparison" not in page
    assert page.count("data:image/png;base64,") == 5  # no trials: no robustness figure
    assert "card: " in capsys.readouterr().out
    assert main(argv) == 2  # exists: --force to overwrite
    assert "exists (--force to overwrite)" in capsys.readouterr().err
    assert main([*argv[:-1], str(tmp_path / "card.png")]) == 2
