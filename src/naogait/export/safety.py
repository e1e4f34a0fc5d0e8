"""Safety checks before a joint trajectory goes to a real Nao, and the export policy.

Refused (unless forced): any non-finite angle or velocity (the initial posture included), an
angle outside the joint limits less a margin, a velocity above the joint's maximum, unequal
HipYawPitch angles, a coupled-IK orientation error above the tolerance
(:data:`naogait.kinematics.joints.IK_TOLERANCE`), a first posture far from NAOqi's StandInit
without a slow enough transition, or a walk that falls in simulation with the servos the robot
has (pure PD: the robot receives angles only, no torque feedforward). Every violation is a
:class:`~naogait.kinematics.joints.LimitViolation` with its joint, time, value and limit.
"""

from __future__ import annotations

import numpy as np

from naogait.errors import UnsafeTrajectoryError
from naogait.kinematics.joints import JointTrajectory, LimitViolation, check_trajectory
from naogait.model import constants as c
from naogait.model.posture import from_dict
from naogait.sim.config import SimConfig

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


def check(
    jt: JointTrajectory,
    transition: float,
    margin: float = LIMIT_MARGIN,
    fell_at: float | None = None,
) -> list[LimitViolation]:
    """All violations of a trajectory played after a ``transition`` [s] from StandInit."""
    out = list(check_trajectory(jt.t, jt.q, jt.qd, margin, jt.ik_error))
    if any(v.kind == "non-finite" for v in out):
        return out
    hyp = np.abs(jt.q[:, c.JOINT_INDEX["LHipYawPitch"]] - jt.q[:, c.JOINT_INDEX["RHipYawPitch"]])
    if np.any(hyp > 1e-9):
        k = int(np.argmax(hyp))
        out.append(LimitViolation("RHipYawPitch", "coupling", float(jt.t[k]), float(hyp[k]), 0.0))
    needed = np.abs(jt.q[0] - STAND_INIT) / (TRANSITION_SPEED_FRACTION * c.MAX_VELOCITY)
    j = int(np.argmax(needed))
    if needed[j] > transition:
        out.append(
            LimitViolation(c.JOINT_NAMES[j], "transition", 0.0, float(needed[j]), transition)
        )
    if fell_at is not None:
        out.append(LimitViolation("torso", "fall", float(fell_at), float(fell_at), 0.0))
    return sorted(out, key=lambda v: (v.kind != "non-finite", v.time, v.joint))


def robot_sim_config(cfg: SimConfig | None = None) -> SimConfig:
    """The simulation settings of the export's fall check: ``cfg`` with pure PD servos."""
    return (cfg or SimConfig()).replace(feedforward=False)


def assess(
    jt: JointTrajectory,
    transition: float,
    sim_check: bool = True,
    cfg: SimConfig | None = None,
) -> list[LimitViolation]:
    """The export policy's check: :func:`check`, and (with ``sim_check``) a simulation with
    the robot's servos (:func:`robot_sim_config`) for a fall — only of a trajectory that is
    otherwise finite."""
    problems = check(jt, transition)
    if sim_check and not any(v.kind == "non-finite" for v in problems):
        from naogait.sim.playback import simulate

        r = simulate(jt, robot_sim_config(cfg))
        if r.fell:
            problems = check(jt, transition, fell_at=r.t_fall)
    return problems


def enforce(what: str, problems: list[LimitViolation], force: bool) -> list[str]:
    """Refuse (:class:`UnsafeTrajectoryError`) unless ``force``; non-finite values are refused
    even then. Returns the violations as text (to record in a forced export)."""
    text = [str(v) for v in problems]
    finite_problem = [v for v in problems if v.kind == "non-finite"]
    if finite_problem:
        raise UnsafeTrajectoryError(what, finite_problem, forceable=False)
    if problems and not force:
        raise UnsafeTrajectoryError(what, problems)
    return text
