"""``naogait joints GAIT``: joint trajectories from the coupled IK, limits, residual."""

from __future__ import annotations

import argparse
import math

from naogait.cli.common import (
    add_force,
    add_gait_arg,
    add_json,
    add_rate,
    finite_float,
    output_file,
    to_json,
    warn,
)
from naogait.cli.outputs import PLOT_SUFFIXES


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_gait_arg(p)
    add_rate(p)
    p.add_argument(
        "--arm-swing",
        type=finite_float,
        default=0.0,
        metavar="DEG",
        help="shoulder-pitch swing per stride, opposite to the legs [deg] (-60 to 60)",
    )
    p.add_argument("--csv", metavar="FILE", help="write time + 24 NAOqi joint angles [rad]")
    p.add_argument("--plot", metavar="PNG", help="write the joint/residual figure")
    add_json(p, "the summary")
    add_force(p)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from naogait.files import write_atomic
    from naogait.kinematics.summary import joints_csv, joints_summary
    from naogait.pipeline import prepare

    if args.csv:
        output_file(args.csv, args.force, "--csv", (".csv",), [args.gait])
    if args.plot:
        output_file(args.plot, args.force, "--plot", PLOT_SUFFIXES, [args.gait])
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
