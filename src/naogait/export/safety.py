"""Safety checks before a joint trajectory goes to a real Nao.

Refused (unless forced): an angle outside the joint limits less a margin, a velocity above the
joint's maximum, unequal HipYawPitch angles, a first posture far from NAOqi's StandInit without
a slow enough transition, or a walk that falls in simulation. Every violation is listed with
its joint, time, value and limit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.model.posture import from_dict

#: Margin kept from the mechanical limits [rad].
LIMIT_MARGIN = 0.02
#: NAOqi's StandInit posture (approximately, NAOqi 2.x) [rad].
STAND_INIT = from_dict(
    {
        "HeadPitch": -0.17,
        "LShoulderPitch": 1.4,
        "LShoulderRoll": 0.3,
        "LElbowYaw": -1.39,
        "LElbowRoll": -1.0,
        "LHipPitch": -0.45,
        "LKneePitch": 0.7,
        "LAnklePitch": -0.35,
        "RHipPitch": -0.45,
        "RKneePitch": 0.7,
        "RAnklePitch": -0.35,
        "RShoulderPitch": 1.4,
        "RShoulderRoll": -0.3,
        "RElbowYaw": 1.39,
        "RElbowRoll": 1.0,
    }
)
#: The move from StandInit to the first posture may use at most this fraction of the
#: joints' maximum velocities (otherwise: a slower transition is needed).
TRANSITION_SPEED_FRACTION = 0.2


@dataclass(frozen=True)
class Violation:
    """One reason to refuse: ``kind``, ``joint``, ``time`` [s], ``value`` and ``limit``."""

    kind: str
    joint: str
    time: float
    value: float
    limit: float

    def __str__(self) -> str:
        if self.kind == "falls in simulation":
            return f"falls in simulation at t = {self.time:.2f} s"
        return (
            f"{self.kind}: {self.joint} = {self.value:.4g} at t = {self.time:.2f} s "
            f"(limit {self.limit:.4g})"
        )


def check(
    jt: JointTrajectory,
    transition: float,
    margin: float = LIMIT_MARGIN,
    fell_at: float | None = None,
) -> list[Violation]:
    """All violations of a trajectory played after a ``transition`` [s] from StandInit."""
    out: list[Violation] = []
    lo, hi = c.LOWER + margin, c.UPPER - margin
    for j, name in enumerate(c.JOINT_NAMES):
        for bound, bad, kind in (
            (lo[j], jt.q[:, j] < lo[j], "below limit"),
            (hi[j], jt.q[:, j] > hi[j], "above limit"),
        ):
            if bad.any():
                k = int(np.argmax(bad))
                out.append(
                    Violation(
                        f"position {kind}", name, float(jt.t[k]), float(jt.q[k, j]), float(bound)
                    )
                )
        fast = np.abs(jt.qd[:, j]) > c.MAX_VELOCITY[j]
        if fast.any():
            k = int(np.argmax(np.abs(jt.qd[:, j])))
            out.append(
                Violation(
                    "velocity above maximum",
                    name,
                    float(jt.t[k]),
                    float(jt.qd[k, j]),
                    float(c.MAX_VELOCITY[j]),
                )
            )
    hyp = np.abs(jt.q[:, c.JOINT_INDEX["LHipYawPitch"]] - jt.q[:, c.JOINT_INDEX["RHipYawPitch"]])
    if np.any(hyp > 1e-9):
        k = int(np.argmax(hyp))
        out.append(
            Violation("unequal HipYawPitch", "RHipYawPitch", float(jt.t[k]), float(hyp[k]), 0.0)
        )
    needed = np.abs(jt.q[0] - STAND_INIT) / (TRANSITION_SPEED_FRACTION * c.MAX_VELOCITY)
    j = int(np.argmax(needed))
    if needed[j] > transition:
        out.append(
            Violation(
                "first posture too far from StandInit for the transition",
                c.JOINT_NAMES[j],
                0.0,
                float(needed[j]),
                float(transition),
            )
        )
    if fell_at is not None:
        out.append(Violation("falls in simulation", "torso", float(fell_at), 1.0, 0.0))
    return out
