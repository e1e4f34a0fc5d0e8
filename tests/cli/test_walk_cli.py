"""``naogait walk``: JSON fields, files, plan files for every verb, one-line refusals."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from naogait.cli.main import main


def test_walk_to_a_pose_writes_a_plan_every_verb_reads(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    out = tmp_path / "w"
    cmd = ["walk", "--to", "0.2,-0.1,-20", "--out", str(out), "--json", "--closed-loop"]
    assert main(cmd) == 0
    info = json.loads(capsys.readouterr().out)
    for key in ("target", "planned_final", "sim_final"):
        assert set(info[key]) == {"x_m", "y_m", "yaw_rad"}
    assert info["target"] == {"x_m": 0.2, "y_m": -0.1, "yaw_rad": round(math.radians(-20.0), 5)}
    assert info["fell"] is False and info["steps"] >= 4 and info["duration_s"] > 0
    assert set(info["delta_w_mm"]) == {"right", "left"}
    # closed loop, pure-PD servos
    assert info["error_m"] < 0.02 and info["error_rad"] < math.radians(2.0)
    assert json.loads((out / "walk.json").read_text()) == info
    assert (out / "walk.png").stat().st_size > 10_000
    plan = out / "plan.toml"
    assert "[[steps]]" in plan.read_text()
    for verb in (["gait"], ["joints"], ["zmp"]):
        assert main([*verb, str(plan), "--json"]) == 0
        capsys.readouterr()
    # the sideways step asks 3.6 of the hip roll's 3.35 N m: exported only when forced
    assert main(["export", str(plan), "--naoqi", str(tmp_path / "nq")]) == 2
    assert main(["export", str(plan), "--naoqi", str(tmp_path / "nq"), "--force"]) == 0
    assert (tmp_path / "nq" / "walk.json").exists()


def test_walk_from_a_velocity_on_a_slope(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["walk", "--velocity", "0.05,0,0", "--duration", "4", "--slope", "5,90"]) == 0
    text = capsys.readouterr().out
    assert "steps in" in text and "no fall" in text


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["--velocity", "0.3,0,0", "--duration", "5"],
            "step 1: forward step 0.15 m is beyond its limit 0.08 m",
        ),
        (
            ["--velocity", "0,0,60", "--duration", "5"],
            "deg is beyond its limit 18 deg (the coupled",
        ),
        (["--velocity", "0.1,0,0"], "--velocity needs --duration"),
        (["--to", "1,0"], "--to expects three comma-separated numbers"),
        (["--to", "0,0,200"], "yaw = 200 deg: must be within [-180, 180] deg"),
        (["--to", "0,0,0"], "nothing to walk"),
        (["--to", "0.5,0,0", "--slope", "15"], "slope = 15 deg: must be between 0 and 10 deg"),
        (["--to", "0.5,0,0", "--slope", "x"], "--slope"),
        (["--to", "0.5,0,0", "--duration", "3"], "--duration goes with --velocity"),
        (["--to", "0.5,0,0", "--gait", "nonexistent"], "nonexistent"),
    ],
)
def test_bad_walks_are_one_line_exit_2_and_write_nothing(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    out = tmp_path / "never"
    assert main(["walk", *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err
    assert not out.exists()


def test_a_plan_file_with_crossing_feet_is_refused(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    f = tmp_path / "cross.toml"
    steps = "".join(
        f'\n[[steps]]\nside = "{s}"\nx = {x}\ny = {y}\nyaw = 0.0\nduration = 0.5\n'
        "double_support = 0.0\nlift = 20.0\n"
        for s, x, y in (("left", 50.0, 50.0), ("right", 50.0, 20.0))
    )
    f.write_text('base = "aldebaran"\nname = "cross"\n' + steps)
    assert main(["simulate", str(f)]) == 2
    assert "step 2: sole clearance" in capsys.readouterr().err
