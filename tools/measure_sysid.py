"""The identification figures of docs/sysid.md: the synthetic round trip of every leg motor
(a made-up robot, naogait.sysid.synth.perturbed(LEG_MOTORS, 1); 1-mrad noise, 12-bit
quantisation, 20-ms latency) and the weak-knee robustness drop.

Usage: .venv/bin/python tools/measure_sysid.py [roundtrip] [roundtrip_armature] [knees]
[one_foot] [combined] (all by default; on this project's 2-core machine each stand round trip
takes ~8-11 min, the knees ~1 min, one_foot ~1 min: four made-up robots' one-foot
recordings; combined: the one-foot gains held in the stand round trip). Prints
``key = value`` lines.
"""

from __future__ import annotations

import sys
from types import MappingProxyType

from naogait.model.actuation import ServoParams
from naogait.model.profile import JointServo, RobotProfile
from naogait.sysid.excitation import excitation
from naogait.sysid.fit import HELD, NUMBERS, identify, nominal
from naogait.sysid.stand import LEG_MOTORS
from naogait.sysid.synth import perturbed, synthesize


def roundtrip(fit_armature: bool = False) -> dict[str, float]:
    """The default fit (armature held at the motor's value, the truth's nominal) or, with
    ``fit_armature``, the armature fitted too (the truth's drawn within 20 %)."""
    true = perturbed(LEG_MOTORS, 1, armature=fit_armature)
    t, q = excitation(LEG_MOTORS)
    meas = synthesize(t, q, ServoParams(joints=MappingProxyType(true)), latency_ticks=2)
    profile, fits = identify(t, q, meas, held=() if fit_armature else HELD)
    out = {"sysid.latency_ms": profile.latency * 1000}
    for f in fits:
        out[f"sysid.{f.joint}.latency_ms"] = f.latency_ticks * 10.0
        out[f"sysid.{f.joint}.residual_mrad"] = f.rms * 1000
        for k in NUMBERS:
            truth = getattr(true[f.joint], k)
            out[f"sysid.{f.joint}.{k}.error_pct"] = 100 * (getattr(f.servo, k) / truth - 1)
            out[f"sysid.{f.joint}.{k}.sigma_pct"] = 100 * f.sigma.get(k, float("inf")) / truth
    return out


def knees() -> dict[str, float]:
    from naogait.pipeline import prepare
    from naogait.robustness.report import robustness
    from naogait.sim.config import SimConfig

    weak = {}
    for j in ("LKneePitch", "RKneePitch"):
        n = nominal(j)
        weak[j] = JointServo(n.kp, n.damping, n.armature, n.frictionloss, 0.6 * n.torque_limit)
    profile = RobotProfile("weak knees", MappingProxyType(weak))
    out = {}
    for name, cfg in (("nominal", SimConfig()), ("weak_knees", SimConfig().with_profile(profile))):
        r = robustness(prepare("double-support"), trials=100, cfg=cfg, pushes=False)
        lo, hi = r.survival_ci95
        out[f"sysid.knees.{name}.survival_pct"] = 100 * r.survival_rate
        out[f"sysid.knees.{name}.ci_lo_pct"], out[f"sysid.knees.{name}.ci_hi_pct"] = (
            100 * lo,
            100 * hi,
        )
    return out


def _able(seed: int) -> dict[str, JointServo]:
    """A made-up robot whose hip rolls hold one foot's 2.64 N m (docs/sysid.md)."""
    from dataclasses import replace

    true = perturbed(LEG_MOTORS, seed)
    return {
        k: replace(v, torque_limit=max(v.torque_limit, 3.0)) if "HipRoll" in k else v
        for k, v in true.items()
    }


def one_foot() -> dict[str, float]:
    from naogait.sysid.loaded import identify_loaded
    from naogait.sysid.one_foot import one_foot_excitation
    from naogait.sysid.synth import synthesize_one_foot

    t, q, _ = one_foot_excitation()
    out = {}
    for seed in range(4):
        true = _able(seed)
        servo = ServoParams(joints=MappingProxyType(true))
        meas, fsr = synthesize_one_foot(t, q, servo, latency_ticks=seed, seed=seed)
        for f in identify_loaded(t, q, meas, fsr):
            out[f"one_foot.{seed}.{f.joint}.kp.error_pct"] = 100 * (f.kp / true[f.joint].kp - 1)
            out[f"one_foot.{seed}.{f.joint}.latency_ms"] = f.latency_ticks * 10.0
            out[f"one_foot.{seed}.{f.joint}.sigma_pct"] = 100 * f.sigma / true[f.joint].kp
    return out


def combined() -> dict[str, float]:
    """The stand round trip (robot 1, 20 ms) with the one-foot recording's gains held."""
    from naogait.sysid.loaded import identify_loaded
    from naogait.sysid.one_foot import one_foot_excitation
    from naogait.sysid.synth import synthesize_one_foot

    true = _able(1)
    servo = ServoParams(joints=MappingProxyType(true))
    t1, q1, _ = one_foot_excitation()
    m1, f1 = synthesize_one_foot(t1, q1, servo, latency_ticks=2, seed=1)
    gains = {f.joint: f.kp for f in identify_loaded(t1, q1, m1, f1) if f.trusted}
    t, q = excitation(LEG_MOTORS)
    meas = synthesize(t, q, servo, latency_ticks=2)
    profile, fits = identify(t, q, meas, kp=gains)
    out = {"combined.latency_ms": profile.latency * 1000}
    for f in fits:
        out[f"combined.{f.joint}.residual_mrad"] = f.rms * 1000
        for k in NUMBERS:
            out[f"combined.{f.joint}.{k}.error_pct"] = 100 * (
                getattr(f.servo, k) / getattr(true[f.joint], k) - 1
            )
    return out


GROUPS = {
    "one_foot": one_foot,
    "combined": combined,
    "roundtrip": roundtrip,
    "roundtrip_armature": lambda: roundtrip(fit_armature=True),
    "knees": knees,
}

if __name__ == "__main__":
    for name in sys.argv[1:] or list(GROUPS):
        for k, v in GROUPS[name]().items():
            print(f"{k} = {v:.4g}", flush=True)
