"""``export --engine``: the folder holds the engine's robot code byte for byte; the script
runs it on a fake NAOqi backed by the MuJoCo Nao and sends, for the sensor stream it read,
the targets of the robot code (1e-12 rad: the same code) and of the simulation's engine
(1e-12 rad: its IK is the robot's compiled, tests/engine/test_legs_kernel.py); it walks as the
simulation does;
the export refuses what it must, and the script aborts an overrunning loop. (Each of the
guard's robot-side checks: tests/export/test_robot_scripts.py.)"""

from __future__ import annotations

import inspect
import json
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.engine import core, robot
from naogait.engine.export import MODULES, script_name
from naogait.engine.motion import EngineMotion
from naogait.engine.params import EngineParams
from naogait.engine.run import run_engine
from naogait.export.folder import read_manifest
from naogait.model import constants as c
from naogait.sim.config import SimConfig
from naogait.sim.motion import Sensors
from tests.export.fake_naoqi import FakeRobot, read_log, run_script

LEGS = [c.JOINT_INDEX[j] for j in c.ALL_LEG_JOINTS]


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("engine") / "nao"
    cmd = ["export", "--engine", "--velocity", "0.1,0,0", "--duration", "3", "--naoqi", str(out)]
    assert main(cmd) == 0
    return out


def test_the_folder_holds_the_engine_code_and_its_manifest(folder: Path) -> None:
    for name, module in MODULES.items():
        assert (folder / "naogait_engine" / f"{name}.py").read_text() == inspect.getsource(module)
    m = read_manifest(folder)
    assert m["mode"] == "engine" and "naogait_engine/robot.py" in m["files"]
    assert m["simulated_walk"]["fell"] is False and m["forced"] == []
    spec = json.loads((folder / "engine.json").read_text())
    assert spec["params"]["latency"] == 0.0  # the robot's latency is real
    assert spec["commands"][-1] == [3.5, 0.0, 0.0, 0.0] and spec["duration"] == 6.5
    assert "DEFAULT_IP = '127.0.0.1'" in (folder / script_name("naoqi")).read_text()


def _replay(spec: dict, walk: dict, log: list[list[float]]) -> float:  # type: ignore[type-arg]
    """The targets a fresh robot-code engine gives for the logged readings: the largest
    difference from the logged targets [rad]."""
    e = core.WalkEngine(spec["params"], spec["limits"], spec["centroid"], spec["com_offset"])
    bot = robot.EngineRobot(e, spec["body"], spec["gains"], 0)
    bot.sent = list(walk["initialPosture"])
    sched = robot.Commands(spec["commands"], spec["goal"], spec["goal_time"])
    worst = 0.0
    for row in log:
        sched.apply([e], row[0])
        q = bot.tick(row[1:25])
        worst = max(worst, float(np.abs(np.array(q) - row[25:49]).max()))
    return worst


def _simulated(spec: dict, log: list[list[float]]) -> float:  # type: ignore[type-arg]
    """The simulation's engine (batch IK) on the logged readings: the largest difference
    from the logged targets [rad]."""
    m = EngineMotion(
        [tuple(x) for x in spec["commands"]],
        spec["duration"],
        EngineParams(**spec["params"]),
    )  # type: ignore[arg-type]
    m.reset(1, 0.002, 5)
    worst = 0.0
    for row in log:
        q = np.zeros((1, c.N_JOINTS))
        q[0, LEGS] = row[1:13]
        r = np.array([row[1:25]])
        s = Sensors(q, np.c_[r[:, 14:16], [[0.0]]], r[:, 12:14], np.zeros((1, 3)), r[:, 16:24])
        out = m.tick(s, np.array([row[0]]))
        worst = max(worst, float(np.abs(out.q[0, 0] - row[25:49]).max()))
    return worst


