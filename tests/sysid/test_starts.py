"""Where a joint's fit starts and whether the recording shows its torque limit
(naogait.sysid.starts), on synthetic stand recordings of made-up robot 1 (1-mrad noise, 12-bit
quantisation, 20-ms latency) with the gain held, as the one-foot fit gives it. Tolerances:
damping and the limit within 5 %, the residual at the noise (below 1.2 mrad)."""

from __future__ import annotations

from types import MappingProxyType

import pytest

from naogait.model import constants as c
from naogait.model.actuation import ServoParams
from naogait.sysid.excitation import excitation
from naogait.sysid.fit import fit_joint
from naogait.sysid.stand import LEG_MOTORS
from naogait.sysid.synth import perturbed, synthesize

#: Each leg motor's rated speed [rad/s].
MAX_SPEED = {j: float(c.MAX_VELOCITY[c.JOINT_INDEX[j]]) for j in LEG_MOTORS}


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


@pytest.mark.slow
@pytest.mark.parametrize("joint", ["RAnkleRoll", "LAnkleRoll"])
def test_an_ankle_rolls_limit_comes_back_or_is_left_unpinned(joint: str) -> None:
    """With the gain held, the ankle rolls of made-up robot 1: the right one's ramps saturate
    (its no-load speed, limit over damping, 2.97 rad/s against the ramps' 3.33): from the
    nominal limit the fit stopped at +98 %, the torque-limit scan's start at 0.6 of it finds
    the truth (measured damping +2.1 %, limit +2.2 %); the left one's (4.9 rad/s, over the
    joint's 4.16) never saturate: its limit is left at the nominal value with no sigma and
    its damping comes from the fit with the limit out of reach (measured +2.2 %). Held to 5 %;
    the residual at the noise (1.07-1.10 mrad measured, held to 1.2)."""
    from dataclasses import replace

    from naogait.sysid.fit import nominal

    true = perturbed(LEG_MOTORS, 1)
    t, q = excitation([joint])
    servo = ServoParams(joints=MappingProxyType(true))
    meas = synthesize(t, q, servo, latency_ticks=2)
    others = ServoParams(joints=MappingProxyType({k: v for k, v in true.items() if k != joint}))
    start = replace(nominal(joint), kp=true[joint].kp)
    f = fit_joint(joint, t, q, meas, others, ticks=2, start=start, held=("armature", "kp"))
    assert abs(f.servo.damping / true[joint].damping - 1) < 0.05
    saturates = true[joint].torque_limit / true[joint].damping < 0.8 * MAX_SPEED[joint]
    if saturates:
        assert abs(f.servo.torque_limit / true[joint].torque_limit - 1) < 0.05
        assert "torque_limit" in f.sigma
    else:
        assert f.servo.torque_limit == nominal(joint).torque_limit
        assert "torque_limit" not in f.sigma
    assert f.rms < 0.0012
