"""``naogait sysid RECORDING.csv [--one-foot ONEFOOT.csv] [--out PROFILE.toml]``: fit one
robot's servo numbers per leg joint to a stand recording (``naogait export --excitation``'s
log) and the position gains to a one-foot recording (``export --excitation one-foot``'s;
docs/sysid.md); ``naogait sysid --synthesize OUT.csv [--kind one-foot]``: the recording a
robot with known numbers would make (naogait's MuJoCo, the V5's encoder noise, quantisation
and latency)."""

from __future__ import annotations

import argparse
import math
from typing import Any

from naogait.cli.common import UsageError, add_force, add_json, load_recording, output_file, to_json
from naogait.cli.outputs import PLOT_SUFFIXES


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "recording",
        nargs="?",
        help="the stand recording, CSV: time [s], per joint its measured angle (<Joint> or "
        "the ALMemory Position key) and commanded angle (<Joint>/Command or the Actuator key) "
        "[rad], 10-ms samples",
    )
    p.add_argument(
        "--one-foot",
        metavar="CSV",
        help="a one-foot recording (export --excitation one-foot's: every joint's angle, the "
        "leg commands, the 8 FSRs): fits the position gains the stand cannot show (hip rolls, "
        "ankles; docs/sysid.md), held in the stand's fit",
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
    p.add_argument(
        "--kind",
        choices=("stand", "one-foot"),
        default="stand",
        help="with --synthesize: the stand excitation (default) or the one-foot one",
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
        if args.recording or args.out or args.plot or args.one_foot:
            raise UsageError(
                "--synthesize writes a recording: give no RECORDING, --one-foot, --out or --plot"
            )
        return _synthesize(args, joints)
    if args.robot_profile or args.kind != "stand":
        raise UsageError(
            "--robot-profile and --kind go with --synthesize (the fit writes a profile)"
        )
    if not args.recording and not args.one_foot:
        raise UsageError(
            "give a RECORDING.csv and/or --one-foot CSV to fit (or --synthesize OUT.csv)"
        )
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
    if args.kind == "one-foot":
        from naogait.sysid.one_foot import one_foot_excitation
        from naogait.sysid.synth import synthesize_one_foot

        if args.joints != "legs":
            raise UsageError("--kind one-foot excites every leg joint: give no --joints")
        t, q, _ = one_foot_excitation()
        meas, fsr = synthesize_one_foot(t, q, servo, args.latency, seed=args.seed)
        write_atomic(out, recording_csv(t, q, meas, fsr))
        print(f"wrote {out} ({len(t)} samples, {t[-1]:.1f} s: on each foot in turn)")
        return 0
    t, q = excitation(joints)
    meas = synthesize(t, q, servo, args.latency, seed=args.seed)
    write_atomic(out, recording_csv(t, q, meas))
    print(f"wrote {out} ({len(t)} samples, {t[-1]:.1f} s: {', '.join(joints)})")
    return 0


def _fit(args: argparse.Namespace, joints: tuple[str, ...]) -> int:
    from naogait.files import write_atomic
    from naogait.model.profile import profile_toml
    from naogait.sysid.loaded import gains_profile, with_gain_sigma

    inputs = [x for x in (args.recording, args.one_foot) if x]
    out = output_file(args.out, args.force, "--out", (".toml",), inputs) if args.out else None
    plot = output_file(args.plot, args.force, "--plot", PLOT_SUFFIXES) if args.plot else None
    loaded = _one_foot(args, joints) if args.one_foot else []
    gains = {f.joint: f.kp for f in loaded if f.trusted}
    progress = (lambda m: print(f"naogait: {m}", flush=True)) if not args.json else None
    if args.recording:
        profile, fits = _stand(args, joints, gains, progress)
    elif gains:
        profile, fits = (
            gains_profile(loaded, args.name, f"naogait sysid --one-foot {args.one_foot}"),
            [],
        )
    else:
        raise UsageError("the one-foot recording fits no servo's kp (none stayed linear)")
    profile = with_gain_sigma(profile, loaded)
    if out:
        write_atomic(out, profile_toml(profile))
    if plot:
        from naogait.report.figures import save
        from naogait.report.sysid_figure import one_foot_figure, sysid_figure

        save(sysid_figure(fits) if fits else one_foot_figure(loaded), plot)
        if fits and loaded:
            second = plot.with_name(f"{plot.stem}-one-foot{plot.suffix}")
            save(one_foot_figure(loaded), output_file(str(second), args.force, "--plot"))
    if args.json:
        print(to_json(_info(profile, fits, loaded)))
        return 0
    _print(profile, fits, loaded)
    for path in (out, plot):
        if path:
            print(f"wrote {path}")
    return 0


def _one_foot(args: argparse.Namespace, joints: tuple[str, ...]) -> list[Any]:
    """The kp fits of the one-foot recording (the loaded motors among ``joints``)."""
    from naogait.model import constants as c
    from naogait.sysid.fit import on_ticks
    from naogait.sysid.loaded import LOADED_MOTORS, identify_loaded
    from naogait.sysid.stand import resample

    rec = load_recording(args.one_foot)
    rec.require("joints", c.JOINT_NAMES)  # the arms' and head's angles move the CoM too
    rec.require("commands", tuple(j for j in c.ALL_LEG_JOINTS if j != "RHipYawPitch"))
    rec.require("fsr")
    t, q_cmd, q_meas = on_ticks(rec)
    _, fsr = resample(rec.t, rec.fsr, 0.01)
    chosen = tuple(j for j in joints if j in LOADED_MOTORS)
    return identify_loaded(t, q_cmd, q_meas, fsr[: len(t)], chosen)


def _stand(args: argparse.Namespace, joints: tuple[str, ...], gains: dict[str, float],
           progress: Any) -> tuple[Any, list[Any]]:  # fmt: skip
    from naogait.sysid.fit import HELD, identify, on_ticks

    rec = load_recording(args.recording)
    needed = (*joints, *(("RHipYawPitch",) if "LHipYawPitch" in joints else ()))
    rec.require("commands", tuple(needed))
    t, q_cmd, q_meas = on_ticks(rec)
    source = f"naogait sysid {args.recording}"
    if args.one_foot:
        source += f" --one-foot {args.one_foot}"
    return identify(
        t, q_cmd, q_meas, joints, args.name, source,
        held=() if args.fit_armature else HELD, progress=progress, kp=gains,
    )  # fmt: skip


def _info(profile: Any, fits: list[Any], loaded: list[Any]) -> dict[str, Any]:
    from naogait.sysid.fit import NUMBERS

    stand = {f.joint: f for f in fits}
    return {
        "latency_s": profile.latency,
        "joints": {
            j: {
                **{k: getattr(s, k) for k in NUMBERS},
                "sigma": dict(profile.sigma.get(j, {})),
                "latency_ticks": stand[j].latency_ticks if j in stand else None,
                "residual_rad": stand[j].rms if j in stand else profile.residual.get(j),
                "torque_limit_reached": stand[j].limit_reached if j in stand else None,
            }
            for j, s in profile.joints.items()
        },
        "one_foot": {
            f.joint: {
                "kp": f.kp, "sigma": f.sigma, "latency_ticks": f.latency_ticks,
                "residual_rad": f.rms, "load_range_Nm": f.load_range, "rows": f.rows,
                "trusted": f.trusted,
            }
            for f in loaded
        },
    }  # fmt: skip


def _print(profile: Any, fits: list[Any], loaded: list[Any]) -> None:
    if loaded:
        print("one foot:     kp N m/rad    load N m  ms  RMS deg")
        for f in loaded:
            note = "" if f.trusted else "  not linear (saturated or moved): kp not used"
            print(f"{f.joint:<13} {_pm(f.kp, f.sigma, 1):>13} {f.load_range:>9.2f} "
                  f"{f.latency_ticks * 10:>3} {math.degrees(f.rms):>8.3f}{note}")  # fmt: skip
    if fits:
        print(f"{'joint':<13} {'kp N m/rad':>15} {'damping N m s/rad':>18} "
              f"{'armature g m^2':>16} {'friction N m':>15} {'torque N m':>14} {'ms':>3} "
              f"{'RMS deg':>8}")  # fmt: skip
    for f in fits:
        s = profile.sigma.get(f.joint, {})
        cells = [
            _pm(f.servo.kp, s.get("kp"), 1),
            _pm(f.servo.damping, s.get("damping"), 3),
            _pm(f.servo.armature * 1e3, s.get("armature", math.nan) * 1e3, 3),
            _pm(f.servo.frictionloss, s.get("frictionloss"), 3),
            _pm(f.servo.torque_limit, s.get("torque_limit"), 2),
        ]
        print(f"{f.joint:<13} {cells[0]:>15} {cells[1]:>18} {cells[2]:>16} {cells[3]:>15} "
              f"{cells[4]:>14} {f.latency_ticks * 10:>3} {math.degrees(f.rms):>8.3f}")  # fmt: skip
    worst = max([f.rms for f in fits] or [f.rms for f in loaded if f.trusted] or [0.0])
    print(f"latency {profile.latency * 1000:.0f} ms (median); +- 1 sigma (?: not pinned by "
          f"the data); worst residual {math.degrees(worst):.3f} deg")  # fmt: skip
    unreached = [f.joint for f in fits if not f.limit_reached]
    if unreached:
        print("torque limit of " + ", ".join(unreached) + ": never reached by the recording "
              "(the nominal kept)")  # fmt: skip
    if fits and loaded:
        print("kp of " + ", ".join(f.joint for f in loaded if f.trusted) + ": the one-foot fit's")


def _pm(v: float, s: float | None, digits: int) -> str:
    """value+-sigma; +-? where the data do not pin the number."""
    if s is None or not math.isfinite(s):
        return f"{v:.{digits}f}+-?"
    return f"{v:.{digits}f}+-{s:.{digits}f}"
