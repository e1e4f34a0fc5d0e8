"""The engine's row of the comparison: the planned-only columns empty, its walk's figures
filled from its simulation, in the text table, the HTML page and the verdict; the verb's
misuse. Tolerances: exact (the row's own figures, recomputed)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from naogait.cli.main import main
from naogait.engine.motion import straight
from naogait.engine.params import EngineParams
from naogait.report.columns import text_tables
from naogait.report.compare_html import html_report
from naogait.report.engine_row import PLANNED_ONLY
from naogait.report.main_job import compare
from naogait.report.verdict import verdict


def test_the_engine_row_beside_a_gait(tmp_path: Path) -> None:
    c = compare(["aldebaran"], trials=0, engine=(straight(0.07), EngineParams(), "engine 0.07"))
    gait, eng = c.rows
    assert eng["run"] == "engine" and eng["gait"] == "engine 0.07" and gait["run"] == "open loop"
    assert all(eng[k] is None for k in PLANNED_ONLY)
    assert all(eng[f"delta_w_{k}_R_mm"] is None for k in ("model", "sim", "fsr", "naoqisim"))
    assert set(gait) <= set(eng) | {"delta_k_sim_mm"}  # every column of a gait is in the row
    assert not eng["fell"] and eng["distance_m"] > 0.1  # type: ignore[operator]
    assert eng["speed_m_s"] == pytest.approx(eng["distance_m"] / 10.5)  # type: ignore[operator]
    assert eng["energy_per_m_j"] == pytest.approx(eng["energy_j"] / eng["distance_m"])  # type: ignore[operator]
    walk = text_tables(c.rows).split("\n\n")[0].splitlines()  # the walk's table first
    assert walk[0] == "The walk" and walk[-1].startswith("engine 0.07")
    assert walk[-1].split()[2:4] == ["engine", "online"]  # simulated as, generator
    stability = text_tables(c.rows).split("\n\n")[1].splitlines()
    assert stability[-1].split()[2] == "-"  # no plan: no delta_w* of its own
    assert "survival" not in text_tables(c.rows)  # no trials, no column
    assert "energy per metre walked" in verdict(c.rows)
    assert "online walk engine" in c.explanation
    page = html_report(c.runs, c.rows, c.robustness, extra=c.extra_walks)
    assert "engine 0.07" in page and "online engine" in page
    data = page.split('id="naogait-replay-data">', 1)[1].split("</script>", 1)[0]
    walks = json.loads(data)  # the engine's walk is in the replay, with the steps it took
    assert [w["name"] for w in walks] == ["aldebaran", "engine 0.07"]
    assert walks[1]["duration"] == pytest.approx(eng["duration_s"], abs=0.05)
    assert len(walks[1]["footprints"]) == eng["steps"]
    assert math.isfinite(float(eng["charge_a_s"]))  # type: ignore[arg-type]
    # the report folder: the engine's card beside the gait's, linked from the summary
    from naogait.report.main_job import write_comparison

    write_comparison(c, tmp_path / "rep")
    index = (tmp_path / "rep" / "index.html").read_text()
    assert 'href="gaits/engine_0.07.html"' in index and 'href="gaits/aldebaran.html"' in index
    card = (tmp_path / "rep" / "gaits" / "engine_0.07.html").read_text()
    assert "engine 0.07: engine card" in card and "<img" in card
    responses = card.split("Commands, and the steps each took", 1)[1].split("</table>", 1)[0]
    assert responses.count("<tr>") == 1 + 2  # the header, the stand and the walk command
    assert "held without a step" in responses and "0.070" in responses
    assert "<code>step_time</code>" in card and "s, one step" in card


def test_the_footprints_figure_draws_every_sole() -> None:
    from naogait.report.engine_page import footprints_figure

    taken = [("left", 0.0, 0.06, 0.0), ("right", 0.1, -0.06, 0.1)]
    fig = footprints_figure(taken, [("left", 0.0, 0.06, 0.0)])
    (ax,) = fig.axes  # type: ignore[attr-defined]
    assert len(ax.patches) == 3 and "2 footprints taken" in ax.get_title()


def test_compare_engine_misuse_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = ["--out", str(tmp_path / "r"), "--trials", "0"]
    for args, needle in (
        (["compare", "aldebaran", "--velocity", "0.1,0,0", *out], "go with --engine"),
        (["compare", "aldebaran", "--engine", "--velocity", "0,0,0", *out], "does not walk"),
        (["compare", "aldebaran", "--engine", "--closed-loop", *out], "closes its own loop"),
    ):
        capsys.readouterr()
        assert main(args) == 2
        err = capsys.readouterr().err
        assert needle in err and err.count("\n") == 1, err
    assert not (tmp_path / "r").exists()


def test_the_text_tables_have_survival_with_its_interval() -> None:
    rows = [
        {"gait": "a", "run": "open loop", "thesis_F_eR_F_eL_mm": None, "fell": False,
         "distance_m": 1.0, "speed_m_s": 0.1, "energy_j": 80.0, "charge_a_s": 160.0,
         "delta_w_model_R_mm": 40.0, "delta_w_model_L_mm": 41.0, "delta_w_sim_R_mm": 60.0,
         "delta_w_sim_L_mm": 61.0, "delta_w_naoqisim_R_mm": 45.0, "delta_w_naoqisim_L_mm": 46.0,
         "survival_rate": 0.77, "survival_ci95": (0.705, 0.825)},
    ]  # fmt: skip
    tables = text_tables(rows).split("\n\n")  # type: ignore[arg-type]
    robust = next(t for t in tables if t.startswith("Robustness")).splitlines()
    assert "survival [% (95 % CI)]" in robust[1] and robust[2].split()[1:] == ["77", "(70-82)"]
    assert "open loop" in tables[0]
