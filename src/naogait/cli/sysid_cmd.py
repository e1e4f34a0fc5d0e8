"""``naogait sysid RECORDING.csv [--out PROFILE.toml]``: fit one robot's servo numbers per
leg joint to a stand recording (``naogait export --excitation``'s log; docs/sysid.md);
``naogait sysid --synthesize OUT.csv``: the recording a robot with known numbers would make
(naogait's MuJoCo, the V5's encoder noise, quantisation and latency)."""

from __future__ import annotations

import argparse
import math

from naogait.cli.common import UsageError, add_force, add_json, load_recording, output_file, to_json
from naogait.cli.outputs import PLOT_SUFFIXES


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "recording",
        nargs="?",
        help="CSV: time [s], per joint its measured angle (<Joint> or the ALMemory Position "
        "key) and commanded angle (<Joint>/Command or the Actuator key) [rad], 10-ms samples",
    )
    p.add_argument("--joints", default="legs", help="the motors to fit: legs (default) or "
                   "comma-separated NAOqi names")  # fmt: skip
    p.add_argument("--out", metavar="TOML", help="write the robot profile here")
    p.add_argument("--name", default="robot", help="the profile's name (e.g. the robot's)")
    p.add_argument("--plot", metavar="PNG", help="measured vs simulated angle per joint")
    p.add_argument(
        "--synthesize",
        metavar="CSV",
        help="instead: write the excitation's recording of a simulated robot (the nominal "
        "servos, or --robot-profile's) with encoder noise, quantisation and --latency",
    )
    p.add_argument("--robot-profile", metavar="TOML", help="with --synthesize: the robot's numbers")
    p.add_argument(
        "--latency",
        type=int,
        default=1,
        metavar="TICKS",
        help="with --synthesize: the command-to-encoder delay in 10-ms ticks (0-5)",
    )
    p.add_argument("--seed", type=int, default=0, help="with --synthesize: the noise's seed")
    p.add_argument(
        "--fit-armature",
        action="store_true",
        help="fit the armature too (held at the motor's nominal value by default: on a stand "
        "it trades with kp, damping and the torque limit; docs/sysid.md)",
    )
    add_json(p, "the fit")
    add_force(p)


def joints_arg(text: str, flag: str = "--joints") -> tuple[str, ...]:
    """``legs`` or comma-separated leg motors (each once)."""
    from naogait.errors import ParameterError
    from naogait.sysid.stand import LEG_MOTORS

    if text == "legs":
        return LEG_MOTORS
    names = tuple(x.strip() for x in text.split(",") if x.strip())
    bad = [n for n in names if n not in LEG_MOTORS]
    if not names or bad or len(set(names)) != len(names):
        raise ParameterError(
            flag, text, "must be legs or distinct leg motors: " + ", ".join(LEG_MOTORS)
        )
    return names


def run(args: argparse.Namespace) -> int:
    joints = joints_arg(args.joints)
    if args.synthesize:
        if args.recording or args.out or args.plot:
            raise UsageError("--synthesize writes a recording: give no RECORDING, --out or --plot")
        return _synthesize(args, joints)
    if args.robot_profile:
        raise UsageError("--robot-profile goes with --synthesize (the fit writes a profile)")
    if not args.recording:
        raise UsageError("give a RECORDING.csv to fit (or --synthesize OUT.csv)")
    return _fit(args, joints)


def _synthesize(args: argparse.Namespace, joints: tuple[str, ...]) -> int:
    from naogait.errors import ParameterError
    from naogait.files import write_atomic
    from naogait.model.actuation import ServoParams
    from naogait.model.profile import load_profile
    from naogait.sysid.excitation import excitation
    from naogait.sysid.synth import recording_csv, synthesize

    if not 0 <= args.latency <= 5:
        raise ParameterError("--latency", args.latency, "must be 0-5 ticks of 10 ms")
    out = output_file(args.synthesize, args.force, "--synthesize", (".csv",))
    servo = ServoParams()
    if args.robot_profile:
        servo = ServoParams(joints=load_profile(args.robot_profile).joints)
    t, q = excitation(joints)
    meas = synthesize(t, q, servo, args.latency, seed=args.seed)
    write_atomic(out, recording_csv(t, q, meas))
    print(f"wrote {out} ({len(t)} samples, {t[-1]:.1f} s: {', '.join(joints)})")
    return 0


def _fit(args: argparse.Namespace, joints: tuple[str, ...]) -> int:
    import numpy as np

    from naogait.files import write_atomic
    from naogait.model.profile import profile_toml
    from naogait.sysid.fit import HELD, NUMBERS, identify, on_ticks

    out = (
        output_file(args.out, args.force, "--out", (".toml",), [args.recording])
        if args.out
        else None
    )
    plot = output_file(args.plot, args.force, "--plot", PLOT_SUFFIXES) if args.plot else None
    rec = load_recording(args.recording)
    needed = (*joints, *(("RHipYawPitch",) if "LHipYawPitch" in joints else ()))
    rec.require("commands", tuple(needed))
    t, q_cmd, q_meas = on_ticks(rec)
    profile, fits = identify(
        t, q_cmd, q_meas, joints, args.name, f"naogait sysid {args.recording}",
        held=() if args.fit_armature else HELD,
        progress=lambda m: print(f"naogait: {m}", flush=True) if not args.json else None,
    )  # fmt: skip
    if out:
        write_atomic(out, profile_toml(profile))
    if plot:
        from naogait.report.figures import save
        from naogait.report.sysid_figure import sysid_figure

        save(sysid_figure(fits), plot)
    info = {
        "latency_s": profile.latency,
        "joints": {
            f.joint: {
                **{k: getattr(f.servo, k) for k in NUMBERS},
                "sigma": f.sigma,
                "latency_ticks": f.latency_ticks,
                "residual_rad": f.rms,
            }
            for f in fits
        },
    }
    if args.json:
        print(to_json(info))
        return 0
    print(f"{'joint':<13} {'kp N m/rad':>15} {'damping N m s/rad':>18} {'armature g m^2':>16} "
          f"{'friction N m':>15} {'torque N m':>14} {'ms':>3} {'RMS deg':>8}")  # fmt: skip
    for f in fits:
        cells = [
            _pm(f.servo.kp, f.sigma.get("kp"), 1),
            _pm(f.servo.damping, f.sigma.get("damping"), 3),
            _pm(f.servo.armature * 1e3, f.sigma.get("armature", math.nan) * 1e3, 3),
            _pm(f.servo.frictionloss, f.sigma.get("frictionloss"), 3),
            _pm(f.servo.torque_limit, f.sigma.get("torque_limit"), 2),
        ]
        print(f"{f.joint:<13} {cells[0]:>15} {cells[1]:>18} {cells[2]:>16} {cells[3]:>15} "
              f"{cells[4]:>14} {f.latency_ticks * 10:>3} {math.degrees(f.rms):>8.3f}")  # fmt: skip
    print(f"latency {profile.latency * 1000:.0f} ms (median); +- 1 sigma (?: not pinned by "
          "the data); worst residual "
          f"{math.degrees(float(np.max([f.rms for f in fits]))):.3f} deg")  # fmt: skip
    for path in (out, plot):
        if path:
            print(f"wrote {path}")
    return 0


def _pm(v: float, s: float | None, digits: int) -> str:
    """value+-sigma; +-? where the data do not pin the number."""
    if s is None or not math.isfinite(s):
        return f"{v:.{digits}f}+-?"
    return f"{v:.{digits}f}+-{s:.{digits}f}"
