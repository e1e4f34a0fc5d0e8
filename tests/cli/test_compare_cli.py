"""The main job: ``naogait compare`` and its report."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from naogait.cli.main import main


def test_compare_default_gaits(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    assert main(["compare", "--out", str(tmp_path), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    rows = {r["gait"]: r for r in info["rows"]}
    assert set(rows) == {"aldebaran", "double-support", "optimized"}
    for r in rows.values():
        assert r["fell"] is False and r["distance_m"] > 0.7
        assert len(r["delta_k_sim_mm"]) > 20
    # the model-ZMP ordering of the thesis (Table 7.3), as measured
    model = {g: r["delta_w_model_R_mm"] + r["delta_w_model_L_mm"] for g, r in rows.items()}
    assert model["aldebaran"] > model["double-support"] > model["optimized"]
    assert "Measured ordering" in info["explanation"]
    page = (tmp_path / "index.html").read_text()
    assert page.count("data:image/png;base64,") >= 6 and "Table 7.3" in page