@pytest.mark.parametrize("sdk", ["naoqi", "qi"])
def test_the_script_runs_the_engine_and_walks_as_simulated(
    sdk: str, folder: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    if sdk == "qi":  # the same folder, exported for NAOqi 2.9
        folder = tmp_path / "qi"
        cmd = ["export", "--engine", "--velocity", "0.1,0,0", "--duration", "3"]
        assert main([*cmd, "--naoqi", str(folder), "--sdk", "qi"]) == 0
    spec = json.loads((folder / "engine.json").read_text())
    walk = json.loads((folder / "walk.json").read_text())
    fake = FakeRobot(None, q0=walk["initialPosture"])
    fake.sensor_delay = EngineParams().latency  # the delay the simulation's engine models
    log_file = tmp_path / "log.csv"
    code = run_script(folder, script_name(sdk), fake, monkeypatch, ["--log", str(log_file)])
    assert code == 0 and fake.rested
    log = read_log(log_file)
    assert len(log) == round(spec["duration"] / 0.01) == fake.commands
    assert _replay(spec, walk, log) < 1e-12  # the same code, the same targets
    assert _simulated(spec, log) < 1e-12  # the simulation's engine: the robot's IK compiled
    # and it walks as the export's simulation of it (the sensing delay modelled, PD servos)
    params = EngineParams(**{**spec["params"], "latency": fake.sensor_delay})
    sim = run_engine([tuple(x) for x in spec["commands"]], spec["duration"], params)  # type: ignore[misc]
    w = sim.walk(0, SimConfig())
    start = len(fake.torso) - len(log) - 1
    s = sim.run.sensors[0, sim.run.n_settle :]
    x = sim.sim.sensor(s, "torso_pos")[:: round(0.01 / SimConfig().timestep), 0]
    n = round(3.0 / 0.01)  # at the stop command (the stop's closing steps may differ by one)
    walked = fake.torso[start + n][0] - fake.torso[start][0], x[n] - x[0]
    assert not w.fell and abs(walked[0] - walked[1]) < 0.05  # measured 2.7 cm


def _refused(capsys: pytest.CaptureFixture[str], args: list[str], needle: str) -> None:
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err, err


def test_what_the_engine_export_refuses(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    walk = ["--velocity", "0.1,0,0", "--duration", "2"]
    base = ["export", "--engine", *walk, "--naoqi", str(out)]
    _refused(capsys, [*base, "--ip", "nao.local"], "runs on the robot itself")
    _refused(capsys, ["export", "aldebaran", *base[1:]], "not both")
    _refused(capsys, ["export", *walk, "--naoqi", str(out)], "go with --engine")
    _refused(capsys, [*base, "--closed-loop"], "--closed-loop is not for --engine")
    _refused(capsys, ["export", "--engine", "--naoqi", str(out)], "--engine needs --velocity")
    hot = tmp_path / "e.toml"
    hot.write_text("fall_tilt = 1.0\n")  # 57 deg: the guard's ceiling is 45
    for force in ([], ["--force"]):
        _refused(capsys, [*base, "--engine-config", str(hot), *force], "not exported even with")
    _refused(capsys, [*base, "--no-sim-check"], "the simulation check was skipped")
    assert not out.exists()  # nothing written by any refusal
    strict = tmp_path / "sim.toml"
    strict.write_text("fall_tilt_deg = 1\n")  # a stricter fall test: a 1-deg tilt "falls"
    _refused(capsys, [*base, "--sim-config", str(strict)], "falls in simulation at t = 1.")
    assert not out.exists()


def test_an_overrunning_loop_and_a_changed_file_stop_the_script(
    folder: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    walk = json.loads((folder / "walk.json").read_text())
    log = tmp_path / "log.csv"
    fake = FakeRobot(None, q0=walk["initialPosture"])
    fake.sensor_delay = EngineParams().latency
    fake.read_delay = 0.012  # every ALMemory read takes 12 ms: some ticks come late
    assert run_script(folder, script_name("naoqi"), fake, monkeypatch, ["--log", str(log)]) == 0
    times = np.array(read_log(log))[:, 0]
    assert len(times) < 650 and np.diff(times).max() == pytest.approx(0.02)  # ticks skipped
    fake = FakeRobot(None, q0=walk["initialPosture"])
    fake.read_delay = 0.03  # 30 ms: every tick late
    assert run_script(folder, script_name("naoqi"), fake, monkeypatch, ["--log", str(log)]) == 3
    assert "ticks in a row started" in capsys.readouterr().err and fake.rested
    assert len(read_log(log)) == 5  # the first tick and 4 late ones: the log is kept
    changed = tmp_path / "changed"
    main(
        ["export", "--engine", "--velocity", "0.1,0,0", "--duration", "2", "--naoqi", str(changed)]
    )
    core_file = changed / "naogait_engine" / "core.py"
    core_file.write_text(core_file.read_text().replace("CATCH_MISS = 0.01", "CATCH_MISS = 0.1"))
    fake = FakeRobot(None, q0=walk["initialPosture"])
    assert run_script(changed, script_name("naoqi"), fake, monkeypatch) == 2
    assert "naogait_engine/core.py differs" in capsys.readouterr().err and not fake.commands


def test_a_servo_held_at_its_torque_limit_is_found() -> None:
    """The engine with 0.24-s steps at 0.3 m/s holds its hips and an ankle at their limits
    for longer than SATURATION_MAX (measured 0.16-0.33 s); at 0.1 m/s not."""
    from naogait.engine.export_checks import saturation
    from naogait.engine.motion import straight
    from naogait.export.limits import SATURATION_MAX

    cfg, short = SimConfig(), EngineParams(step_time=0.24)
    slow = saturation(run_engine(straight(0.1), 8.0, short, cfg, robot_ik=True), cfg)
    fast = saturation(run_engine(straight(0.3), 8.0, short, cfg, robot_ik=True), cfg)
    assert slow == [] and fast, (slow, fast)
    assert all("torque limit" in str(p) and f"at most {SATURATION_MAX:g} s" in str(p) for p in fast)
