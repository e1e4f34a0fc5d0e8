"""``export --closed-loop``: the script runs naogait's controller code on a fake NAOqi backed
by the MuJoCo Nao, produces the same corrections as naogait's controller for the same sensor
stream, walks like naogait's closed-loop simulation, and stops safely."""

from __future__ import annotations

import csv
import inspect
import json
import runpy
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.control import core
from naogait.control.config import ControllerConfig
from naogait.export.closed_loop import CORE_FILE, export_closed_loop, script_name
from naogait.export.naoqi import ScriptParams
from naogait.pipeline import prepare
from naogait.sim.config import SimConfig
from naogait.sim.playback import simulate
from tests.export.fake_naoqi import FakeRobot, modules

QUIET = ControllerConfig(noise_gyro=0.0, noise_angle=0.0, noise_fsr=0.0)


def _run_script(
    folder: Path, sdk: str, robot: FakeRobot, monkeypatch: pytest.MonkeyPatch
) -> tuple[int, list[list[float]]]:
    for name, mod in modules(robot).items():
        monkeypatch.setitem(sys.modules, name, mod)
    monkeypatch.setattr(time, "time", robot.time)
    monkeypatch.setattr(time, "sleep", robot.sleep)
    log = folder / "log.csv"
    monkeypatch.setattr(sys, "argv", [script_name(sdk), "--log", str(log)])
    monkeypatch.delitem(sys.modules, "naogait_control", raising=False)
    with pytest.raises(SystemExit) as done:
        runpy.run_path(str(folder / script_name(sdk)), run_name="__main__")
    rows = list(csv.reader(log.open()))
    return int(done.value.code or 0), [[float(v) for v in r] for r in rows[1:]]


@pytest.mark.slow
@pytest.mark.parametrize("sdk", ["naoqi", "qi"])
def test_the_exported_controller_is_naogaits_and_walks_the_same(
    sdk: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    g = prepare("aldebaran")
    files = export_closed_loop(g.joints, tmp_path, sdk, ScriptParams(), QUIET)  # type: ignore[arg-type]
    assert (tmp_path / CORE_FILE).read_text() == inspect.getsource(core)  # the same code
    assert {f.name for f in files} >= {"walk.json", "control.json", CORE_FILE}
    robot = FakeRobot(g.joints)
    code, log = _run_script(tmp_path, sdk, robot, monkeypatch)
    assert code == 0 and robot.rested
    ticks = len(json.loads((tmp_path / "control.json").read_text())["references"]["phase"])
    assert len(log) == ticks and robot.commands == ticks
    # the same corrections for the same sensor stream (1e-9 rad)
    spec = json.loads((tmp_path / "control.json").read_text())
    r = spec["references"]
    ctl = core.Controller(
        spec["gains"],
        core.References(r["phase"], r["cop_x"], r["cop_y"], r["lift"], r["land"], r["swing"]),
    )
    for row in log:
        clock, corr = ctl.step(row[2:14])
        assert abs(clock - row[1]) < 1e-9
        assert np.abs(np.array(corr) - row[14:26]).max() < 1e-9
    assert np.abs(np.array(log)[:, 14:26]).max() > 1e-4  # it did correct
    # and it walks as naogait's closed-loop simulation of the robot (PD servos, no noise)
    sim = simulate(g.joints, SimConfig(feedforward=False, controller=QUIET))
    assert not sim.fell
    fake_final = robot.torso[-1][:2] - robot.torso[0][:2]
    # within 5 cm (measured 3.4 cm: the DCM-like interpolation lags the commands by a tick)
    assert np.abs(fake_final - sim.final_pose[:2]).max() < 0.05


def test_the_script_refuses_to_start_unless_the_robot_stands(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    g = prepare("aldebaran")
    export_closed_loop(g.joints, tmp_path, "naoqi", ScriptParams(), QUIET)
    robot = FakeRobot(g.joints)
    robot.getPostureFamily = lambda: "Sitting"  # type: ignore[method-assign]
    for name, mod in modules(robot).items():
        monkeypatch.setitem(sys.modules, name, mod)
    monkeypatch.setattr(sys, "argv", ["play.py", "--log", str(tmp_path / "l.csv")])
    with pytest.raises(SystemExit) as done:
        runpy.run_path(str(tmp_path / script_name("naoqi")), run_name="__main__")
    assert done.value.code == 2 and robot.commands == 0


def test_the_script_aborts_to_a_crouch_when_the_torso_tilts(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A 10 N s push 3 s into the walk: the tilt check fires before the robot is down, the
    robot rests (crouches) and the log ends there."""
    g = prepare("aldebaran")
    export_closed_loop(g.joints, tmp_path, "naoqi", ScriptParams(), QUIET)
    robot = FakeRobot(g.joints)
    robot.push = (3.0, 100.0)
    code, log = _run_script(tmp_path, "naoqi", robot, monkeypatch)
    assert code == 3 and robot.rested
    assert 300 < len(log) < 600
    last = log[-1]
    assert np.hypot(last[4], last[5]) > QUIET.safety_tilt * 0.9


def test_closed_loop_export_cli_and_bad_controller_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "nq"
    assert main(["export", "aldebaran", "--naoqi", str(out), "--closed-loop"]) == 0
    assert (out / script_name("naoqi")).exists() and (out / CORE_FILE).exists()
    capsys.readouterr()
    bad = tmp_path / "c.toml"
    for text, needle in (
        ("latency_ms = 15\n", "multiple of the 10 ms cycle"),
        ("[gyro]\nankle_pitch = -0.1\n", "must be >= 0"),
        ("[gyro]\nbogus = 1\n", "unknown key"),
        ("wobble = 1\n", "unknown key"),
    ):
        bad.write_text(text)
        assert main(["simulate", "aldebaran", "--closed-loop", "--controller", str(bad)]) == 2
        err = capsys.readouterr().err
        assert needle in err and "\n" not in err.strip()
    assert main(["simulate", "aldebaran", "--controller", str(bad)]) == 2
    assert "--controller goes with --closed-loop" in capsys.readouterr().err
