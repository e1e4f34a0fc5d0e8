"""Robot profiles (naogait.model.profile): the TOML round trip, the checks, and the profile's
numbers in the simulated model (and only there: a profile naming no joint leaves the model's
XML and digest as they were). Tolerances: exact (round trip, the compiled model's numbers)."""

from __future__ import annotations

import math
from pathlib import Path
from types import MappingProxyType

import mujoco
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from naogait.cli.main import main
from naogait.errors import ParameterError
from naogait.model.actuation import ServoParams
from naogait.model.profile import RANGES, JointServo, RobotProfile, load_profile, profile_toml
from naogait.sim.config import SimConfig
from naogait.sim.model import sim_model


def _servo(draw: st.DrawFn) -> JointServo:
    return JointServo(**{k: draw(st.floats(lo, hi)) for k, (_, lo, hi) in RANGES.items()})


@st.composite
def profiles(draw: st.DrawFn) -> RobotProfile:
    names = draw(st.sets(st.sampled_from(["LKneePitch", "RHipRoll", "LAnkleRoll"]), min_size=1))
    joints = {n: _servo(draw) for n in sorted(names)}
    sigma = {n: {"kp": draw(st.floats(0.0, 50.0))} for n in joints}
    return RobotProfile(
        draw(st.text("abc-_ \"'\\", max_size=8)),
        MappingProxyType(joints),
        0.01 * draw(st.integers(0, 10)),
        MappingProxyType(sigma),  # type: ignore[arg-type]
        MappingProxyType({n: draw(st.floats(0.0, 0.1)) for n in joints}),
        "naogait sysid x.csv",
    )


@settings(max_examples=30, deadline=None)
@given(profiles())
def test_the_toml_round_trip_is_exact(
    tmp_path_factory: pytest.TempPathFactory, p: RobotProfile
) -> None:
    path = tmp_path_factory.mktemp("p") / "robot.toml"
    path.write_text(profile_toml(p))
    assert load_profile(path) == p


def test_the_file_is_checked(tmp_path: Path) -> None:
    good = profile_toml(
        RobotProfile("r", MappingProxyType({"LKneePitch": JointServo(200, 0.5, 1e-3, 0.0, 2.0)}))
    )
    cases = {
        "unknown key": good.replace("kp = ", "kpp = "),
        "out of range": good.replace("kp = 200.0", "kp = 1e6"),
        "not a joint": good.replace("[joint.LKneePitch]", "[joint.LKnee]"),
        "missing": good.replace("damping = 0.5", "# no damping"),
        "latency": good.replace("latency_s = 0.0", "latency_s = 0.5"),
    }
    for what, text in cases.items():
        (tmp_path / "p.toml").write_text(text)
        with pytest.raises(ParameterError):
            load_profile(tmp_path / "p.toml")
        assert (
            main(["simulate", "double-support", "--robot-profile", str(tmp_path / "p.toml")]) == 2
        ), what


def test_a_profile_sets_the_joints_numbers_in_the_model() -> None:
    knee = JointServo(180.0, 0.7, 2e-3, 0.05, 1.9)
    cfg = SimConfig().with_profile(RobotProfile("r", MappingProxyType({"LKneePitch": knee})))
    m = sim_model(cfg.servo).mj
    a = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "LKneePitch")
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "LKneePitch")
    d = m.jnt_dofadr[j]
    assert m.actuator_gainprm[a, 0] == 180.0 and m.actuator_biasprm[a, 1] == -180.0
    assert (m.dof_damping[d], m.dof_armature[d], m.dof_frictionloss[d]) == (0.7, 2e-3, 0.05)
    assert tuple(m.actuator_forcerange[a]) == (-1.9, 1.9)
    r = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "RKneePitch")
    nominal = sim_model().mj
    assert m.actuator_gainprm[r, 0] == nominal.actuator_gainprm[r, 0]  # the others: nominal
    assert sim_model(cfg.servo).digest != sim_model().digest
    assert sim_model(ServoParams(joints={})).digest == sim_model().digest
    assert math.isclose(cfg.servo.joint_torque_limit("LKneePitch"), 1.9)


def test_the_verbs_take_a_profile(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """simulate with a weaker knee than nominal: its torques saturate more (the profile
    reaches the simulated servos through the CLI)."""
    import json

    weak = RobotProfile(
        "weak",
        MappingProxyType(
            {j: JointServo(250.0, 0.47, 4.3e-4, 0.0, 0.6) for j in ("LKneePitch", "RKneePitch")}
        ),
    )
    path = tmp_path / "weak.toml"
    path.write_text(profile_toml(weak))
    runs = []
    for extra in ([], ["--robot-profile", str(path)]):
        assert main(["simulate", "double-support", "--json", *extra]) == 0
        runs.append(json.loads(capsys.readouterr().out))
    assert runs[0] != runs[1]


@pytest.mark.slow
def test_weaker_knees_survive_fewer_perturbed_trials() -> None:
    """Knees with 60 % of the nominal torque (a worn robot's profile): the double-support
    gait survives fewer of the same 48 perturbed trials (measured over 100 in docs/sysid.md:
    73 % -> 40 %)."""
    from naogait.pipeline import prepare
    from naogait.robustness.report import robustness
    from naogait.sysid.fit import nominal

    weak = {}
    for j in ("LKneePitch", "RKneePitch"):
        n = nominal(j)
        weak[j] = JointServo(n.kp, n.damping, n.armature, n.frictionloss, 0.6 * n.torque_limit)
    cfg = SimConfig().with_profile(RobotProfile("weak", MappingProxyType(weak)))
    g = prepare("double-support")
    nominal_run = robustness(g, trials=48, pushes=False)
    weak_run = robustness(g, trials=48, cfg=cfg, pushes=False)
    assert weak_run.survival_rate < nominal_run.survival_rate - 0.1
