"""``naogait joints GAIT``: joint trajectories from the coupled IK, limits, residual."""

from __future__ import annotations

import argparse
import io

import numpy as np

from naogait.cli.common import to_json
from naogait.files import write_atomic
from naogait.gait import feasibility
from naogait.gait.presets import PRESETS, load_gait
from naogait.gait.trajectory import DEFAULT_RATE, GaitTrajectory, generate
from naogait.kinematics.joints import JointTrajectory, gait_joints
from naogait.model import constants as c


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("joints", help="joint trajectories of a gait (coupled 11-DOF IK)")
    p.add_argument("gait", help=f"preset ({', '.join(PRESETS)}) or .toml gait file")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="sampling rate [Hz]")
    p.add_argument(
        "--arm-swing",
        type=float,
        default=0.0,
        metavar="DEG",
        help="shoulder-pitch swing per stride, opposite to the legs [deg]",
    )
    p.add_argument("--csv", metavar="FILE", help="write time + 24 NAOqi joint angles [rad]")
    p.add_argument("--plot", metavar="PNG", help="write the joint/residual figure")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run)


def joints_csv(jt: JointTrajectory) -> str:
    """CSV: ``time`` [s] then the 24 NAOqi joint names [rad] (the ALMemory recording layout)."""
    out = io.StringIO()
    out.write(",".join(("time", *c.JOINT_NAMES)) + "\n")
    for k in range(len(jt.t)):
        out.write(f"{jt.t[k]:.6f}," + ",".join(f"{v:.10g}" for v in jt.q[k]) + "\n")
    return out.getvalue()


def joints_for(
    spec: str, rate: float, arm_swing_deg: float
) -> tuple[GaitTrajectory, JointTrajectory, str]:
    """Load, sample, check and solve a gait: (trajectory, joint trajectory, name)."""
    params, meta = load_gait(spec)
    traj = generate(params, rate)
    feasibility.check(traj)
    return traj, gait_joints(traj, np.radians(arm_swing_deg)), meta.get("name", spec)


def run(args: argparse.Namespace) -> int:
    _, jt, name = joints_for(args.gait, args.rate, args.arm_swing)
    if args.csv:
        write_atomic(args.csv, joints_csv(jt))
    if args.plot:
        from naogait.report.figures import save
        from naogait.report.joint_figures import joints_figure

        save(joints_figure(jt, name), args.plot)
    residual_max = float(jt.ik.residual.max())
    mismatch_max = float(np.abs(jt.ik.hyp_mismatch).max())
    info = {
        "gait": name,
        "samples": len(jt.t),
        "duration_s": float(jt.t[-1]),
        "ik_converged": bool(jt.ik.converged.all()),
        "ik_residual_max_rad2": residual_max,
        "ik_residual_rms_rad": float(np.sqrt(jt.ik.residual.mean())),
        "hipyawpitch_12dof_mismatch_max_rad": mismatch_max,
        "limit_violations": [
            {"joint": v.joint, "kind": v.kind, "time_s": v.time, "value": v.value, "limit": v.limit}
            for v in jt.violations
        ],
    }
    if args.json:
        print(to_json(info))
        return 0
    print(
        f"{name}: {len(jt.t)} samples, coupled IK "
        f"{'converged' if info['ik_converged'] else 'did NOT converge everywhere'}, "
        f"max orientation error {np.sqrt(residual_max):.2e} rad, "
        f"12-DOF HipYawPitch mismatch up to {mismatch_max:.2e} rad"
    )
    if jt.violations:
        print(f"{len(jt.violations)} limit violation(s):")
        for v in jt.violations:
            print(f"  {v}")
    else:
        print("all joints within their position and velocity limits")
    return 0
