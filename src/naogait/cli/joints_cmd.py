"""``naogait joints GAIT``: joint trajectories from the coupled IK, limits, residual."""

from __future__ import annotations

import argparse
import math

import numpy as np

from naogait.cli.common import add_gait_arg, finite_float, to_json, warn
from naogait.files import write_atomic
from naogait.gait.trajectory import DEFAULT_RATE
from naogait.kinematics.summary import joints_csv, joints_summary
from naogait.pipeline import prepare


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("joints", help="joint trajectories of a gait (coupled 11-DOF IK)")
    add_gait_arg(p)
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="sampling rate [Hz]")
    p.add_argument(
        "--arm-swing",
        type=finite_float,
        default=0.0,
        metavar="DEG",
        help="shoulder-pitch swing per stride, opposite to the legs [deg]",
    )
    p.add_argument("--csv", metavar="FILE", help="write time + 24 NAOqi joint angles [rad]")
    p.add_argument("--plot", metavar="PNG", help="write the joint/residual figure")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    g = prepare(args.gait, args.rate, math.radians(args.arm_swing))
    jt = g.joints
    if args.csv:
        write_atomic(args.csv, joints_csv(jt))
    if args.plot:
        from naogait.report.figures import save
        from naogait.report.joint_figures import joints_figure

        save(joints_figure(jt, g.name), args.plot)
    info = joints_summary(jt, g.name)
    if not info["ik_within_tolerance"]:
        warn(
            f"the coupled IK misses the swing-foot orientation by up to "
            f"{np.degrees(float(info['ik_error_max_rad'])):.2f} deg (tolerance "  # type: ignore[arg-type]
            f"{np.degrees(float(info['ik_tolerance_rad'])):.1f} deg): export refuses this gait"  # type: ignore[arg-type]
        )
    if args.json:
        print(to_json(info))
        return 0
    print(
        f"{g.name}: {len(jt.t)} samples, coupled IK "
        f"{'converged' if info['ik_converged'] else 'did NOT converge everywhere'}, "
        f"max orientation error {np.degrees(float(info['ik_error_max_rad'])):.3f} deg, "  # type: ignore[arg-type]
        f"12-DOF HipYawPitch mismatch up to "
        f"{float(info['hipyawpitch_12dof_mismatch_max_rad']):.2e} rad"  # type: ignore[arg-type]
    )
    if jt.violations:
        print(f"{len(jt.violations)} limit violation(s):")
        for v in jt.violations:
            print(f"  {v}")
    else:
        print("all joints within their position and velocity limits")
    return 0
