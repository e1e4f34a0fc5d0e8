"""``naogait export GAIT --naoqi DIR`` (a Nao V5, NAOqi) or ``--lola DIR`` (a Nao V6, LoLA):
the robot's files with the safety checks of the policy.

Everything is checked before anything is written (a refusal leaves the folder as it was);
the folder is then written as one unit, its manifest last (docs/export.md).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from naogait.cli.common import (
    UsageError,
    add_rate,
    add_sim_args,
    finite_float,
    output_dir,
    sim_config,
)
from naogait.cli.engine_args import add_engine_flags
from naogait.cli.export_checked import checked_engine, checked_gait
from naogait.export.script_params import SDKS, ScriptParams

if TYPE_CHECKING:
    pass


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "gait", nargs="?", help="preset or a .toml gait or plan file (or --engine instead)"
    )
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--naoqi", metavar="DIR", help="output directory for NAOqi (a Nao V5)")
    where.add_argument(
        "--lola",
        metavar="DIR",
        help="output directory for LoLA (a Nao V6, --robot nao-v6, the default with --lola): "
        "the same walk, controller or engine at LoLA's 12-ms cycle (docs/export.md)",
    )
    add_engine_flags(
        p,
        "export the online walk engine (runs on the robot every cycle: 10 ms on NAOqi, 12 ms on "
        "LoLA; docs/engine.md) "
        "instead of a GAIT, with --velocity and --duration, --commands or --to",
        "--engine: the command [m/s, m/s, deg/s]",
    )
    p.add_argument("--duration", type=finite_float, metavar="S", help="--engine: walk time [s]")
    p.add_argument(
        "--commands",
        metavar="TOML",
        help="--engine: a timed list of velocity commands ([[command]] t, vx, vy, turn_deg)",
    )
    p.add_argument(
        "--to", metavar="X,Y,YAW_DEG", help="--engine: walk to this pose [m, m, deg] and stop"
    )
    p.add_argument(
        "--excitation",
        metavar="JOINTS",
        help="instead of a GAIT: the identification script for a robot on a stand, exciting "
        "JOINTS one at a time (legs, or comma-separated leg motors), or with one-foot the "
        "robot on the floor standing on each foot in turn (docs/sysid.md)",
    )
    p.add_argument(
        "--sdk",
        choices=SDKS,
        default=None,
        help="naoqi (default): NAOqi 2.1/2.8, Python 2.7; qi: NAOqi 2.9, Python 3",
    )
    p.add_argument(
        "--ip",
        help="robot address written in the script (default nao.local; the closed-loop "
        "script runs on the robot: 127.0.0.1)",
    )
    p.add_argument("--port", type=int, default=9559, help="NAOqi port (1-65535)")
    add_rate(p, "trajectory rate")
    p.add_argument("--record-rate", type=finite_float, default=50.0, help="ALMemory sampling [Hz]")
    p.add_argument(
        "--transition",
        type=finite_float,
        default=4.0,
        help="time to move from StandInit to the first posture [s]",
    )
    p.add_argument(
        "--arm-swing",
        type=finite_float,
        default=0.0,
        metavar="DEG",
        help="shoulder-pitch swing per stride [deg] (-60 to 60)",
    )
    p.add_argument("--csv", action="store_true", help="also write joints.csv")
    p.add_argument(
        "--slope",
        metavar="DEG[,DIR]",
        help="confirm the floor slope a sloped walk was planned for (the robot checks it too)",
    )
    p.add_argument(
        "--no-sim-check",
        action="store_true",
        help="skip the simulation check (a forced check: needs --force, and is recorded)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="export despite violations (recorded; the script asks for confirmation) and "
        "into an existing directory (naogait's stale files there are removed)",
    )
    add_sim_args(p)


#: The options only --engine takes.
ENGINE_ONLY = ("velocity", "duration", "commands", "to", "engine_config")


def _run_excitation(args: argparse.Namespace) -> int:
    """``export --excitation JOINTS``: the stand identification folder."""
    from naogait.cli.sysid_cmd import joints_arg
    from naogait.export.excitation import export_excitation

    given = [
        flag
        for flag, bad in (
            ("GAIT", args.gait),
            ("--engine", args.engine),
            ("--closed-loop", args.closed_loop),
            ("--csv", args.csv),
            ("--slope", args.slope),
            ("--no-sim-check", args.no_sim_check),
            ("--arm-swing", args.arm_swing != 0.0),
            ("--robot-profile", args.robot_profile and args.excitation != "one-foot"),
            *((f"--{n.replace('_', '-')}", getattr(args, n) is not None) for n in ENGINE_ONLY),
        )
        if bad
    ]
    if given:
        raise UsageError(f"export: {', '.join(given)} do(es) not go with --excitation")
    ip = args.ip or "127.0.0.1"
    params = ScriptParams(ip, args.port, 100.0, args.transition)
    if not params.local:
        raise UsageError(f"--ip {ip}: the excitation samples every 10 ms on the robot (127.0.0.1)")
    if args.excitation == "one-foot":
        return _run_one_foot(args, params)
    joints = joints_arg(args.excitation, "--excitation")
    out = output_dir(args.naoqi, force=args.force, what="--naoqi")
    for f in export_excitation(joints, out, args.sdk, params):
        print(f"wrote {f}")
    return 0


def _run_one_foot(args: argparse.Namespace, params: ScriptParams) -> int:
    """``export --excitation one-foot``: the one-foot identification folder, checked in
    simulation with ``--robot-profile``'s servos (default: the nominal ones)."""
    from naogait.export.one_foot import export_one_foot
    from naogait.model.actuation import ServoParams
    from naogait.model.profile import load_profile

    servo = ServoParams()
    if args.robot_profile:
        servo = ServoParams(joints=load_profile(args.robot_profile).joints)
    out = output_dir(args.naoqi, force=args.force, what="--naoqi")
    for f in export_one_foot(out, args.sdk, params, servo):
        print(f"wrote {f}")
    return 0


