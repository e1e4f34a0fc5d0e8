"""``naogait export --excitation``: the identification folder, its script on the fake NAOqi
with the robot on a stand (the recording it writes is the one ``naogait sysid`` reads and
fits), and its refusals. The fake's stand is the identification's own model (the torso fixed,
tests/export/fake_stand.py) with the nominal servos: the script's recording, fitted, finds the
fake's latency (none) and fits the recording to 0.5 mrad (the encoders exact) — but its knee
kp comes out 2.2 times the truth (554 for 250 N m/rad; 750, the bound, with kd = 0): the
hanging knee's kp barely shows in the encoder, and the 0.1-mrad difference between the
DCM's path through the script's keyframes and the fit's linear interpolation of the recorded
commands moves it (docs/sysid.md, "What the fake stand shows"). The test holds the numbers to
their ranges; the round trip with the robot's noise, quantisation and latency through the
fit's own interpolation is the synthetic one, tests/sysid/test_fit.py."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.export.excitation import KEYS, script_name
from tests.export.fake_naoqi import FakeRobot, read_log, run_script
from tests.export.fake_stand import FakeStand


def _export(tmp_path: Path, joints: str = "LKneePitch", sdk: str = "naoqi") -> Path:
    out = tmp_path / f"ex_{sdk}"
    assert main(["export", "--excitation", joints, "--naoqi", str(out), "--sdk", sdk]) == 0
    return out


def _robot(folder: Path) -> FakeRobot:
    spec = json.loads((folder / "excitation.json").read_text())
    from naogait.model.posture import posture

    q0 = posture("walk_init").copy()
    return FakeStand(q0) if spec else FakeRobot(None, q0=q0)


def _record(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, sdk: str) -> tuple[Path, Path]:
    folder = _export(tmp_path, sdk=sdk)
    fake = _robot(folder)
    rec = tmp_path / "excitation.csv"
    code = run_script(folder, script_name(sdk), fake, monkeypatch, ["--out", str(rec)], "STAND")
    assert code == 0
    assert [e for e in fake.events if e.startswith("stiffness")] == ["stiffness 1", "stiffness 0"]
    assert "rest" not in fake.events  # never rest on a stand: the legs would fold
    return folder, rec


@pytest.mark.parametrize("sdk", ["naoqi", "qi"])
def test_the_script_records_every_10_ms(
    sdk: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    folder, rec = _record(tmp_path, monkeypatch, sdk)
    rows = read_log(rec)
    spec = json.loads((folder / "excitation.json").read_text())
    assert len(rows[0]) == 1 + len(KEYS)
    assert abs(len(rows) - spec["duration_s"] / 0.01) < 5
    assert np.allclose(np.diff([r[0] for r in rows]), 0.01, atol=1e-6)
    from naogait.export.recordings import read_recording

    r = read_recording(rec)
    r.require("commands")  # what sysid needs: every leg joint's encoder and command


@pytest.mark.slow
def test_sysid_fits_the_scripts_recording(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _, rec = _record(tmp_path, monkeypatch, "naoqi")
    profile = tmp_path / "robot.toml"
    args = ["sysid", str(rec), "--joints", "LKneePitch", "--out", str(profile), "--json"]
    capsys.readouterr()
    assert main(args) == 0
    fit = json.loads(capsys.readouterr().out)["joints"]["LKneePitch"]
    from naogait.sysid.fit import nominal

    nom = nominal("LKneePitch")
    assert 0.2 * nom.kp <= fit["kp"] <= 3.0 * nom.kp and fit["latency_ticks"] == 0
    assert fit["residual_rad"] < 0.001  # measured 0.89 mrad (the whole segment's RMS)
    assert fit["torque_limit_reached"] is True  # the knee's ramps saturate it
    from naogait.model.profile import load_profile

    assert load_profile(profile).joints["LKneePitch"].kp == pytest.approx(fit["kp"], rel=1e-12)


def test_the_script_refuses_a_robot_on_its_feet_unconfirmed_hot_or_limp(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = _export(tmp_path)
    from naogait.model.posture import posture

    out = ["--out", str(tmp_path / "excitation.csv")]
    on_floor = FakeRobot(None, q0=posture("walk_init"))
    assert run_script(folder, script_name("naoqi"), on_floor, monkeypatch, out, "STAND") == 2
    assert "stand" in capsys.readouterr().err and not on_floor.events
    held = _robot(folder)
    assert run_script(folder, script_name("naoqi"), held, monkeypatch, out, "yes") == 2
    assert "not confirmed" in capsys.readouterr().err and not held.events
    hot = _robot(folder)
    hot.temperature = 60.0  # above the identification's start limit (55 deg C)
    assert run_script(folder, script_name("naoqi"), hot, monkeypatch, out, "STAND") == 2
    assert "hot" in capsys.readouterr().err
    limp = _robot(folder)
    limp.stiffness, limp.limp = 0.0, True  # its boards do not take the stiffness
    assert run_script(folder, script_name("naoqi"), limp, monkeypatch, out, "STAND") == 3
    assert "stiffness is 0.00" in capsys.readouterr().err
    assert "stiffness 0" in limp.events and "walk" not in limp.events  # never excited


def test_export_misuse_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = str(tmp_path / "x")
    for args, needle in (
        (["--excitation", "legs", "--ip", "nao.local"], "127.0.0.1"),
        (["--excitation", "LKnee"], "leg motors"),
        (["--excitation", "LKneePitch,LKneePitch"], "distinct"),
        (["fast", "--excitation", "legs"], "GAIT"),
        (["--excitation", "legs", "--engine"], "--engine"),
        (["--excitation", "legs", "--velocity", "0.1,0,0"], "--velocity"),
    ):
        assert main(["export", *args, "--naoqi", out]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and needle in err, err
    assert not Path(out).exists()


def test_the_excitation_stays_within_range_and_speed() -> None:
    """Every target within its range less the margin and no faster than the joint (exact)."""
    from naogait.export.excitation import check_excitation
    from naogait.model import constants as c
    from naogait.sysid.excitation import RANGE_MARGIN, excitation
    from naogait.sysid.stand import LEG_MOTORS

    _, q = excitation(LEG_MOTORS)
    check_excitation(q)
    legs = [c.JOINT_INDEX[j] for j in c.ALL_LEG_JOINTS]
    assert (q[:, legs] >= c.LOWER[legs] + RANGE_MARGIN - 1e-12).all()
    bad = q.copy()
    bad[100, c.JOINT_INDEX["LKneePitch"]] = c.UPPER[c.JOINT_INDEX["LKneePitch"]]
    from naogait.errors import UnsafeTrajectoryError

    with pytest.raises(UnsafeTrajectoryError):
        check_excitation(bad)
    assert np.isfinite(q).all()
