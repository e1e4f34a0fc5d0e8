"""``naogait model``: write the MJCF/URDF of the Nao V5 and summarise its mass properties."""

from __future__ import annotations

import argparse

from naogait.cli.common import (
    add_force,
    add_json,
    add_posture_args,
    output_file,
    posture_from_args,
    to_json,
)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--mjcf", metavar="FILE", help="write the MuJoCo model here")
    p.add_argument("--urdf", metavar="FILE", help="write the URDF (Pinocchio-loadable) here")
    add_json(p, "the summary")
    add_posture_args(p)
    add_force(p)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from naogait.files import write_atomic
    from naogait.model import constants as c
    from naogait.model.inertial import TOTAL_MASS
    from naogait.model.mjcf import build_mjcf
    from naogait.model.urdf import build_urdf
    from naogait.sim.checks import model_summary

    if args.mjcf:
        output_file(args.mjcf, args.force, "--mjcf", (".xml", ".mjcf"))
    if args.urdf:
        output_file(args.urdf, args.force, "--urdf", (".urdf", ".xml"))
    q = posture_from_args(args)
    written = []
    if args.mjcf:
        written.append(str(write_atomic(args.mjcf, build_mjcf())))
    if args.urdf:
        written.append(str(write_atomic(args.urdf, build_urdf())))
    info = model_summary(q) | {"written": written}
    if args.json:
        print(to_json(info))
    else:
        com = np.asarray(info["com_m"]) * 1e3
        print(
            f"Nao V5: {c.N_JOINTS} joints, {len(c.MOTOR_NAMES)} motors, "
            f"mass {TOTAL_MASS:.5f} kg, COM ({com[0]:.1f}, {com[1]:.1f}, {com[2]:.1f}) mm "
            f"at posture {args.posture!r}"
        )
        for w in written:
            print(f"wrote {w}")
    return 0
