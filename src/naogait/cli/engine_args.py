"""The online walk engine's options for the verbs that measure a walk (``robustness``,
``pushes``): ``--engine [--velocity VX,VY,OMEGA_DEG] [--engine-config FILE.toml]`` in place of
the GAIT (docs/engine.md)."""

from __future__ import annotations

import argparse
import math
from typing import TYPE_CHECKING

from naogait.cli.common import UsageError, parse_triple

if TYPE_CHECKING:
    from naogait.engine.motion import Command
    from naogait.engine.params import EngineParams

#: The speed the engine walks at when measured without --velocity (the thesis gaits' speed).
DEFAULT_VELOCITY = "0.07,0,0"


def add_engine_args(p: argparse.ArgumentParser, gait_help: str) -> None:
    """GAIT (optional with --engine), --engine, --velocity, --engine-config."""
    p.add_argument("gait", nargs="?", help=gait_help)
    p.add_argument(
        "--engine",
        action="store_true",
        help="measure the online walk engine (docs/engine.md) instead of a GAIT",
    )
    p.add_argument(
        "--velocity",
        metavar="VX,VY,OMEGA",
        help=f"--engine: the command [m/s, m/s, deg/s] (default {DEFAULT_VELOCITY})",
    )
    p.add_argument(
        "--engine-config", metavar="TOML", help="--engine: the engine's parameters (docs/engine.md)"
    )


def engine_setup(
    args: argparse.Namespace, verb: str
) -> tuple[list[Command], EngineParams, str] | None:
    """With --engine: the commands (stand 0.5 s, then the velocity), the parameters and a name
    for the reports; None for a GAIT. One line for every misuse."""
    from naogait.engine.motion import straight
    from naogait.engine.params import EngineParams, load_engine_params

    if not args.engine:
        if args.velocity or args.engine_config:
            raise UsageError(f"{verb}: --velocity and --engine-config go with --engine")
        if not args.gait:
            raise UsageError(f"{verb}: give a GAIT (a preset or a .toml file) or --engine")
        return None
    if args.gait:
        raise UsageError(f"{verb}: --engine walks by itself: give a GAIT or --engine, not both")
    if getattr(args, "controller", None) or getattr(args, "closed_loop", False):
        raise UsageError(f"{verb}: --engine closes its own loop (no --closed-loop)")
    vx, vy, om = parse_triple(args.velocity or DEFAULT_VELOCITY, "--velocity")
    if abs(vx) + abs(vy) + abs(om) == 0.0:
        raise UsageError(f"{verb}: --velocity 0,0,0 does not walk")
    params = load_engine_params(args.engine_config) if args.engine_config else EngineParams()
    return straight(vx, vy, math.radians(om)), params, f"engine {vx:g},{vy:g},{om:g}"
