"""Shared CLI plumbing: one-line errors, JSON output, joint-angle and servo arguments."""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any, NoReturn

import numpy as np

from naogait.errors import NaogaitError
from naogait.model import constants as c
from naogait.model.posture import from_dict, posture
from naogait.sim.config import SimConfig


class UsageError(NaogaitError):
    """A malformed command line."""


class Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line and exit code 2 (no usage dump)."""

    def error(self, message: str) -> NoReturn:
        where = self.prog.removeprefix("naogait").strip()
        raise UsageError(f"{where + ': ' if where else ''}{message} (see --help)")


def _finite(obj: Any) -> Any:
    if isinstance(obj, float) and not math.isfinite(obj):
        raise ValueError(f"refusing to write a non-finite number ({obj}) to JSON")
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_finite(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _finite(obj.tolist())
    if isinstance(obj, np.floating | np.integer):
        return _finite(obj.item())
    return obj


def to_json(obj: Any) -> str:
    """JSON text of ``obj`` (numpy arrays as lists); NaN or inf are a bug, never written."""
    return json.dumps(_finite(obj), indent=2, allow_nan=False)


def add_posture_args(p: argparse.ArgumentParser) -> None:
    """--posture NAME and --set JOINT=VALUE ... [--deg]."""
    p.add_argument("--posture", default="walk_init", help="named base posture (zero, walk_init)")
    p.add_argument(
        "--set",
        metavar="JOINT=ANGLE",
        action="append",
        default=[],
        help="override one joint angle (radians, or degrees with --deg); repeatable",
    )
    p.add_argument("--deg", action="store_true", help="--set angles are in degrees")


def posture_from_args(args: argparse.Namespace) -> np.ndarray:
    """NAOqi posture [rad] from --posture/--set, checked against the joint limits."""
    angles: dict[str, float] = {}
    for item in args.set:
        name, sep, value = item.partition("=")
        if not sep:
            raise UsageError(f"--set expects JOINT=ANGLE, got {item!r}")
        try:
            x = float(value)
        except ValueError:
            raise UsageError(f"--set {name}: {value!r} is not a number") from None
        if not math.isfinite(x):
            raise UsageError(f"--set {name}: angle must be finite, got {value!r}")
        angles[name.strip()] = math.radians(x) if args.deg else x
    q = from_dict(angles, base=posture(args.posture))
    c.check_limits(q)
    return q


def fail(message: str) -> int:
    """Print the one-line error and return exit code 2."""
    print(f"naogait: error: {message}", file=sys.stderr)
    return 2


def add_servo_args(p: argparse.ArgumentParser) -> None:
    """--no-feedforward: simulate with pure PD servos."""
    p.add_argument(
        "--no-feedforward",
        action="store_true",
        help="simulate with pure PD servos, without the torque feedforward (docs/simulation.md)",
    )


def sim_config(args: argparse.Namespace) -> SimConfig:
    """The simulation settings the servo arguments ask for."""
    return SimConfig(feedforward=not args.no_feedforward)
