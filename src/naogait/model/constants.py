"""Every number and name of the Nao V5 that naogait uses, in SI units, in one place.

Sources (see docs/robot-model.md for the full citation of each number):

* joint names and order: NAOqi ``ALMotion.getBodyNames("Body")`` without LHand/RHand;
* joint limits [rad], maximum velocities [rad/s], maximum torques [N m], gear ratios: the
  Nao V5 description ``naoV50_generated_urdf/nao.urdf`` of the ros-naoqi ``nao_description``
  package, generated from Aldebaran's robot data (it agrees with the Aldebaran 2.1 "Joints"
  tables to 0.01 rad);
* link dimensions: Aldebaran 2.1 documentation "Links" page for the Nao V4/V5 (the same numbers
  appear in the thesis, appendix B: 102.9, 100, 45.19, (0, +-50, -85), (0, +-98, 100), 126.5);
* FSR positions: the same URDF (``*Fsr*_sensor_fixedjoint``), on the sole plane;
* sole outline: a rectangle enclosing the FSRs and the bumpers (no published outline).

Nothing else in the package holds a robot number: import it from here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType
from typing import Final, Literal

import numpy as np

from naogait.errors import JointLimitError, UnknownJointError

Side = Literal["left", "right"]

#: NAOqi joint order used by every array of shape (..., 24) in naogait.
JOINT_NAMES: Final[tuple[str, ...]] = (
    "HeadYaw",
    "HeadPitch",
    "LShoulderPitch",
    "LShoulderRoll",
    "LElbowYaw",
    "LElbowRoll",
    "LWristYaw",
    "LHipYawPitch",
    "LHipRoll",
    "LHipPitch",
    "LKneePitch",
    "LAnklePitch",
    "LAnkleRoll",
    "RHipYawPitch",
    "RHipRoll",
    "RHipPitch",
    "RKneePitch",
    "RAnklePitch",
    "RAnkleRoll",
    "RShoulderPitch",
    "RShoulderRoll",
    "RElbowYaw",
    "RElbowRoll",
    "RWristYaw",
)
N_JOINTS: Final[int] = len(JOINT_NAMES)
JOINT_INDEX: Final = MappingProxyType({name: i for i, name in enumerate(JOINT_NAMES)})

LEG_JOINTS: Final = {
    side: tuple(
        f"{side[0].upper()}{j}"
        for j in ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
    )
    for side in ("left", "right")
}
ARM_JOINTS: Final = {
    side: tuple(
        f"{side[0].upper()}{j}"
        for j in ("ShoulderPitch", "ShoulderRoll", "ElbowYaw", "ElbowRoll", "WristYaw")
    )
    for side in ("left", "right")
}
HEAD_JOINTS: Final = ("HeadYaw", "HeadPitch")

#: The one motor that drives both HipYawPitch joints (LHipYawPitch = RHipYawPitch in NAOqi).
COUPLED_MASTER: Final = "LHipYawPitch"
COUPLED_SLAVE: Final = "RHipYawPitch"
#: The 23 motors (NAOqi actuates RHipYawPitch through LHipYawPitch).
MOTOR_NAMES: Final[tuple[str, ...]] = tuple(n for n in JOINT_NAMES if n != COUPLED_SLAVE)


@dataclass(frozen=True)
class JointSpec:
    """One hinge joint of the Nao V5.

    Attributes:
        name: NAOqi name.
        lower, upper: position limits [rad].
        max_velocity: no-load speed limit [rad/s].
        max_torque: torque limit used by the servos [N m].
        gear_ratio: motor-to-joint reduction [-].
        axis: unit axis in the parent body frame (NAOqi torso axes at the zero posture) [-].
    """

    name: str
    lower: float
    upper: float
    max_velocity: float
    max_torque: float
    gear_ratio: float
    axis: tuple[float, float, float]


_S = 1.0 / math.sqrt(2.0)
_X, _Y, _Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)

# name: (lower, upper, max_velocity, max_torque, gear_ratio, axis)
_JOINT_TABLE: Final = {
    "HeadYaw": (-2.08567, 2.08567, 8.26797, 1.547, 150.27, _Z),
    "HeadPitch": (-0.671952, 0.514872, 7.19407, 1.532, 173.22, _Y),
    "LShoulderPitch": (-2.08567, 2.08567, 8.26797, 1.329, 150.27, _Y),
    "LShoulderRoll": (-0.314159, 1.32645, 7.19407, 1.7835, 173.22, _Z),
    "LElbowYaw": (-2.08567, 2.08567, 8.26797, 1.547, 150.27, _X),
    "LElbowRoll": (-1.54462, -0.0349066, 7.19407, 1.532, 173.22, _Z),
    "LWristYaw": (-1.82387, 1.82387, 24.6229, 0.4075, 50.61, _X),
    "LHipYawPitch": (-1.14529, 0.740718, 4.16174, 3.348, 201.3, (0.0, _S, -_S)),
    "LHipRoll": (-0.379435, 0.79046, 4.16174, 3.348, 201.3, _X),
    "LHipPitch": (-1.53589, 0.48398, 6.40239, 3.023, 130.85, _Y),
    "LKneePitch": (-0.0923279, 2.11255, 6.40239, 3.023, 130.85, _Y),
    "LAnklePitch": (-1.18944, 0.922581, 6.40239, 3.023, 130.85, _Y),
    "LAnkleRoll": (-0.397761, 0.768992, 4.16174, 3.348, 201.3, _X),
    "RHipYawPitch": (-1.14529, 0.740718, 4.16174, 3.348, 201.3, (0.0, _S, _S)),
    "RHipRoll": (-0.79046, 0.379435, 4.16174, 3.348, 201.3, _X),
    "RHipPitch": (-1.53589, 0.48398, 6.40239, 3.023, 130.85, _Y),
    "RKneePitch": (-0.0923279, 2.11255, 6.40239, 3.023, 130.85, _Y),
    "RAnklePitch": (-1.1863, 0.932006, 6.40239, 3.023, 130.85, _Y),
    "RAnkleRoll": (-0.768992, 0.397761, 4.16174, 3.348, 201.3, _X),
    "RShoulderPitch": (-2.08567, 2.08567, 8.26797, 1.329, 150.27, _Y),
    "RShoulderRoll": (-1.32645, 0.314159, 7.19407, 1.7835, 173.22, _Z),
    "RElbowYaw": (-2.08567, 2.08567, 8.26797, 1.547, 150.27, _X),
    "RElbowRoll": (0.0349066, 1.54462, 7.19407, 1.532, 173.22, _Z),
    "RWristYaw": (-1.82387, 1.82387, 24.6229, 0.4075, 50.61, _X),
}

JOINTS: Final = MappingProxyType(
    {name: JointSpec(name, *_JOINT_TABLE[name]) for name in JOINT_NAMES}
)
LOWER: Final = np.array([JOINTS[n].lower for n in JOINT_NAMES])  # [rad], shape (24,)
UPPER: Final = np.array([JOINTS[n].upper for n in JOINT_NAMES])  # [rad], shape (24,)
MAX_VELOCITY: Final = np.array([JOINTS[n].max_velocity for n in JOINT_NAMES])  # [rad/s]
MAX_TORQUE: Final = np.array([JOINTS[n].max_torque for n in JOINT_NAMES])  # [N m]
for _arr in (LOWER, UPPER, MAX_VELOCITY, MAX_TORQUE):
    _arr.setflags(write=False)

# --- link dimensions [m] (Aldebaran "Links" page, Nao V4/V5) -------------------------------
NECK_OFFSET_Z: Final = 0.1265  # torso -> HeadYaw
SHOULDER_OFFSET_Y: Final = 0.098  # torso -> {L,R}ShoulderPitch, lateral
SHOULDER_OFFSET_Z: Final = 0.100  # torso -> {L,R}ShoulderPitch, vertical
UPPER_ARM_LENGTH: Final = 0.105  # ShoulderRoll -> ElbowYaw, along x
ELBOW_OFFSET_Y: Final = 0.015  # ShoulderRoll -> ElbowYaw, lateral (+ left arm, - right arm)
LOWER_ARM_LENGTH: Final = 0.05595  # ElbowRoll -> WristYaw
HAND_OFFSET_X: Final = 0.05775  # WristYaw -> hand (end effector)
HAND_OFFSET_Z: Final = 0.01231
HIP_OFFSET_Y: Final = 0.050  # torso -> {L,R}HipYawPitch, lateral
HIP_OFFSET_Z: Final = 0.085  # torso -> {L,R}HipYawPitch, downwards
THIGH_LENGTH: Final = 0.100  # HipPitch -> KneePitch
TIBIA_LENGTH: Final = 0.1029  # KneePitch -> AnklePitch
FOOT_HEIGHT: Final = 0.04519  # AnkleRoll -> sole plane

#: The two 45-degree HipYawPitch axes meet this far above the hip centres [m]: the origin of the
#: thesis's kinematic pelvis frame P (and of MDH frame 6), HIP_OFFSET_Y * tan(45 deg).
HIP_AXES_INTERSECTION_Z: Final = HIP_OFFSET_Y

# --- feet -----------------------------------------------------------------------------------
#: Sole rectangle of the LEFT foot in its l_sole frame [m]: (x_min, x_max, y_min, y_max).
#: The right foot is its mirror image (y -> -y). The rectangle encloses the four FSRs with
#: a 20 mm margin and reaches the bumpers (x = 87.6 mm); the real outline is rounded.
SOLE_RECT_LEFT: Final = (-0.050, 0.100, -0.040, 0.050)
SOLE_THICKNESS: Final = 0.010  # collision box thickness above the sole plane [m]

#: FSR names and positions (x, y) [m] in their foot's sole frame (z = 0 on the sole).
FSR_NAMES: Final = {
    "left": ("LFsrFL", "LFsrFR", "LFsrRL", "LFsrRR"),
    "right": ("RFsrFL", "RFsrFR", "RFsrRL", "RFsrRR"),
}
FSR_POSITIONS: Final = MappingProxyType(
    {
        "LFsrFL": (0.07025, 0.0299),
        "LFsrFR": (0.07025, -0.0231),
        "LFsrRL": (-0.03025, 0.0299),
        "LFsrRR": (-0.02965, -0.0191),
        "RFsrFL": (0.07025, 0.0231),
        "RFsrFR": (0.07025, -0.0299),
        "RFsrRL": (-0.03025, 0.0191),
        "RFsrRR": (-0.02965, -0.0299),
    }
)
FSR_MAX_FORCE: Final = 25.0  # upper end of each FSR's measurable range [N]

#: ALMemory keys of what naogait's scripts record and read back (NAOqi 2.x names).
FSR_KEYS: Final = tuple(
    f"Device/SubDeviceList/{foot}/FSR/{pos}/Sensor/Value"
    for foot in ("LFoot", "RFoot")
    for pos in ("FrontLeft", "FrontRight", "RearLeft", "RearRight")
)
ALL_LEG_JOINTS: Final = (*LEG_JOINTS["left"], *LEG_JOINTS["right"])
POSITION_KEYS: Final = MappingProxyType(
    {j: f"Device/SubDeviceList/{j}/Position/Sensor/Value" for j in JOINT_NAMES}
)
CURRENT_KEYS: Final = MappingProxyType(
    {j: f"Device/SubDeviceList/{j}/ElectricCurrent/Sensor/Value" for j in JOINT_NAMES}
)
#: Torso inertial unit: gyroscope [rad/s] and the fused inertial angles [rad].
GYRO_KEYS: Final = tuple(
    f"Device/SubDeviceList/InertialSensor/Gyroscope{a}/Sensor/Value" for a in ("X", "Y", "Z")
)
ANGLE_KEYS: Final = tuple(
    f"Device/SubDeviceList/InertialSensor/Angle{a}/Sensor/Value" for a in ("X", "Y")
)

GRAVITY: Final = 9.81  # [m/s^2]


def sole_rect(side: Side) -> tuple[float, float, float, float]:
    """Sole rectangle (x_min, x_max, y_min, y_max) [m] of one foot in its sole frame (the
    right foot mirrors the left: y -> -y)."""
    x0, x1, y0, y1 = SOLE_RECT_LEFT
    return (x0, x1, y0, y1) if side == "left" else (x0, x1, -y1, -y0)


def sole_polygon(side: Side) -> np.ndarray:
    """Corners of the sole rectangle of one foot in its sole frame [m], shape (4, 2), CCW."""
    x0, x1, y0, y1 = sole_rect(side)
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])


def sole_corners_fsr_order(side: Side) -> np.ndarray:
    """The sole rectangle's corners in the FSR order (front-left, front-right, rear-left,
    rear-right) [m], shape (4, 2): each FSR region of the sole holds one corner."""
    x0, x1, y0, y1 = sole_rect(side)
    return np.array([[x1, y1], [x1, y0], [x0, y1], [x0, y0]])


def fsr_positions(side: Side) -> np.ndarray:
    """The foot's FSR positions in the FSR order [m] in its sole frame, shape (4, 2)."""
    return np.array([FSR_POSITIONS[n] for n in FSR_NAMES[side]])


