"""``naogait optimize --method nsga2|tpe|cmaes``: outputs, resume, one-line refusals that leave
the results file intact."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from naogait.cli.main import main
from naogait.gait.io import load_gait_file


@pytest.mark.slow
def test_nsga2_writes_front_and_best_gaits_and_resumes(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    out = tmp_path / "o"
    argv = ["optimize", "--method", "nsga2", "--gait", "aldebaran", "--budget", "16"]
    argv += ["--batch", "8", "--seed", "3", "--out", str(out), "--json"]
    assert main(argv) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["objectives"] == ["speed", "delta_w", "cost_of_transport"]
    assert info["evaluated"] == 16 and 0 < info["simulated"] <= 16 and info["front"]
    assert {r["gait"] for r in info["references"]} == {"aldebaran", "double-support", "optimized"}
    for name in info["best"]:
        params, _ = load_gait_file(out / f"best_{name}.toml")
        assert params.T2 > 0
    assert (out / "front.png").stat().st_size > 10_000
    html = (out / "front.html").read_text()
    assert "<table" in html and "data:image/png;base64" in html
    # headings in words and units, the parameters in the thesis's units
    assert "speed [m/s]" in html and "cruise step duration [s]" in html and "speed_m_s" not in html
    lines = (out / "results.jsonl").read_text().splitlines()
    assert main(argv) == 0  # resume: every point read back
    again = json.loads(capsys.readouterr().out)
    assert again["simulated"] == 0 and again["front"] == info["front"]
    assert (out / "results.jsonl").read_text().splitlines()[: len(lines)] == lines


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        (["--objective", "fastness"], "fastness"),
        (["--params", "stride"], "stride"),
        (["--params", "T2,dx_p", "--bounds", "0.4:0.3,20:60"], "empty or inverted"),
        (["--params", "T2,dx_p", "--bounds", "0.3:0.4"], "one (low, high) per parameter"),
        (["--budget", "4"], "at least two batches"),
        (["--constraint", "survival>>1"], "survival"),
        (["--method", "cmaes", "--objective", "speed,delta_w"], "one objective"),
        (["--backend", "local", "--address", "auto"], "is for --backend ray"),
    ],
)
def test_bad_input_one_line_exit_2_results_intact(
    extra: list[str], match: str, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    out = tmp_path / "o"
    out.mkdir()
    kept = '{"x": [1.0], "objective": 2.0}\n'
    (out / "results.jsonl").write_text(kept)
    argv = ["optimize", "--method", "nsga2", "--gait", "aldebaran", "--out", str(out), *extra]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert match in err and len(err.splitlines()) == 1
    assert (out / "results.jsonl").read_text() == kept
