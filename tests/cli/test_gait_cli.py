"""``naogait gait``: JSON summary, files, errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from naogait.cli.main import main


def test_gait_aldebaran_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["gait", "aldebaran", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["steps"] == 27
    assert info["duration_s"] == pytest.approx(14.5)
    assert info["distance_m"] == pytest.approx(1.001)
    assert info["parameters"]["dy_p"]["cruise"] == pytest.approx(41.0)
    assert info["parameters"]["dz_f"]["cruise"] == pytest.approx(20.0)


def test_gait_files(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    png, csv, toml = tmp_path / "g.png", tmp_path / "g.csv", tmp_path / "g.toml"
    assert (
        main(["gait", "elementary", "--plot", str(png), "--csv", str(csv), "--toml", str(toml)])
        == 0
    )
    assert png.stat().st_size > 10_000
    rows = csv.read_text().splitlines()
    assert rows[0].startswith("t,phase,stage,pelvis_x") and len(rows) == 202
    assert main(["gait", str(toml), "--json"]) == 0  # the written file loads back
    capsys.readouterr()


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["gait", "nope"], "valid presets: elementary"),
        (["gait", "/no/such.toml"], "does not exist"),
        (["gait", "aldebaran", "--rate", "0"], "rate"),
    ],
)
def test_gait_errors(capsys: pytest.CaptureFixture[str], argv: list[str], needle: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err


def test_gait_file_with_unknown_key(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    f = tmp_path / "x.toml"
    f.write_text("ns = 4\nstride = 3\n")
    assert main(["gait", str(f)]) == 2
    assert "stride" in capsys.readouterr().err