def joint_index(name: str) -> int:
    """Index of a NAOqi joint in :data:`JOINT_NAMES`; :class:`UnknownJointError` otherwise."""
    try:
        return JOINT_INDEX[name]
    except KeyError:
        raise UnknownJointError(name, JOINT_NAMES) from None


def check_limits(q: np.ndarray, t: np.ndarray | None = None, margin: float = 0.0) -> None:
    """Raise :class:`JointLimitError` for the first sample outside the limits.

    Args:
        q: joint angles [rad], shape (24,) or (N, 24), NAOqi order.
        t: sample times [s], shape (N,), used in the message.
        margin: the range is shrunk by this much on both sides [rad].
    """
    q2 = np.atleast_2d(np.asarray(q, dtype=float))
    if q2.shape[-1] != N_JOINTS:
        from naogait.errors import ParameterError

        raise ParameterError("q", q2.shape, f"must have {N_JOINTS} columns (NAOqi order)")
    lo, hi = LOWER + margin, UPPER - margin
    bad = ~((q2 >= lo) & (q2 <= hi))  # NaN counts as out of range
    if bad.any():
        k, j = np.argwhere(bad)[0]
        time = None if t is None else float(np.asarray(t)[k])
        raise JointLimitError(JOINT_NAMES[j], q2[k, j], lo[j], hi[j], time)
