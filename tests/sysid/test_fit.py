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
held to their numbers (measured 12-18 % and 17-106 % off: docs/sysid.md); the armature held
at the motor's value (the truth's too: it is the motor's, not the robot's wear); friction
within 3 sigma of its own reported uncertainty."""

from __future__ import annotations

from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.model.actuation import ServoParams
from naogait.model.profile import JointServo
from naogait.sysid.excitation import excitation
from naogait.sysid.fit import JointFit, fit_joint, identify
from naogait.sysid.stand import LEG_MOTORS
from naogait.sysid.synth import perturbed, synthesize

WELL = ("kp", "damping", "torque_limit")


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
    f = fit_joint("LKneePitch", t, q, meas, ticks=2)
    _check(f, true["LKneePitch"], tol=0.10)
    assert f.rms < 0.0015  # the encoders' noise and quantisation: 1.1 mrad


@pytest.mark.slow
@pytest.mark.parametrize("leg", ["left", "right"])
def test_every_leg_motor_comes_back_with_its_latency(leg: str) -> None:
    """Each leg's excitation (the legs hang apart: one leg's motion barely moves the other;
    the shared HipYawPitch with the left), every leg motor perturbed, identified in two
    passes (the two legs in parallel: each ~3 min on this machine)."""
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


@pytest.mark.slow
def test_a_held_gain_lets_the_ankle_pitchs_limit_come_back() -> None:
    """With the gain known (the one-foot fit's), an ankle pitch whose ramps saturate: from
    the nominal limit the fit stops at +20 % (1.30 mrad), the restart at 0.8 of it finds the
    truth (measured damping +1.9 %, torque limit +3.1 %, 1.07 mrad); held to 5 %."""
    from dataclasses import replace

    from naogait.sysid.fit import nominal

    true = perturbed(LEG_MOTORS, 1)["LAnklePitch"]
    t, q = excitation(["LAnklePitch"])
    servo = ServoParams(joints=MappingProxyType({"LAnklePitch": true}))
    meas = synthesize(t, q, servo, latency_ticks=2, seed=1)
    start = replace(nominal("LAnklePitch"), kp=true.kp)
    f = fit_joint("LAnklePitch", t, q, meas, ticks=2, start=start, held=("armature", "kp"))
    assert f.servo.kp == true.kp and "kp" not in f.sigma
    for k in ("damping", "torque_limit"):
        assert abs(getattr(f.servo, k) / getattr(true, k) - 1) < 0.05, k
    assert f.rms < 0.0012
