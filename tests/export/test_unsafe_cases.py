"""The seven unsafe exports of issue #25, each refused with one line and exit code 2, or, with
``--force`` where forceable, exported with the forced check recorded in ``walk.json`` and
``manifest.json`` (the script announces it and asks for confirmation:
tests/export/test_robot_scripts.py)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from naogait.cli.main import main
from naogait.export.naoqi import standing_angles
from naogait.gait.floor import Floor


def _refused(capsys: pytest.CaptureFixture[str], args: list[str], needle: str) -> None:
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err, err


def _forced(out: Path, needle: str) -> dict[str, object]:
    walk = json.loads((out / "walk.json").read_text())
    manifest = json.loads((out / "manifest.json").read_text())
    assert any(needle in v for v in walk["forced_violations"]), walk["forced_violations"]
    assert manifest["forced"] == walk["forced_violations"]
    return manifest


def test_runaway_gains_and_disabled_aborts_never_reach_the_robot(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    gains = tmp_path / "g.toml"
    gains.write_text("[gyro]\nankle_pitch = 1e6\nankle_roll = 1e6\nhip_roll = 1e6\n")
    aborts = tmp_path / "a.toml"
    aborts.write_text("[safety]\ntilt_deg = 89.9\nmin_standing_load_n = 0\n")
    out = tmp_path / "out"
    for ctl, needle in ((gains, "gyro_ankle_pitch"), (aborts, "safety_tilt = 89.9 deg")):
        for force in ([], ["--force"]):
            cmd = ["export", "aldebaran", "--naoqi", str(out), "--closed-loop", "--controller"]
            _refused(capsys, [*cmd, str(ctl), *force], needle)
            assert not out.exists()
    aborts.write_text("[safety]\nmin_standing_load_n = 0\n")
    cmd = ["export", "aldebaran", "--naoqi", str(out), "--closed-loop", "--controller", str(aborts)]
    _refused(capsys, [*cmd, "--force"], "safety_min_load = 0")


def test_a_loosened_fall_test_and_a_skipped_simulation(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    loose = tmp_path / "sim.toml"
    loose.write_text("fall_tilt_deg = 179\nfall_height = 0.01\n")
    out = tmp_path / "out"
    cmd = ["export", "elementary", "--naoqi", str(out)]
    _refused(capsys, [*cmd, "--sim-config", str(loose)], "falls in simulation at t = 1.2")
    _refused(capsys, [*cmd, "--no-sim-check"], "the simulation check was skipped")
    assert not out.exists()
    assert main([*cmd, "--no-sim-check", "--force"]) == 0
    manifest = _forced(out, "the simulation check was skipped")
    assert manifest["checks"] == {"simulated": False, "settings": {}}


def test_force_into_an_earlier_export_leaves_no_stale_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    assert main(["export", "fast", "--naoqi", str(out), "--closed-loop", "--force"]) == 0
    (out / "recording.csv").write_text("time\n0\n")  # the user's data
    assert main(["export", "double-support", "--naoqi", str(out), "--force"]) == 0
    names = {p.name for p in out.iterdir()}
    assert names == {
        "walk.json",
        "naogait_guard.py",
        "play_walk_naoqi.py",
        "manifest.json",
        "recording.csv",
    }
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["mode"] == "open-loop" and manifest["gait"] == "double-support"
    assert manifest["samples"] == 1451 and set(manifest["files"]) == names - {
        "manifest.json",
        "recording.csv",
    }


#: The fast gait of naogait 0.2 (the search with feedforward servos): its hip rolls need
#: 3.51 of the servos' 3.35 N m.
OLD_FAST = """base = "double-support"
T1 = 0.323
T2 = 0.323
T3 = 0.323
Td = 0.019
dx_p = 59.2
z_pini = 260.1
dy_p = { start = 16.65, cruise = 33.3, stop = 16.65 }
dz_f = 14.9
"""


@pytest.mark.parametrize(("gait", "needle"), [("oscillating", "torque"), ("old-fast", "torque")])
def test_planned_torques_over_the_servos_refuse(
    gait: str, needle: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    if gait == "old-fast":
        (tmp_path / "old_fast.toml").write_text(OLD_FAST)
        gait = str(tmp_path / "old_fast.toml")
    out = tmp_path / "out"
    _refused(capsys, ["export", gait, "--naoqi", str(out)], needle)
    assert main(["export", gait, "--naoqi", str(out), "--force"]) == 0
    _forced(out, "(limit 3.348 N m)")


def test_a_sloped_walk_needs_its_slope_confirmed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    plan = tmp_path / "w"
    assert main(["walk", "--slope", "4", "--to", "0.3,0,0", "--out", str(plan)]) == 0
    out = tmp_path / "out"
    cmd = ["export", str(plan / "plan.toml"), "--naoqi", str(out)]
    needle = "assumes a floor rising 4.0 deg toward 0 deg: confirm it with --slope 4,0"
    capsys.readouterr()
    assert main(cmd) == 2 and "refused to export" in capsys.readouterr().err
    assert not out.exists()
    _refused(capsys, [*cmd, "--slope", "3"], "planned for a floor rising 4.0 deg")
    # forced, the unconfirmed slope is one of the checks recorded ...
    assert main([*cmd, "--force"]) == 0
    _forced(out, needle)
    # ... and confirmed, it is not (the hip roll's torque on the slope still is: 3.6 N m)
    assert main([*cmd, "--slope", "4", "--force"]) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert not any("floor rising" in f for f in manifest["forced"])
    assert abs(manifest["floor"]["slope_rad"] - math.radians(4.0)) < 1e-12
    walk = json.loads((out / "walk.json").read_text())
    # StandInit leans 5.7 deg forward; an uphill floor turns the standing robot back by 4 deg
    flat = standing_angles(Floor())
    assert walk["standing_angles"][1] == pytest.approx(flat[1] - math.radians(4.0), abs=1e-9)
