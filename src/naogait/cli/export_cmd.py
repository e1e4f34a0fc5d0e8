"""``naogait export GAIT --naoqi DIR``: NAOqi files with the safety checks of the policy."""

from __future__ import annotations

import argparse
import math
import sys

from naogait.cli.common import (
    UsageError,
    add_gait_arg,
    add_sim_args,
    finite_float,
    output_dir,
    sim_config,
)
from naogait.export import safety
from naogait.export.naoqi import SDKS, ScriptParams, export
from naogait.gait.trajectory import DEFAULT_RATE
from naogait.kinematics.summary import joints_csv
from naogait.pipeline import prepare


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("export", help="export a gait for NAOqi (json, script, csv) with checks")
    add_gait_arg(p)
    p.add_argument("--naoqi", metavar="DIR", required=True, help="output directory")
    p.add_argument(
        "--sdk",
        choices=SDKS,
        default="naoqi",
        help="naoqi: NAOqi 2.1/2.8, Python 2.7; qi: NAOqi 2.9, Python 3",
    )
    p.add_argument("--ip", default="nao.local", help="robot address written in the script")
    p.add_argument("--port", type=int, default=9559, help="NAOqi port (1-65535)")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="trajectory rate [Hz]")
    p.add_argument("--record-rate", type=finite_float, default=50.0, help="ALMemory sampling [Hz]")
    p.add_argument(
        "--transition",
        type=finite_float,
        default=4.0,
        help="time to move from StandInit to the first posture [s]",
    )
    p.add_argument("--arm-swing", type=finite_float, default=0.0, metavar="DEG")
    p.add_argument("--csv", action="store_true", help="also write joints.csv")
    p.add_argument("--no-sim-check", action="store_true", help="skip the simulation (fall) check")
    p.add_argument(
        "--force",
        action="store_true",
        help="export despite violations (recorded in the files) and into an existing directory",
    )
    add_sim_args(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    params = ScriptParams(args.ip, args.port, args.record_rate, args.transition)
    out = output_dir(args.naoqi, force=args.force, what="--naoqi")
    g = prepare(args.gait, args.rate, math.radians(args.arm_swing))
    if args.closed_loop and args.csv:
        raise UsageError("--csv is for the open-loop export")
    problems = safety.assess(g.joints, params.transition, not args.no_sim_check, sim_config(args))
    forced = safety.enforce(g.name, problems, args.force)
    for v in forced:
        print(f"naogait: forced past: {v}", file=sys.stderr)
    cfg = sim_config(args)
    if cfg.controller is not None:
        from naogait.export.closed_loop import export_closed_loop

        written = export_closed_loop(g.joints, out, args.sdk, params, cfg.controller, forced)
    else:
        written = export(
            g.joints, out, args.sdk, params, joints_csv(g.joints) if args.csv else None, forced
        )
    for f in written:
        print(f"wrote {f}")
    return 0
