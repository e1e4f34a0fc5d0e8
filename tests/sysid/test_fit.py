"""Identification (naogait.sysid): synthetic stand recordings of a robot with known servo
numbers — naogait's MuJoCo with the V5's encoder noise (1 mrad), 12-bit quantisation and a
20-ms latency — give the numbers back; bad recordings are refused with one line.
Tolerances: the latency exact (one tick is 10 ms) for every leg motor, its residual at the
encoders' noise (below 1.5 mrad; 1.1 is the noise and quantisation) for the hips' pitch and
yaw-pitch and the knees, within 2.5 mrad for the rest (the right ankle pitch in its leg's own
run stops at 2.08 mrad: a local minimum); kp, damping and the
torque limit within 8 % for the motors that swing a heavy part of the leg (hip yaw-pitch,
hip pitch, knees: measured at most 5.3 %; the noise draw moves their kp by up to 7 %), within
10 % for one knee on its own (measured 7.9 %); the hip rolls and the ankles are not
held to their numbers (a hanging foot barely loads them: which of them comes back depends on
the noise draw; in the table's run the left ankle pitch is +69-83 % off, the right hip
roll's kp +16 %: docs/sysid.md), but a limit the ramps never reach is reported so (the left
ankle roll of robot 1: no-load speed 4.9 rad/s, over the joint's 4.16); the armature held
at the motor's value (the truth's too: it is the motor's, not the robot's wear); friction
within 3 sigma of its own reported uncertainty."""

from __future__ import annotations

from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.model import constants as c
from naogait.model.actuation import ServoParams
from naogait.model.profile import JointServo
from naogait.sysid.excitation import excitation
from naogait.sysid.fit import JointFit, fit_joint, identify
from naogait.sysid.stand import LEG_MOTORS
from naogait.sysid.synth import perturbed, synthesize

WELL = ("kp", "damping", "torque_limit")
#: Each leg motor's rated speed [rad/s].
MAX_SPEED = {j: float(c.MAX_VELOCITY[c.JOINT_INDEX[j]]) for j in LEG_MOTORS}


def _check(fit: JointFit, true: JointServo, tol: float = 0.05) -> None:
    for k in WELL:
        assert abs(getattr(fit.servo, k) / getattr(true, k) - 1) < tol, (fit.joint, k)
    assert fit.servo.armature == true.armature and "armature" not in fit.sigma  # held
    s = fit.sigma.get("frictionloss", np.inf)
    assert abs(fit.servo.frictionloss - true.frictionloss) < 3 * s, fit.joint


def test_a_knee_comes_back_at_a_known_latency() -> None:
    true = perturbed(("LKneePitch",), 3)
    t, q = excitation(["LKneePitch"])
    meas = synthesize(t, q, ServoParams(joints=MappingProxyType(true)), latency_ticks=2, seed=3)
    # the limit's extra starts (tests/sysid/test_starts.py) off: 5 s of this suite's 2 min
    f = fit_joint("LKneePitch", t, q, meas, ticks=2, scan_limit=False)
    _check(f, true["LKneePitch"], tol=0.10)
    assert f.rms < 0.0015  # the encoders' noise and quantisation: 1.1 mrad


@pytest.mark.slow
@pytest.mark.parametrize("leg", ["left", "right"])
def test_every_leg_motor_comes_back_with_its_latency(leg: str) -> None:
    """Each leg's excitation (the legs hang apart: one leg's motion barely moves the other;
    the shared HipYawPitch with the left), every leg motor perturbed, identified in two
    passes (the two legs in parallel: 3-5 min each on this machine)."""
    true = perturbed(LEG_MOTORS, 1)
    joints = tuple(j for j in LEG_MOTORS if j.startswith(leg[0].upper()))
    t, q = excitation(joints)
    meas = synthesize(t, q, ServoParams(joints=MappingProxyType(true)), latency_ticks=2)
    profile, fits = identify(t, q, meas, joints)
    assert profile.latency == pytest.approx(0.02)
    heavy = {"LHipYawPitch", "LHipPitch", "RHipPitch", "LKneePitch", "RKneePitch"}
    for f in fits:
        assert f.latency_ticks == 2 and f.rms < (0.0015 if f.joint in heavy else 0.0025), f.joint
        if f.joint in heavy:
            _check(f, true[f.joint], tol=0.08)
        # the ramps reach the limit of every servo whose no-load speed is below theirs
        below = true[f.joint].torque_limit / true[f.joint].damping < 0.8 * MAX_SPEED[f.joint]
        assert f.limit_reached or not below, f.joint
    if leg == "left":  # its no-load speed is 4.9 rad/s: no ramp of 3.3 rad/s saturates it
        assert not {f.joint: f for f in fits}["LAnkleRoll"].limit_reached


