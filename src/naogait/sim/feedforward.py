"""Torque feedforward of the servos: the model's inverse dynamics of the planned motion.

Each motor's command is ``tau = kp (q* - q) + kd (dq* - dq) + tau_ff``, capped at the joint's
maximum torque. ``tau_ff`` is what the planned motion needs, from naogait's Newton-Euler model
(:mod:`naogait.dynamics.newton_euler`) with the simulation's armature, plus the passive joint
damping ``b dq*`` the motor must overcome. It follows from the joint trajectory alone:

* a foot carries load only when it is down: the support foot always, the other one when the
  planned sole is within :data:`DOWN_HEIGHT` of the support sole's plane;
* with both feet down the split is set by the model ZMP ``p`` (the same for any split): each
  foot takes a share inversely proportional to the distance from ``p`` to its sole rectangle,
  ``share_left = d_right / (d_left + d_right)`` (all of it for the foot under the ZMP, 1/2 each
  when the ZMP is under neither or both); this is continuous as a foot lands or lifts, since
  the ZMP is then inside the support sole;
* inverse dynamics is linear in the contact wrenches, so
  ``share * tau(rooted at left) + (1 - share) * tau(rooted at right)`` is the torque with the
  left foot carrying ``share`` of the ground wrench;
* the LHipYawPitch motor drives both HipYawPitch joints: it gets the sum of their torques.

Without it (``SimConfig(feedforward=False)``, ``naogait simulate --no-feedforward``) the
servos are pure PD and sag under load by ``tau / kp`` (0.3-0.8 deg at the legs), which lands
each swing foot early and tilted (docs/simulation.md, "Servos").
"""

from __future__ import annotations

from typing import Final

import numpy as np

from naogait.dynamics.newton_euler import inverse_dynamics
from naogait.dynamics.zmp import zmp_from_wrench
from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.model import fk
from naogait.sim.model import SimModel

#: A planned sole this close to the support sole's plane [m] is down and may carry load.
DOWN_HEIGHT: Final = 5e-4

_LHYP = c.JOINT_INDEX["LHipYawPitch"]
_RHYP = c.JOINT_INDEX["RHipYawPitch"]


def _rect_distance(p: np.ndarray, side: c.Side) -> np.ndarray:
    """Distance [m] from points p (N, 2) in a sole frame to that sole's rectangle (0 inside)."""
    x0, x1, y0, y1 = c.SOLE_RECT_LEFT
    if side == "right":
        y0, y1 = -y1, -y0
    dx = np.maximum.reduce([x0 - p[:, 0], np.zeros(len(p)), p[:, 0] - x1])
    dy = np.maximum.reduce([y0 - p[:, 1], np.zeros(len(p)), p[:, 1] - y1])
    return np.hypot(dx, dy)


def left_share(jt: JointTrajectory, zmp_left: np.ndarray) -> np.ndarray:
    """Share of the ground wrench on the left foot (N,), in [0, 1], given the model ZMP
    ``zmp_left`` [m] (N, 2) in the left sole frame (see the module docstring)."""
    T_left_right = fk.leg_fk(jt.q, "left").T_sole_swing
    both = np.abs(T_left_right[:, 2, 3]) < DOWN_HEIGHT
    d_left = _rect_distance(zmp_left, "left")
    # the ZMP in the right sole frame
    rel = zmp_left - T_left_right[:, :2, 3]
    p_right = np.einsum("nji,nj->ni", T_left_right[:, :2, :2], rel)
    d_right = _rect_distance(p_right, "right")
    total = d_left + d_right
    split = np.where(total > 0.0, d_right / np.where(total > 0.0, total, 1.0), 0.5)
    support = np.asarray(jt.support_left, dtype=float)
    return np.where(both, split, support)


def joint_feedforward(jt: JointTrajectory, sim: SimModel) -> np.ndarray:
    """Feedforward joint torques [N m], (N, 24), at the trajectory's samples (RHipYawPitch's
    own torque, before it is added to the LHipYawPitch motor's)."""
    n = len(jt.t)
    armature = sim.armature
    # The root sole is the world frame: a flat sole's world pose moves only the moment
    # reference, not the joint torques.
    rooted_left = inverse_dynamics(jt.q, jt.qd, jt.qdd, np.ones(n, bool), None, armature)
    share = left_share(jt, zmp_from_wrench(rooted_left.force, rooted_left.moment))
    tau = share[:, None] * rooted_left.tau
    right = np.flatnonzero(share < 1.0)
    if len(right):
        rooted_right = inverse_dynamics(
            jt.q[right], jt.qd[right], jt.qdd[right], np.zeros(len(right), bool), None, armature
        )
        tau[right] += (1.0 - share[right, None]) * rooted_right.tau
    return tau + sim.damping * jt.qd


def motor_feedforward(jt: JointTrajectory, sim: SimModel) -> np.ndarray:
    """Feedforward torques of the 23 motors [N m], (N, 23), in the order of
    :data:`~naogait.model.constants.MOTOR_NAMES` (frozen ones included)."""
    tau = joint_feedforward(jt, sim)
    tau[:, _LHYP] += tau[:, _RHYP]
    return tau[:, [c.JOINT_INDEX[n] for n in c.MOTOR_NAMES]]
