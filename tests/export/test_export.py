"""Export to NAOqi: files, safety, round trip through walk.json, scripts, fuzz."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.errors import NaogaitError
from naogait.export import safety
from naogait.export.naoqi import ScriptParams, read_walk_json, recorder_script, walk_json
from naogait.gait.params import GaitParams, Staged
from naogait.gait.presets import load
from naogait.gait.trajectory import generate
from naogait.kinematics.joints import IK_TOLERANCE, JointTrajectory, gait_joints
from naogait.model import constants as c
from naogait.pipeline import prepare
from naogait.sim.playback import simulate

NAOQI_APIS = ("wakeUp", "goToPosture", "angleInterpolation", "rest")
GUARD_APIS = ("getListData", "getData", "getPostureFamily", "getState", "setBreathEnabled")


def test_walk_json_layout_and_round_trip_simulation(tmp_path: Path) -> None:
    jt = gait_joints(generate(load("oscillating").params))
    data = walk_json(jt)
    assert data["names"] == list(c.JOINT_NAMES)
    times = np.array(data["timeLists"][0])
    assert times[0] > 0 and np.all(np.diff(times) > 0)
    hyp = data["names"].index("LHipYawPitch"), data["names"].index("RHipYawPitch")
    assert data["angleLists"][hyp[0]] == data["angleLists"][hyp[1]]
    f = tmp_path / "walk.json"
    f.write_text(json.dumps(data))
    t, q = read_walk_json(f)
    assert np.array_equal(t, jt.t - jt.t[0]) and np.array_equal(q, jt.q)
    back = JointTrajectory(
        t,
        q,
        jt.qd,
        jt.qdd,
        jt.support_left,
        jt.ik,
        (),
        jt.floor,
        jt.T_world_support,
        jt.T_world_torso,
    )
    a, b = simulate(jt), simulate(back)
    assert np.array_equal(a.zmp_contact, b.zmp_contact) and a.fell == b.fell


@pytest.mark.parametrize("sdk", ["naoqi", "qi"])
def test_scripts_are_python2_and_python3_and_call_real_apis(sdk: str) -> None:
    import inspect
    from lib2to3 import pygram, pytree
    from lib2to3.pgen2 import driver

    from naogait.control import core
    from naogait.engine.export import MODULES, engine_script
    from naogait.export import guard
    from naogait.export.closed_loop import closed_loop_script
    from naogait.export.excitation import excitation_script
    from naogait.export.lola import lola_script
    from naogait.export.one_foot import one_foot_script
    from naogait.lola import client, codec, motions

    params = ScriptParams("127.0.0.1", 9559, 50.0, 4.0)
    text = recorder_script(sdk, params)
    py2 = driver.Driver(pygram.python_grammar_no_print_statement, convert=pytree.convert)
    robot_code = map(inspect.getsource, (guard, core, codec, client, motions, *MODULES.values()))
    scripts = (closed_loop_script(sdk, params), engine_script(sdk, params),
               excitation_script(sdk, params), one_foot_script(sdk, params),
               lola_script("engine", 4.0))  # fmt: skip
    for source in (text, *scripts, *robot_code):
        compile(source, "play.py", "exec")  # Python 3
        py2.parse_string(source)  # Python 2.7 grammar
    for api in NAOQI_APIS:
        assert f".{api}(" in text
    for api in GUARD_APIS:
        assert f".{api}(" in inspect.getsource(guard)
    assert ("ALProxy" in text) == (sdk == "naoqi") and ("qi.Session" in text) == (sdk == "qi")
    assert "Device/SubDeviceList/LFoot/FSR/FrontLeft/Sensor/Value" in text
    assert "Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value" in text
    assert "Device/SubDeviceList/RKneePitch/ElectricCurrent/Sensor/Value" in text


def test_export_cli_and_refusals(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    assert main(["export", "double-support", "--naoqi", str(tmp_path / "a"), "--csv"]) == 0
    names = {"walk.json", "play_walk_naoqi.py", "joints.csv", "naogait_guard.py", "manifest.json"}
    assert {p.name for p in (tmp_path / "a").iterdir()} == names
    capsys.readouterr()
    assert main(["export", "elementary", "--naoqi", str(tmp_path / "e")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "falls in simulation at t =" in err
    assert not (tmp_path / "e").exists()
    assert main(["export", "elementary", "--naoqi", str(tmp_path / "f"), "--force"]) == 0
    err = capsys.readouterr().err
    assert "forced past: falls in simulation" in err
    data = json.loads((tmp_path / "f" / "walk.json").read_text())
    assert any("falls in simulation" in v for v in data["forced_violations"])
    manifest = json.loads((tmp_path / "f" / "manifest.json").read_text())
    assert manifest["forced"] == data["forced_violations"] and manifest["gait"] == "elementary"


def test_safety_names_joint_time_value_limit() -> None:
    jt = gait_joints(generate(load("aldebaran").params))
    q = jt.q.copy()
    q[300, c.JOINT_INDEX["RKneePitch"]] = 2.2
    bad = JointTrajectory(jt.t, q, jt.qd, jt.qdd, jt.support_left, jt.ik, ())
    v = safety.check(bad, 4.0)
    assert any(
        x.joint == "RKneePitch" and x.time == pytest.approx(jt.t[300]) and x.value == 2.2 for x in v
    )
    first = safety.check(jt, 0.1)[0]
    assert first.kind == "transition" and "too far from StandInit" in str(first)


def _random_params(rng: np.random.Generator) -> GaitParams:
    T = rng.uniform(0.15, 0.8)
    return GaitParams(
        ns=int(rng.integers(2, 5)),
        T1=T,
        T2=T,
        T3=T,
        Td=rng.uniform(0, 0.6) * (T - 0.05),
        z_pini=rng.uniform(0.2, 0.3),
        dx_p=rng.uniform(0, 0.08),
        dy_p=Staged(*rng.uniform(0, 0.05, 3)),
        dz_p=Staged(*rng.uniform(-0.01, 0.01, 3)),
        dlambda_p=Staged(*rng.uniform(-0.02, 0.02, 3)),
        y_fini=rng.uniform(0.045, 0.08),
        dy_f=Staged(*rng.uniform(0, 0.02, 3)),
        dz_f=Staged(*rng.uniform(0.005, 0.05, 3)),
        dmu_f=Staged(*rng.uniform(-0.1, 0.1, 3)),
        mu_pini=rng.uniform(-0.05, 0.05),
    )


def _independent_ok(jt: JointTrajectory, transition: float) -> bool:
    """The export rules computed directly from the arrays (not through naogait.safety)."""
    m = safety.LIMIT_MARGIN
    if not (np.isfinite(jt.q).all() and np.isfinite(jt.qd).all()):
        return False
    ok = bool(np.all(jt.q >= c.LOWER + m) and np.all(jt.q <= c.UPPER - m))
    ok &= bool(np.all(np.abs(jt.qd) <= c.MAX_VELOCITY))
    ok &= bool(np.abs(jt.q[:, 7] - jt.q[:, 13]).max() <= 1e-9)
    assert jt.ik is not None
    ok &= bool(np.sqrt(jt.ik.residual.max()) <= IK_TOLERANCE)
    speed = np.abs(jt.q[0] - safety.STAND_INIT) / transition
    ok &= bool(np.all(speed <= safety.TRANSITION_SPEED_FRACTION * c.MAX_VELOCITY))
    return ok


def _fuzz(n: int, seed: int) -> tuple[int, int]:
    """Random gaits: every one is refused by prepare (infeasible), or its safety verdict
    equals the independent check of the same rules; returns (exported, refused)."""
    rng = np.random.default_rng(seed)
    exported = refused = 0
    for _ in range(n):
        try:
            jt = prepare(_random_params(rng), 50.0).joints
        except NaogaitError:
            refused += 1
            continue
        verdict = not safety.check(jt, 4.0)
        assert verdict == _independent_ok(jt, 4.0)
        exported += verdict
        refused += not verdict
    return exported, refused


def test_fuzz_export_50() -> None:
    exported, refused = _fuzz(50, 1)
    assert exported > 4 and refused > 4  # measured 8 and 42


@pytest.mark.slow
def test_fuzz_export_1000() -> None:
    exported, refused = _fuzz(1_000, 2)
    assert exported > 30 and refused > 30