def _csv(tmp_path: Path) -> Path:
    out = tmp_path / "rec.csv"
    assert main(["sysid", "--synthesize", str(out), "--joints", "LKneePitch"]) == 0
    return out


def test_bad_recordings_are_refused_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    good = _csv(tmp_path).read_text().splitlines()
    header, rows = good[0].split(","), good[1:]
    k = header.index("LKneePitch/Command")

    def cut(col: int) -> list[str]:
        return [",".join(c for i, c in enumerate(line.split(",")) if i != col) for line in good]

    def cell(row: int, value: str) -> list[str]:
        cells = rows[row].split(",")
        cells[k] = value
        return [good[0], *rows[:row], ",".join(cells), *rows[row + 1 :]]

    backwards = [good[0], *rows[:10], rows[20], *rows[11:]]
    gap = [good[0], *rows[:100], *rows[110:]]
    cases = {
        "missing": (cut(k), "commanded or measured"),
        "nan": (cell(50, "nan"), "not finite"),
        "backwards": (backwards, "time does not increase"),
        "gap": (gap, "gap of 0.110 s"),
        "empty": ([good[0]], "no data rows"),
    }
    capsys.readouterr()
    for what, (lines, needle) in cases.items():
        path = tmp_path / f"{what}.csv"
        path.write_text("\n".join(lines) + "\n")
        assert (
            main(["sysid", str(path), "--joints", "LKneePitch", "--out", str(tmp_path / "p.toml")])
            == 2
        )
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and needle in err, (what, err)
        assert not (tmp_path / "p.toml").exists()
    for args in (
        ["sysid"],
        ["sysid", "x.csv", "--robot-profile", "p.toml"],
        ["sysid", "--joints", "Foo", "x.csv"],
    ):
        assert main(args) == 2
        assert capsys.readouterr().err.count("\n") == 1


@pytest.mark.parametrize("offset", [0.0, 46.02])
def test_a_segment_late_in_a_recording_replays_its_truth_exactly(offset: float) -> None:
    """The truth's replay of its own noise-free recording is exact (1e-10 of residual sum:
    measured 4e-12) wherever the segment lies: its rows go to sysid on the 10-ms grid from 0
    (``t - t[0]`` at 46.02 s moved samples by a tick: 4.8e-4, the truth missing by 1.2 mrad
    RMS, docs/sysid.md "The segment's clock")."""
    from naogait.sysid.fit import nominal, problem
    from naogait.sysid.problem import cost, parameters

    true = perturbed(("LHipRoll",), 1)
    t, q = excitation(["LHipRoll"])
    servo = ServoParams(joints=MappingProxyType(true))
    meas = synthesize(t, q, servo, latency_ticks=2, noise=0.0, quantum=0.0)
    fn = problem("LHipRoll", t + offset, q, meas, servo).residual_fn(2)
    assert cost(fn, parameters("LHipRoll", nominal("LHipRoll"), true["LHipRoll"])) < 1e-10


def test_a_limit_never_reached_is_printed_so(capsys: pytest.CaptureFixture[str]) -> None:
    """The table says which joints' limits the recording never reached (one line) and marks
    the number unpinned."""
    from naogait.cli.sysid_cmd import _print
    from naogait.model.profile import RobotProfile
    from naogait.sysid.fit import nominal

    nom = nominal("LAnkleRoll")
    z = np.zeros(3)
    fit = JointFit("LAnkleRoll", nom, {"kp": 1.0, "damping": 0.01}, 2, 0.0011, z, z, z, False)
    sigma = MappingProxyType({"LAnkleRoll": MappingProxyType(fit.sigma)})
    profile = RobotProfile("r", MappingProxyType({"LAnkleRoll": nom}), 0.02, sigma)
    _print(profile, [fit], [])
    out = capsys.readouterr().out
    assert f"{nom.torque_limit:.2f}+-?" in out
    assert "torque limit of LAnkleRoll: never reached by the recording" in out
