"""``naogait stand``: release the robot on the floor holding a posture, report the drift."""

from __future__ import annotations

import argparse

from naogait.cli.common import add_posture_args, posture_from_args, to_json
from naogait.sim.stand import stand


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("stand", help="simulate standing still; report torso drift and tilt")
    p.add_argument("--duration", type=float, default=5.0, help="simulated time [s]")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_posture_args(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    result = stand(posture_from_args(args), args.duration)
    info = result.summary()
    if args.json:
        print(to_json(info))
    elif result.fell:
        print(
            f"FELL after {result.t_fall:.2f} s (torso tilted past "
            f"{info['fall_tilt_rad']:.2f} rad); max tilt {result.max_tilt:.4f} rad"
        )
    else:
        print(
            f"stood {info['duration_s']:.2f} s: torso height drift "
            f"{result.height_drift * 1e3:.3f} mm, max tilt {result.max_tilt:.4f} rad"
        )
    return 0
