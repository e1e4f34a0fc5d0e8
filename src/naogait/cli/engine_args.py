"""The online walk engine's options: for the verbs that measure a walk (``robustness``,
``pushes``) ``--engine [--velocity VX,VY,OMEGA_DEG] [--engine-config FILE.toml]`` in place of
the GAIT; for the verbs that walk it (``walk``, ``export``) the commands from ``--velocity``
and ``--duration``, ``--commands FILE.toml`` or ``--to X,Y,YAW_DEG`` (docs/engine.md)."""

from __future__ import annotations

import argparse
import math
from typing import TYPE_CHECKING

from naogait.cli.common import UsageError, parse_triple

if TYPE_CHECKING:
    from naogait.engine.motion import Command
    from naogait.engine.params import EngineParams

#: The engine's commands for a walk: (commands, duration [s], goal pose or None).
Walk = tuple["list[Command]", float, "tuple[float, float, float] | None"]

#: The speed the engine walks at when measured without --velocity (the thesis gaits' speed).
DEFAULT_VELOCITY = "0.07,0,0"


def add_engine_flags(p: argparse.ArgumentParser, engine_help: str, velocity_help: str) -> None:
    """--engine, --velocity, --engine-config (the flags every engine verb has)."""
    p.add_argument("--engine", action="store_true", help=engine_help)
    p.add_argument("--velocity", metavar="VX,VY,OMEGA", help=velocity_help)
    p.add_argument(
        "--engine-config", metavar="TOML", help="--engine: the engine's parameters (docs/engine.md)"
    )


def add_engine_args(p: argparse.ArgumentParser, gait_help: str) -> None:
    """GAIT (optional with --engine), --engine, --velocity, --engine-config."""
    p.add_argument("gait", nargs="?", help=gait_help)
    add_engine_flags(
        p,
        "measure the online walk engine (docs/engine.md) instead of a GAIT",
        f"--engine: the command [m/s, m/s, deg/s] (default {DEFAULT_VELOCITY})",
    )


def engine_setup(
    args: argparse.Namespace, verb: str
) -> tuple[list[Command], EngineParams, str] | None:
    """With --engine: the commands (stand 0.5 s, then the velocity), the parameters and a name
    for the reports; None for a GAIT. One line for every misuse."""
    if not args.engine:
        if args.velocity or args.engine_config:
            raise UsageError(f"{verb}: --velocity and --engine-config go with --engine")
        if not args.gait:
            raise UsageError(f"{verb}: give a GAIT (a preset or a .toml file) or --engine")
        return None
    if args.gait:
        raise UsageError(f"{verb}: --engine walks by itself: give a GAIT or --engine, not both")
    return engine_velocity(args, verb)


def engine_velocity(args: argparse.Namespace, verb: str) -> tuple[list[Command], EngineParams, str]:
    """The engine walking at ``--velocity`` (default :data:`DEFAULT_VELOCITY`) after standing
    0.5 s, its ``--engine-config`` parameters and a name for the reports."""
    from naogait.engine.motion import straight
    from naogait.engine.params import EngineParams, load_engine_params

    if getattr(args, "controller", None) or getattr(args, "closed_loop", False):
        raise UsageError(f"{verb}: --engine closes its own loop (no --closed-loop)")
    vx, vy, om = parse_triple(args.velocity or DEFAULT_VELOCITY, "--velocity")
    if abs(vx) + abs(vy) + abs(om) == 0.0:
        raise UsageError(f"{verb}: --velocity 0,0,0 does not walk")
    params = load_engine_params(args.engine_config) if args.engine_config else EngineParams()
    return straight(vx, vy, math.radians(om)), params, f"engine {vx:g},{vy:g},{om:g}"


def engine_commands(args: argparse.Namespace, verb: str, params: EngineParams) -> Walk:
    """The commands, the duration [s] and the goal of ``--to X,Y,YAW_DEG`` (stand 0.5 s, then
    walk to the pose; by default long enough for a quarter of the engine's speeds, plus 12 s),
    ``--commands FILE`` (until 4 s after the last) or ``--velocity VX,VY,W --duration S``
    (stand 0.5 s, then walk S)."""
    from naogait.engine.motion import straight
    from naogait.engine.run import MAX_DURATION, load_commands

    if args.to:
        x, y, yaw = parse_triple(args.to, "--to")
        goal = (x, y, math.radians(yaw))
        need = math.hypot(x, y) / (0.25 * max(params.max_vx, 1e-3))
        need += abs(goal[2]) / (0.25 * max(params.max_turn, 1e-3)) + 12.0
        duration = args.duration if args.duration is not None else min(need, MAX_DURATION)
        return straight(0.0), duration, goal
    if args.commands:
        commands = load_commands(args.commands)
        duration = args.duration if args.duration is not None else commands[-1][0] + 4.0
        return commands, duration, None
    if not args.velocity:
        raise UsageError(
            f"{verb}: --engine needs --velocity VX,VY,W (with --duration S), --commands FILE "
            "or --to X,Y,YAW"
        )
    if args.duration is None:
        raise UsageError(f"{verb}: --velocity needs --duration S")
    vx, vy, om = parse_triple(args.velocity, "--velocity")
    return straight(vx, vy, math.radians(om)), args.duration + 0.5, None
