"""The thesis's modified Denavit-Hartenberg (Khalil-Dombre) chains, vectorised over samples.

Each row is ``^{i-1}T_i = Rot_x(alpha_i) Trans_x(d_i) Rot_z(theta_i) Trans_z(r_i)`` (appendix A).
The tables are Tables 2.1-2.4 of the thesis with the numeric constants it never prints,
derived in docs/kinematics.md:

* legs (frames 1-12, support foot first): d3 = d11 = tibia, d4 = d10 = thigh,
  r6 = r7 = hip spacing / sqrt(2) (frames 6 and P at the crossing of the two HipYawPitch axes),
  theta_P = 45 deg (A.7);
* arms (13-17 right, 18-22 left): r13 = -r18 = -98 mm, d15 = -d20 = -15 mm, r15 = r20 = 105 mm,
  r17 = r22 = 55.95 mm, alpha17 = +90 deg (Table 2.2; the printed A.18 has the wrong sign);
  the 135 mm vertical shoulder offset above P, which the tables cannot express, is a fixed
  translation before rows 13 and 18 (:data:`T_P_SHOULDER_BASE`);
* head (23-24): r23 = 161.5 mm from the kinematic P (126.5 mm above the NAOqi torso origin,
  which lies 35 mm above P).

All angles here are the thesis's theta [rad]; NAOqi angles are mapped in :mod:`.mapping`.
Lengths are in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np

from naogait.model import constants as c

_D = math.pi / 180.0


@dataclass(frozen=True)
class MDHRow:
    """One MDH row: alpha [rad], d [m], r [m]; theta is the joint variable [rad]."""

    alpha: float
    d: float
    r: float


LEG_ROWS: Final = (
    MDHRow(90 * _D, 0.0, 0.0),  # 1  RAnkleRoll (support foot)
    MDHRow(90 * _D, 0.0, 0.0),  # 2  RAnklePitch
    MDHRow(0.0, c.TIBIA_LENGTH, 0.0),  # 3  RKneePitch
    MDHRow(0.0, c.THIGH_LENGTH, 0.0),  # 4  RHipPitch
    MDHRow(-90 * _D, 0.0, 0.0),  # 5  RHipRoll
    MDHRow(90 * _D, 0.0, c.HIP_OFFSET_Y * math.sqrt(2.0)),  # 6  RHipYawPitch (r6)
    MDHRow(-90 * _D, 0.0, c.HIP_OFFSET_Y * math.sqrt(2.0)),  # 7  LHipYawPitch (r7), parent 6
    MDHRow(90 * _D, 0.0, 0.0),  # 8  LHipRoll
    MDHRow(-90 * _D, 0.0, 0.0),  # 9  LHipPitch
    MDHRow(0.0, c.THIGH_LENGTH, 0.0),  # 10 LKneePitch
    MDHRow(0.0, c.TIBIA_LENGTH, 0.0),  # 11 LAnklePitch
    MDHRow(90 * _D, 0.0, 0.0),  # 12 LAnkleRoll (free foot)
)
#: The kinematic pelvis frame P lies this far below the NAOqi torso origin [m] (axes parallel).
P_BELOW_TORSO: Final = c.HIP_OFFSET_Z - c.HIP_AXES_INTERSECTION_Z
THETA_P: Final = 45 * _D  # fixed angle of A.7, ^6T_P = Rot_x(theta_P)

ARM_ROWS: Final = {
    "right": (
        MDHRow(-90 * _D, 0.0, -c.SHOULDER_OFFSET_Y),  # 13 RShoulderPitch
        MDHRow(90 * _D, 0.0, 0.0),  # 14 RShoulderRoll
        MDHRow(90 * _D, -c.ELBOW_OFFSET_Y, c.UPPER_ARM_LENGTH),  # 15 RElbowYaw
        MDHRow(-90 * _D, 0.0, 0.0),  # 16 RElbowRoll
        MDHRow(90 * _D, 0.0, c.LOWER_ARM_LENGTH),  # 17 RWristYaw (Table 2.2, not A.18)
    ),
    "left": (
        MDHRow(-90 * _D, 0.0, c.SHOULDER_OFFSET_Y),  # 18 LShoulderPitch
        MDHRow(90 * _D, 0.0, 0.0),  # 19 LShoulderRoll
        MDHRow(90 * _D, c.ELBOW_OFFSET_Y, c.UPPER_ARM_LENGTH),  # 20 LElbowYaw
        MDHRow(-90 * _D, 0.0, 0.0),  # 21 LElbowRoll
        MDHRow(90 * _D, 0.0, c.LOWER_ARM_LENGTH),  # 22 LWristYaw
    ),
}
HEAD_ROWS: Final = (
    MDHRow(0.0, 0.0, c.NECK_OFFSET_Z + P_BELOW_TORSO),  # 23 HeadYaw
    MDHRow(-90 * _D, 0.0, 0.0),  # 24 HeadPitch
)


def _translation(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def rot_x(angle: float) -> np.ndarray:
    """Homogeneous rotation about x by ``angle`` [rad], shape (4, 4)."""
    ca, sa = math.cos(angle), math.sin(angle)
    T = np.eye(4)
    T[1:3, 1:3] = ((ca, -sa), (sa, ca))
    return T


#: P -> base of the shoulder rows: the vertical offset Table 2.2/2.3 cannot express [m].
T_P_SHOULDER_BASE: Final = _translation(0.0, 0.0, c.SHOULDER_OFFSET_Z + P_BELOW_TORSO)
T_6_P: Final = rot_x(THETA_P)


def row_transform(row: MDHRow, theta: np.ndarray) -> np.ndarray:
    """``^{i-1}T_i`` for joint values ``theta`` [rad], shape (N,) -> (N, 4, 4)."""
    theta = np.asarray(theta, dtype=float)
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = math.cos(row.alpha), math.sin(row.alpha)
    T = np.zeros((*theta.shape, 4, 4))
    T[..., 0, 0], T[..., 0, 1], T[..., 0, 3] = ct, -st, row.d
    T[..., 1, 0], T[..., 1, 1], T[..., 1, 2], T[..., 1, 3] = ca * st, ca * ct, -sa, -row.r * sa
    T[..., 2, 0], T[..., 2, 1], T[..., 2, 2], T[..., 2, 3] = sa * st, sa * ct, ca, row.r * ca
    T[..., 3, 3] = 1.0
    return T


def chain(
    rows: tuple[MDHRow, ...], theta: np.ndarray, base: np.ndarray | None = None
) -> np.ndarray:
    """Frames of a serial chain: ``base @ ^0T_1 ... ^{i-1}T_i`` for every i.

    Args:
        rows: the chain's MDH rows.
        theta: joint values [rad], shape (N, len(rows)).
        base: optional constant (4, 4) or per-sample (N, 4, 4) transform before row 1.
    Returns:
        shape (N, len(rows), 4, 4).
    """
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    n = theta.shape[0]
    out = np.empty((n, len(rows), 4, 4))
    T = np.broadcast_to(np.eye(4) if base is None else base, (n, 4, 4))
    for i, row in enumerate(rows):
        T = T @ row_transform(row, theta[:, i])
        out[:, i] = T
    return out


@dataclass(frozen=True)
class LegFrames:
    """MDH frames of the leg chain, all expressed in frame 0 (support foot, at the ankle).

    Attributes:
        T_0_i: frames 1..12, shape (N, 12, 4, 4) (index k holds frame k + 1).
        T_0_P: pelvis frame P, shape (N, 4, 4).
    """

    T_0_i: np.ndarray
    T_0_P: np.ndarray


def leg_frames(theta: np.ndarray) -> LegFrames:
    """Forward model (2.1)-(2.7): support foot -> pelvis P -> free foot.

    Args:
        theta: thesis angles theta_1..theta_12 [rad], shape (N, 12).
    """
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    support = chain(LEG_ROWS[:6], theta[:, :6])
    T_0_6 = support[:, 5]
    free = chain(LEG_ROWS[6:], theta[:, 6:], base=T_0_6)
    return LegFrames(np.concatenate([support, free], axis=1), T_0_6 @ T_6_P)


def arm_frames(theta: np.ndarray, side: c.Side) -> np.ndarray:
    """Forward model (2.8)/(2.9): frames 13-17 (right) or 18-22 (left) in frame P.

    Args:
        theta: thesis angles [rad], shape (N, 5).
    Returns:
        shape (N, 5, 4, 4).
    """
    return chain(ARM_ROWS[side], theta, base=T_P_SHOULDER_BASE)


def head_frames(theta: np.ndarray) -> np.ndarray:
    """Forward model (2.10): frames 23-24 in frame P; theta shape (N, 2) -> (N, 2, 4, 4)."""
    return chain(HEAD_ROWS, theta)
