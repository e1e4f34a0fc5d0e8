"""``naogait export --excitation one-foot``: the one-foot identification folder, its script on
the fake NAOqi whose robot stands on naogait's simulated floor (tests/export/fake_naoqi.py:
the nominal servos, exact encoders), the recording that ``naogait sysid --one-foot`` fits, the
aborts and the refusals. Tolerances: the fitted kp within 2 % of the fake's 250 N m/rad for
every loaded motor (measured 248.8-250.2, latency 0: where the stand's fit of the same fake
is off by a factor of two, docs/sysid.md), the latency at most a tick; the recording every
10 ms to 1e-6 s."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.errors import UnsafeTrajectoryError
from naogait.export.one_foot import KEYS, export_one_foot, script_name
from naogait.export.script_params import ScriptParams
from naogait.model.actuation import ServoParams
from naogait.model.posture import posture
from tests.export.fake_naoqi import FakeRobot, read_log, run_script


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("one_foot") / "ex"
    assert main(["export", "--excitation", "one-foot", "--naoqi", str(out)]) == 0
    return out


def _robot() -> FakeRobot:
    return FakeRobot(None, q0=posture("walk_init").copy())


def test_the_script_records_and_sysid_fits_its_recording(
    folder: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys
) -> None:
    fake = _robot()
    rec = tmp_path / "one_foot.csv"
    code = run_script(folder, script_name("naoqi"), fake, monkeypatch, ["--out", str(rec)],
                      "ONEFOOT")  # fmt: skip
    assert code == 0, capsys.readouterr().err
    assert "rest" not in fake.events and "stiffness 0" not in fake.events  # it ends standing
    rows = read_log(rec)
    spec = json.loads((folder / "one_foot.json").read_text())
    assert len(rows[0]) == 1 + len(KEYS) and abs(len(rows) - spec["duration_s"] / 0.01) < 5
    assert np.allclose(np.diff([r[0] for r in rows]), 0.01, atol=1e-6)
    assert float(np.asarray(fake.torso)[-1, 2]) > 0.3  # standing at the end
    capsys.readouterr()
    assert main(["sysid", "--one-foot", str(rec), "--json"]) == 0
    fits = json.loads(capsys.readouterr().out)["one_foot"]
    for j, f in fits.items():
        assert abs(f["kp"] / ServoParams().joint_kp(j) - 1) < 0.02, (j, f["kp"])
        assert f["trusted"] and f["latency_ticks"] <= 1


def test_the_script_refuses_unconfirmed_hot_or_in_the_air(
    folder: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys
) -> None:
    out = ["--out", str(tmp_path / "r.csv")]
    held = _robot()
    assert run_script(folder, script_name("naoqi"), held, monkeypatch, out, "yes") == 2
    assert "not confirmed" in capsys.readouterr().err and not held.events
    hot = _robot()
    hot.temperature = 60.0  # above the start limit (55 deg C)
    assert run_script(folder, script_name("naoqi"), hot, monkeypatch, out, "ONEFOOT") == 2
    assert "hot" in capsys.readouterr().err
    sitting = _robot()
    sitting.family = "Sitting"
    assert run_script(folder, script_name("naoqi"), sitting, monkeypatch, out, "ONEFOOT") == 2
    assert "does not stand" in capsys.readouterr().err


def test_a_push_aborts_back_onto_both_feet(
    folder: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys
) -> None:
    fake = _robot()
    fake.push = (12.0, -60.0)  # 6 N s backward on one foot (the script starts at ~4 s)
    out = ["--out", str(tmp_path / "r.csv")]
    assert run_script(folder, script_name("naoqi"), fake, monkeypatch, out, "ONEFOOT") == 3
    assert "aborted, back on both feet" in capsys.readouterr().err
    assert len(read_log(tmp_path / "r.csv")) < 6000  # stopped early, its samples kept


def test_a_robot_too_weak_for_one_foot_is_refused(tmp_path: Path) -> None:
    from naogait.sysid.fit import nominal

    weak = {j: replace(nominal(j), torque_limit=0.6 * nominal(j).torque_limit)
            for j in ("LHipRoll", "RHipRoll")}  # fmt: skip
    with pytest.raises(UnsafeTrajectoryError, match="in simulation the torso tilts"):
        export_one_foot(tmp_path / "x", "naoqi", ScriptParams("127.0.0.1"),
                        ServoParams(joints=MappingProxyType(weak)))  # fmt: skip
    assert not (tmp_path / "x").exists()


def test_export_one_foot_misuse_is_one_line(tmp_path: Path, capsys) -> None:
    for args, needle in (
        (["--excitation", "one-foot", "--ip", "nao.local"], "127.0.0.1"),
        (["--excitation", "one-foot", "--engine"], "--engine"),
    ):
        assert main(["export", *args, "--naoqi", str(tmp_path / "x")]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and needle in err[0], err
