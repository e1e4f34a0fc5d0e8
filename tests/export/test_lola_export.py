"""``export --lola``: the Nao V6 through LoLA.

The client's msgpack codec against the ``msgpack`` package (exact, floats to float32); its
ALMemory view of LoLA's sensor map (exact indices); the three exports run on a fake LoLA
backed by the MuJoCo V6 (tests/export/fake_lola.py) in lockstep at the 12-ms cycle: the open
loop sends walk.json's angles at LoLA's clock, the controller and the engine the targets
their robot code gives for the logged sensor stream (1e-12 rad: the same code) and the
simulation's engine the same (1e-12 rad: the robot's IK compiled); the walks walk as simulated on
the V6 (5 cm); the refusals before anything moves (a hot, a flat-battery, a lifted robot, a
changed file), the aborts (an overrunning loop, a fall) ending in the crouch with the
stiffness off; and what the export itself refuses (one line, exit 2, nothing written).
"""

from __future__ import annotations

import inspect
import json
import math
import runpy
import struct
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import msgpack
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from naogait.cli.main import main
from naogait.control import core as control
from naogait.engine import core, robot
from naogait.engine.motion import EngineMotion
from naogait.engine.params import EngineParams
from naogait.export.folder import read_manifest
from naogait.export.guard import ANGLE_KEYS, BATTERY_KEY, FSR_KEYS, STATUS_KEYS, TEMPERATURE_KEYS
from naogait.export.safety import STAND_INIT
from naogait.lola import client as lola
from naogait.lola import codec, motions
from naogait.model import constants as c
from naogait.sim.motion import Sensors
from tests.export.fake_lola import FakeLola
from tests.export.fake_naoqi import read_log

LEGS = [c.JOINT_INDEX[j] for j in c.ALL_LEG_JOINTS]


# --- the codec -------------------------------------------------------------------------------
def _f32(x: float) -> float:
    return float(struct.unpack(">f", struct.pack(">f", x))[0])


_VALUES = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(2**63), 2**63 - 1)
    | st.floats(allow_nan=False, width=32)
    | st.text(max_size=40),
    lambda inner: st.lists(inner, max_size=20) | st.dictionaries(st.text(max_size=8), inner),
    max_leaves=30,
)


@settings(max_examples=150, deadline=None)
@given(_VALUES)
def test_the_clients_msgpack_is_msgpack(obj: Any) -> None:
    """Both ways against the msgpack package, exact (floats are float32 on LoLA's wire)."""
    assert msgpack.unpackb(codec.pack(obj), raw=False, strict_map_key=False) == obj
    wire = msgpack.packb(obj, use_single_float=True)
    back, end = codec.unpack_from(wire)
    assert back == obj and end == len(wire)
    if len(wire) > 1:
        with pytest.raises(codec.Incomplete):
            codec.unpack_from(wire[:-1])


def test_a_lola_sized_message_and_float64() -> None:
    msg = {"Position": [0.1 * k for k in range(25)], "Battery": [0.9, 0.0, -1.2, 31.0]}
    wire = msgpack.packb(msg)  # float64: some servers send doubles
    assert codec.unpack_from(wire)[0] == msg
    back = msgpack.unpackb(codec.pack(msg))
    assert back["Position"] == [_f32(0.1 * k) for k in range(25)]


# --- the ALMemory view ---------------------------------------------------------------------------
def test_lola_memory_serves_the_guards_keys() -> None:
    n = len(lola.JOINTS)
    msg = {
        "Position": [10.0 + k for k in range(n)],
        "Stiffness": [0.5] * n,
        "Temperature": [40.0 + k for k in range(n)],
        "Status": list(range(n)),
        "Current": [0.01 * k for k in range(n)],
        "Battery": [0.77, 1.0, -1.0, 30.0],
        "Gyroscope": [1.0, 2.0, 3.0],
        "Angles": [0.1, 0.2],
        "FSR": [float(k) for k in range(8)],
    }
    mem = lola.LolaMemory(msg)
    assert mem.getData(BATTERY_KEY) == 0.77
    assert mem.getListData(list(ANGLE_KEYS)) == [0.1, 0.2]
    assert mem.getListData(list(FSR_KEYS)) == [float(k) for k in range(8)]
    assert mem.getData(c.GYRO_KEYS[1]) == 2.0
    hyp = lola.JOINTS.index("LHipYawPitch")
    assert mem.getData(c.POSITION_KEYS["RHipYawPitch"]) == 10.0 + hyp  # one motor
    legs = [j for j in c.ALL_LEG_JOINTS if j != "RHipYawPitch"]
    for name, t_key, s_key in zip(legs, TEMPERATURE_KEYS, STATUS_KEYS, strict=True):
        k = lola.JOINTS.index(name)
        assert mem.getData(t_key) == 40.0 + k and mem.getData(s_key) == k
        assert mem.getData(c.POSITION_KEYS[name]) == 10.0 + k
    for key in ("Sonar/Left/Sensor/Value", "InertialSensor/AccelerometerX/Sensor/Value"):
        with pytest.raises(KeyError):
            mem.getData(f"Device/SubDeviceList/{key}")
    q = lola.lola_order(list(c.JOINT_NAMES), list(range(24)), [9.0] * n)
    assert q[lola.JOINTS.index("LHand")] == 9.0 and q[hyp] == c.JOINT_INDEX["LHipYawPitch"]


