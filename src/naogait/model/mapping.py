"""Mapping between NAOqi joint angles q [rad] and the thesis's MDH angles theta [rad].

The thesis never states it; docs/kinematics.md derives it from the appendix-B frames and the
tests check it against MuJoCo on the MJCF built from NAOqi's geometry:

* free leg (7-12), arms (13-22), head (23-24): ``theta_i = q_i + theta_ref_i``;
* support leg (1-6), traversed foot -> torso, against NAOqi's torso -> foot axes:
  ``theta_i = -q_i + theta_ref_i``;

with ``theta_ref`` the MDH angles of NAOqi's zero posture (:data:`THETA_REF`). The thesis's
chain always stands on the right foot; a left-foot support uses the mirror image of the
robot (:func:`mirror_q`), which is exact because the Nao's kinematics are mirror-symmetric.
A consequence worth knowing: with one motor for both HipYawPitch joints (q_L = q_R), the MDH
angles satisfy ``theta_6 + theta_7 = 180 deg``, not the thesis's (5.1) ``theta_6 = theta_7``.
"""

from __future__ import annotations

import math
from typing import Final

import numpy as np

from naogait.model import constants as c

_D = math.pi / 180.0

#: MDH angles [rad] at NAOqi's zero posture, frames 1..24 (index k = frame k + 1).
THETA_REF: Final = (
    np.array(
        [90, 0, 0, 0, 45, 90, 90, 45, 0, 0, 0, 0, 0, 90, 0, 0, 90, 0, 90, 0, 0, 90, 0, -90],
        dtype=float,
    )
    * _D
)
THETA_REF.setflags(write=False)

#: NAOqi joints of MDH frames 1..12 when the RIGHT foot supports.
LEG_CHAIN: Final = (
    "RAnkleRoll",
    "RAnklePitch",
    "RKneePitch",
    "RHipPitch",
    "RHipRoll",
    "RHipYawPitch",
    "LHipYawPitch",
    "LHipRoll",
    "LHipPitch",
    "LKneePitch",
    "LAnklePitch",
    "LAnkleRoll",
)
ARM_CHAIN: Final = {"right": c.ARM_JOINTS["right"], "left": c.ARM_JOINTS["left"]}
_LEG_IDX: Final = np.array([c.JOINT_INDEX[n] for n in LEG_CHAIN])
_LEG_SIGN: Final = np.array([-1.0] * 6 + [1.0] * 6)
_ARM_IDX: Final = {s: np.array([c.JOINT_INDEX[n] for n in ARM_CHAIN[s]]) for s in ("left", "right")}
_ARM_REF: Final = {"right": THETA_REF[12:17], "left": THETA_REF[17:22]}
_HEAD_IDX: Final = np.array([c.JOINT_INDEX[n] for n in c.HEAD_JOINTS])


def _partner(name: str) -> str:
    if name[0] == "L" and name[1].isupper():
        return "R" + name[1:]
    if name[0] == "R" and name[1].isupper():
        return "L" + name[1:]
    return name


def _mirror_sign(name: str) -> float:
    # roll and yaw axes flip under the y -> -y reflection; pitch and the 45-degree
    # HipYawPitch axes map onto their partner's with the same angle.
    return 1.0 if "Pitch" in name else -1.0


_MIRROR_IDX: Final = np.array([c.JOINT_INDEX[_partner(n)] for n in c.JOINT_NAMES])
_MIRROR_SIGN: Final = np.array([_mirror_sign(_partner(n)) for n in c.JOINT_NAMES])


def mirror_q(q: np.ndarray) -> np.ndarray:
    """NAOqi angles of the mirror-image posture (reflection y -> -y), shape (..., 24)."""
    q = np.asarray(q, dtype=float)
    return q[..., _MIRROR_IDX] * _MIRROR_SIGN


def leg_theta(q: np.ndarray) -> np.ndarray:
    """theta_1..theta_12 [rad] of the right-support chain from NAOqi q, (N, 24) -> (N, 12)."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    return _LEG_SIGN * q[:, _LEG_IDX] + THETA_REF[:12]


def leg_q(theta: np.ndarray) -> dict[str, np.ndarray]:
    """Inverse of :func:`leg_theta`: NAOqi angles [rad] of the 12 leg joints by name."""
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    q = _LEG_SIGN * (theta - THETA_REF[:12])
    return {name: q[:, k] for k, name in enumerate(LEG_CHAIN)}


def arm_theta(q: np.ndarray, side: c.Side) -> np.ndarray:
    """MDH angles of one arm (13-17 right, 18-22 left) [rad], (N, 24) -> (N, 5)."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    return q[:, _ARM_IDX[side]] + _ARM_REF[side]


def head_theta(q: np.ndarray) -> np.ndarray:
    """MDH angles theta_23, theta_24 [rad], (N, 24) -> (N, 2)."""
    q = np.atleast_2d(np.asarray(q, dtype=float))
    return q[:, _HEAD_IDX] + THETA_REF[22:24]
