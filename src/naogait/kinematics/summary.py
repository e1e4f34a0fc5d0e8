"""Summary of a joint trajectory for reports and the command line (JSON-ready)."""

from __future__ import annotations

import io

import numpy as np

from naogait.kinematics.joints import IK_TOLERANCE, JointTrajectory
from naogait.model import constants as c


def joints_summary(jt: JointTrajectory, name: str) -> dict[str, object]:
    """Samples, the coupled IK's convergence and orientation error, the 12-DOF HipYawPitch
    mismatch, and every limit violation (SI units)."""
    err = jt.ik_error
    return {
        "gait": name,
        "samples": len(jt.t),
        "duration_s": float(jt.t[-1]),
        "ik_converged": bool(jt.ik is None or jt.ik.converged.all()),
        "ik_error_max_rad": float(err.max()),
        "ik_tolerance_rad": IK_TOLERANCE,
        "ik_within_tolerance": bool(err.max() <= IK_TOLERANCE),
        "hipyawpitch_12dof_mismatch_max_rad": float(
            0.0 if jt.ik is None else np.abs(jt.ik.hyp_mismatch).max()
        ),
        "limit_violations": [
            {"joint": v.joint, "kind": v.kind, "time_s": v.time, "value": v.value, "limit": v.limit}
            for v in jt.violations
        ],
    }


def joints_csv(jt: JointTrajectory) -> str:
    """CSV: ``time`` [s] then the 24 NAOqi joint names [rad] (the ALMemory recording layout)."""
    out = io.StringIO()
    out.write(",".join(("time", *c.JOINT_NAMES)) + "\n")
    np.savetxt(out, np.c_[jt.t, jt.q], delimiter=",", fmt=["%.6f"] + ["%.10g"] * c.N_JOINTS)
    return out.getvalue()