# --- the exports on the fake LoLA ---------------------------------------------------------------
@pytest.fixture
def socket_path() -> Iterator[Path]:
    with tempfile.TemporaryDirectory(dir="/tmp") as d:  # a Unix socket's path is short
        yield Path(d) / "robocup"


@pytest.fixture(scope="module")
def folders(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("lola")
    engine = ["--engine", "--velocity", "0.1,0,0", "--duration", "3"]
    out = {}
    for mode, args in (
        ("open", ["fast"]),
        ("closed", ["fast", "--closed-loop"]),
        ("engine", engine),
    ):
        out[mode] = root / mode
        assert main(["export", *args, "--lola", str(out[mode])]) == 0
    return out


def _fresh(folder: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The folder's robot modules imported afresh by the next script run."""
    for mod in [m for m in sys.modules if m.split(".")[0].startswith("naogait_")]:
        monkeypatch.delitem(sys.modules, mod, raising=False)
    monkeypatch.syspath_prepend(str(folder))


def _play(
    folder: Path, fake: FakeLola, log: Path, monkeypatch: pytest.MonkeyPatch, fresh: bool = True
) -> int:
    monkeypatch.setattr(
        sys, "argv", ["play_lola.py", "--socket", str(fake.path), "--log", str(log)]
    )
    if fresh:
        _fresh(folder, monkeypatch)
    with pytest.raises(SystemExit) as done:
        runpy.run_path(str(folder / "play_lola.py"), run_name="__main__")
    fake.close()
    return int(done.value.code or 0)


def test_the_folders_and_their_manifests(folders: dict[str, Path]) -> None:
    for mode, name in (("open", "open-loop"), ("closed", "closed-loop"), ("engine", "engine")):
        m = read_manifest(folders[mode])
        assert m["mode"] == name and m["interface"] == "lola" and m["robot"] == "nao-v6"
        assert m["cycle_s"] == 0.012 and m["forced"] == []
        for m in (codec, lola, motions):
            name = Path(str(m.__file__)).name
            assert (folders[mode] / "naogait_lola" / name).read_text() == inspect.getsource(m)
    spec = json.loads((folders["closed"] / "control.json").read_text())
    assert spec["gains"]["cycle"] == 0.012
    assert json.loads((folders["engine"] / "engine.json").read_text())["cycle"] == 0.012


def test_the_open_loop_plays_the_walk_at_lolas_clock(
    folders: dict[str, Path], socket_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    walk = json.loads((folders["open"] / "walk.json").read_text())
    fake = FakeLola(socket_path, STAND_INIT)
    code = _play(folders["open"], fake, tmp_path / "log.csv", monkeypatch)
    log = np.array(read_log(tmp_path / "log.csv"))
    assert code == 0 and fake.leg_stiffness == 0.0  # the crouch, the stiffness off
    times = walk["timeLists"][0]
    assert len(log) == lola.duration_ticks(times[-1]) and np.diff(log[:, 0]) == pytest.approx(0.012)
    for j in (LEGS[3], LEGS[10]):
        want = np.interp(
            log[:, 0], [0.0, *times], [walk["initialPosture"][j], *walk["angleLists"][j]]
        )
        assert np.abs(log[:, 11 + j] - want).max() < 1e-12
    walked = fake.torso[-1][0] - fake.torso[0][0]
    assert walked == pytest.approx(1.00, abs=0.05)  # simulated on the V6: 0.993 m


def _capture(folder: Path, monkeypatch: pytest.MonkeyPatch, name: str) -> list[list[float]]:
    """Every tick's ALMemory reading (its sensor keys) of the motion class ``name`` of the
    folder's ``naogait_lola/motions.py``, as the next run (``fresh=False``) runs it."""
    import importlib

    _fresh(folder, monkeypatch)
    cls = getattr(importlib.import_module("naogait_lola.motions"), name)
    readings: list[list[float]] = []
    original = cls.tick

    def tick(self: Any, memory: Any, k: int) -> list[float]:
        readings.append(memory.getListData(self.keys))
        return original(self, memory, k)  # type: ignore[no-any-return]

    monkeypatch.setattr(cls, "tick", tick)
    return readings


def _walked(
    folder: Path, motion: str, socket_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> tuple[dict[str, Any], dict[str, Any], FakeLola, list[list[float]], np.ndarray]:
    """The folder's walk on the fake LoLA: walk.json, the motion's spec (control.json or
    engine.json), the fake, every tick's reading of ``motion`` and the log."""
    walk = json.loads((folder / "walk.json").read_text())
    name = "control.json" if motion == "ClosedLoop" else "engine.json"
    spec = json.loads((folder / name).read_text())
    fake = FakeLola(socket_path, STAND_INIT)
    readings = _capture(folder, monkeypatch, motion)
    assert _play(folder, fake, tmp_path / "log.csv", monkeypatch, fresh=False) == 0
    return walk, spec, fake, readings, np.array(read_log(tmp_path / "log.csv"))


def test_the_controller_runs_its_robot_code_at_12_ms(
    folders: dict[str, Path], socket_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    walk, spec, fake, readings, log = _walked(
        folders["closed"], "ClosedLoop", socket_path, tmp_path, monkeypatch
    )
    fields = ("phase", "cop_x", "cop_y", "lift", "land", "swing", "sag")
    refs = control.References(*[spec["references"][k] for k in fields])
    ctl = control.Controller(spec["gains"], refs)
    plan = motions.OpenLoop(walk)
    legs = [walk["names"].index(n) for n in control.LEG_JOINTS]
    assert ctl.cycle == 0.012 and len(readings) == len(log) == len(refs)
    worst = 0.0
    for v, row in zip(readings, log, strict=True):
        fsr = [f * 9.81 for f in v[4:12]]
        clock, corr = ctl.step(control.sensors(v[0], v[1], v[2], v[3], fsr))
        q = plan.at(clock * 0.012)
        for j, dq in zip(legs, corr, strict=True):
            q[j] += dq
        worst = max(worst, float(np.abs(np.array(q) - row[11:35]).max()))
    assert worst < 1e-12  # the same code, the same targets
    walked = fake.torso[-1][0] - fake.torso[0][0]
    assert walked == pytest.approx(1.05, abs=0.05)  # simulated on the V6 closed loop: 1.053 m


def test_the_engine_runs_its_robot_code_and_the_simulations_at_12_ms(
    folders: dict[str, Path], socket_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    walk, spec, fake, raw, log = _walked(
        folders["engine"], "Engine", socket_path, tmp_path, monkeypatch
    )
    readings = [[k * 0.012, *v[:16], *(f * 9.81 for f in v[16:24])] for k, v in enumerate(raw)]
    assert len(readings) == len(log) == math.ceil(spec["duration"] / 0.012)  # as simulated
    e = core.WalkEngine(spec["params"], spec["limits"], spec["centroid"], spec["com_offset"], 0.012)
    bot = robot.EngineRobot(e, spec["body"], spec["gains"], 0)
    bot.sent = list(walk["initialPosture"])
    sched = robot.Commands(spec["commands"], spec["goal"], spec["goal_time"])
    m = EngineMotion(
        [tuple(x) for x in spec["commands"]],
        spec["duration"],
        EngineParams(**spec["params"]),
        cycle=0.012,
    )  # type: ignore[arg-type]
    m.reset(1, 0.002, 6)
    same = sim = 0.0
    for r, row in zip(readings, log, strict=True):
        sched.apply([e], r[0])
        same = max(same, float(np.abs(np.array(bot.tick(r[1:25])) - row[11:35]).max()))
        q = np.zeros((1, c.N_JOINTS))
        q[0, LEGS] = r[1:13]
        a = np.array([r[1:25]])
        s = Sensors(q, np.c_[a[:, 14:16], [[0.0]]], a[:, 12:14], np.zeros((1, 3)), a[:, 16:24])
        sim = max(sim, float(np.abs(m.tick(s, np.array([r[0]])).q[0, 0] - row[11:35]).max()))
    assert same < 1e-12 and sim < 1e-12
    assert fake.torso[-1][0] - fake.torso[0][0] > 0.15  # it walked forward, and stopped


@pytest.mark.parametrize(
    ("change", "needle"),
    [
        ({"temperature": 75.0}, "is hot"),
        ({"battery": 0.1}, "battery at 10 %"),
        ({"lifted": True}, "the FSRs do not carry the robot"),
        ({"drop": ("FSR",)}, "refused: LoLA: 'FSR'"),
    ],
)
def test_what_the_script_refuses_before_anything_moves(
    change: dict[str, Any],
    needle: str,
    folders: dict[str, Path],
    socket_path: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    fake = FakeLola(socket_path, STAND_INIT)
    for k, v in change.items():
        setattr(fake, k, v)
    assert _play(folders["open"], fake, tmp_path / "log.csv", monkeypatch) == 2
    assert needle in capsys.readouterr().err and fake.commands == []  # nothing sent


def test_no_lola_and_a_changed_file_are_refused(
    folders: dict[str, Path],
    socket_path: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    import shutil

    changed = tmp_path / "changed"
    shutil.copytree(folders["open"], changed)
    client = changed / "naogait_lola" / "client.py"
    client.write_text(client.read_text().replace("CYCLE = 0.012", "CYCLE = 0.010"))
    fake = FakeLola(socket_path, STAND_INIT)
    assert _play(changed, fake, tmp_path / "log.csv", monkeypatch) == 2
    assert "naogait_lola/client.py differs" in capsys.readouterr().err and fake.commands == []
    monkeypatch.setattr(sys, "argv", ["play_lola.py", "--socket", str(tmp_path / "none")])
    _fresh(folders["open"], monkeypatch)
    with pytest.raises(SystemExit) as done:
        runpy.run_path(str(folders["open"] / "play_lola.py"), run_name="__main__")
    assert done.value.code == 2 and "no LoLA at" in capsys.readouterr().err


@pytest.mark.slow
def test_an_overrun_skips_ticks_and_overruns_in_a_row_abort(
    folders: dict[str, Path],
    socket_path: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """One missed cycle: the engine skips it (the log jumps 24 ms); five in a row: abort,
    the crouch, the stiffness off."""
    walk_start = round((1.0 + 2.0 + 4.0) / 0.012)  # stiffness, StandInit, transition
    fake = FakeLola(socket_path, STAND_INIT)
    fake.stall_at = {walk_start + 100}
    assert _play(folders["engine"], fake, tmp_path / "log.csv", monkeypatch) == 0
    times = np.array(read_log(tmp_path / "log.csv"))[:, 0]
    assert np.diff(times).max() == pytest.approx(0.024) and len(times) == 541
    fake = FakeLola(socket_path.with_name("b"), STAND_INIT)
    fake.stall_at = set(range(walk_start + 50, walk_start + 60))
    assert _play(folders["engine"], fake, tmp_path / "log.csv", monkeypatch) == 3
    assert "5 cycles in a row overran" in capsys.readouterr().err
    assert fake.leg_stiffness == 0.0


def test_a_fall_aborts_to_the_crouch(
    folders: dict[str, Path],
    socket_path: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    fake = FakeLola(socket_path, STAND_INIT)
    fake.push = (8.5, 90.0)  # 9 N s forward, 1.5 s into the walk
    assert _play(folders["open"], fake, tmp_path / "log.csv", monkeypatch) == 3
    assert "torso tilt" in capsys.readouterr().err
    assert fake.leg_stiffness == 0.0 and fake.commands[-1]["Stiffness"][9] == 0.0


def test_what_the_lola_export_refuses(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    for args, needle in (
        (["fast", "--naoqi", str(out), "--robot", "nao-v6"], "walks through LoLA"),
        (["fast", "--lola", str(out), "--robot", "nao-v5"], "--lola is for a LoLA robot"),
        (["fast", "--lola", str(out), "--sdk", "qi"], "--sdk is for --naoqi"),
        (["--excitation", "legs", "--lola", str(out)], "--excitation is for --naoqi"),
        (["fast", "--lola", str(out), "--ip", "127.0.0.1"], "--ip is for --naoqi"),
    ):
        capsys.readouterr()
        assert main(["export", *args]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and needle in err, err
    strict = tmp_path / "sim.toml"
    strict.write_text("fall_tilt_deg = 1\n")  # a 1-deg tilt "falls": the walk falls
    capsys.readouterr()
    assert main(["export", "fast", "--lola", str(out), "--sim-config", str(strict)]) == 2
    assert "falls in simulation" in capsys.readouterr().err
    assert not out.exists()  # nothing written by any refusal


@pytest.mark.slow
def test_a_walk_that_falls_is_refused_and_falls_on_the_fake_lola(
    socket_path: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """The elementary gait falls in the V6's simulation: refused (one line, nothing written);
    forced, the script asks for FORCE, and on the fake LoLA the robot falls and the walk
    aborts to the crouch — the refusal was right."""
    import builtins

    out = tmp_path / "elementary"
    capsys.readouterr()
    assert main(["export", "elementary", "--lola", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "falls in simulation at t =" in err and not out.exists()
    assert main(["export", "elementary", "--lola", str(out), "--force"]) == 0
    assert any("falls in simulation" in v for v in read_manifest(out)["forced"])
    monkeypatch.setattr(builtins, "input", lambda prompt="": "FORCE")
    fake = FakeLola(socket_path, STAND_INIT)
    assert _play(out, fake, tmp_path / "log.csv", monkeypatch) == 3
    assert "walk aborted: torso tilt" in capsys.readouterr().err
    assert fake.leg_stiffness == 0.0