def _engine_misuse(args: argparse.Namespace) -> None:
    """One line for the options that do not go with (or need) --engine."""
    if not args.engine:
        given = [f"--{n.replace('_', '-')}" for n in ENGINE_ONLY if getattr(args, n) is not None]
        if given:
            raise UsageError(f"export: {', '.join(given)} go with --engine")
        if not args.gait:
            raise UsageError("export: give a GAIT (a preset or a .toml file) or --engine")
        return
    if args.gait:
        raise UsageError("export: --engine walks by itself: give a GAIT or --engine, not both")
    for flag, bad in (
        ("--closed-loop", args.closed_loop),
        ("--controller", args.controller),
        ("--csv", args.csv),
        ("--slope", args.slope),
        ("--arm-swing", args.arm_swing != 0.0),
    ):
        if bad:
            raise UsageError(f"export: {flag} is not for --engine (it walks on a flat floor)")


def _wrote(paths: list[Path]) -> int:
    for f in paths:
        print(f"wrote {f}")
    return 0


def _lola_target(args: argparse.Namespace) -> None:
    """``--lola`` walks a LoLA robot (the V6 by default), ``--naoqi`` a NAOqi one; the NAOqi
    script's options do not go with --lola."""
    from naogait.model.robot import robot as robot_of

    if args.lola is None:
        if args.robot is not None and robot_of(args.robot).interface != "naoqi":
            raise UsageError(f"--robot {args.robot} walks through LoLA: export with --lola DIR")
        args.sdk = args.sdk or "naoqi"
        return
    args.robot = args.robot or "nao-v6"
    if robot_of(args.robot).interface != "lola":
        raise UsageError(f"--lola is for a LoLA robot (--robot nao-v6), not {args.robot}")
    for flag, given in (
        ("--excitation", args.excitation is not None),
        ("--sdk", args.sdk is not None),
        ("--ip", args.ip is not None),
        ("--port", args.port != 9559),
        ("--record-rate", args.record_rate != 50.0),
        ("--csv", args.csv),
    ):
        if given:
            raise UsageError(f"export: {flag} is for --naoqi (LoLA runs on the robot's socket)")


def _run_lola(args: argparse.Namespace) -> int:
    """``export GAIT|--engine --lola DIR``: the checks simulated on the V6, then the folder."""
    if args.engine:
        from naogait.engine.export import export_lola_engine

        out, motion, forced, info = checked_engine(args, args.lola, "--lola")
        robot = sim_config(args).robot
        return _wrote(
            export_lola_engine(motion, motion.duration, out, args.transition, forced, info, robot)
        )
    from naogait.export.lola import export_lola_gait

    out, g, cfg, forced, info = checked_gait(args, args.lola, "--lola")
    ctl = cfg.controller
    return _wrote(export_lola_gait(g.joints, out, ctl, args.transition, cfg.robot, forced, info))


def run(args: argparse.Namespace) -> int:
    from naogait.export.bundle import export
    from naogait.kinematics.summary import joints_csv

    _lola_target(args)
    if args.excitation is not None:
        return _run_excitation(args)
    _engine_misuse(args)
    if args.lola is not None:
        return _run_lola(args)
    closed = bool(args.closed_loop) or args.engine
    ip = args.ip or ("127.0.0.1" if closed else "nao.local")
    params = ScriptParams(ip, args.port, args.record_rate, args.transition)
    if closed and not params.local:
        what = "engine" if args.engine else "closed-loop"
        raise UsageError(
            f"--ip {ip}: the {what} script runs on the robot itself (127.0.0.1): a 10-ms "
            "loop cannot hold over the network (docs/export.md)"
        )
    if args.engine:
        from naogait.engine.export import export_engine

        out, motion, forced, info = checked_engine(args, args.naoqi, "--naoqi")
        return _wrote(export_engine(motion, motion.duration, out, args.sdk, params, forced, info))
    if closed and args.csv:
        raise UsageError("--csv is for the open-loop export")
    out, g, cfg, forced, info = checked_gait(args, args.naoqi, "--naoqi")
    csv_text = joints_csv(g.joints) if args.csv else None
    return _wrote(export(g.joints, out, args.sdk, params, cfg.controller, forced, csv_text, info))
