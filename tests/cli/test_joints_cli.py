"""``naogait joints``: JSON, CSV, figure."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.model import constants as c


def test_joints_outputs(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    csv, png = tmp_path / "j.csv", tmp_path / "j.png"
    assert (
        main(
            [
                "joints",
                "oscillating",
                "--arm-swing",
                "8",
                "--csv",
                str(csv),
                "--plot",
                str(png),
                "--json",
            ]
        )
        == 0
    )
    info = json.loads(capsys.readouterr().out)
    assert info["ik_converged"] and info["limit_violations"] == []
    assert 0 < info["ik_error_max_rad"] < info["ik_tolerance_rad"]  # measured 0.57 deg
    data = np.genfromtxt(csv, delimiter=",", names=True)
    assert data.dtype.names == ("time", *c.JOINT_NAMES)
    assert np.array_equal(data["LHipYawPitch"], data["RHipYawPitch"])
    assert png.stat().st_size > 10_000


def test_joints_reports_velocity_violations(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    fast = tmp_path / "fast.toml"
    fast.write_text(
        'base = "elementary"\nns = 4\nT1 = 0.1\nT2 = 0.1\nT3 = 0.1\ndx_p = 40\ndz_f = 30\n'
    )
    assert main(["joints", str(fast), "--json"]) == 0
    kinds = {v["kind"] for v in json.loads(capsys.readouterr().out)["limit_violations"]}
    assert "velocity" in kinds
