"""The Nao V5 as a kinematic tree rooted at the torso, in NAOqi conventions.

Every body frame has its origin on its joint and, at the zero posture, axes parallel to the
torso's. This is the layout of NAOqi, of the V5 URDF and of the thesis's "raw" inertial data,
and it is what the MJCF and URDF builders emit.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

from naogait.model import constants as c


@dataclass(frozen=True)
class TreeBody:
    """One body: ``name`` hangs from ``parent`` through hinge ``joint`` placed at ``pos`` [m]
    in the parent frame (``joint`` is None and ``parent`` None for the root torso)."""

    name: str
    parent: str | None
    joint: str | None
    pos: tuple[float, float, float]


def _side_bodies(side: c.Side) -> list[TreeBody]:
    s = 1.0 if side == "left" else -1.0
    L, lo = ("L", "l") if side == "left" else ("R", "r")
    return [
        TreeBody(
            f"{L}Pelvis", "torso", f"{L}HipYawPitch", (0.0, s * c.HIP_OFFSET_Y, -c.HIP_OFFSET_Z)
        ),
        TreeBody(f"{L}Hip", f"{L}Pelvis", f"{L}HipRoll", (0.0, 0.0, 0.0)),
        TreeBody(f"{L}Thigh", f"{L}Hip", f"{L}HipPitch", (0.0, 0.0, 0.0)),
        TreeBody(f"{L}Tibia", f"{L}Thigh", f"{L}KneePitch", (0.0, 0.0, -c.THIGH_LENGTH)),
        TreeBody(f"{L}AnklePitch", f"{L}Tibia", f"{L}AnklePitch", (0.0, 0.0, -c.TIBIA_LENGTH)),
        TreeBody(f"{lo}_ankle", f"{L}AnklePitch", f"{L}AnkleRoll", (0.0, 0.0, 0.0)),
        TreeBody(
            f"{L}Shoulder",
            "torso",
            f"{L}ShoulderPitch",
            (0.0, s * c.SHOULDER_OFFSET_Y, c.SHOULDER_OFFSET_Z),
        ),
        TreeBody(f"{L}Bicep", f"{L}Shoulder", f"{L}ShoulderRoll", (0.0, 0.0, 0.0)),
        TreeBody(
            f"{L}Elbow",
            f"{L}Bicep",
            f"{L}ElbowYaw",
            (c.UPPER_ARM_LENGTH, s * c.ELBOW_OFFSET_Y, 0.0),
        ),
        TreeBody(f"{L}ForeArm", f"{L}Elbow", f"{L}ElbowRoll", (0.0, 0.0, 0.0)),
        TreeBody(f"{lo}_wrist", f"{L}ForeArm", f"{L}WristYaw", (c.LOWER_ARM_LENGTH, 0.0, 0.0)),
    ]


BODIES: Final[tuple[TreeBody, ...]] = (
    TreeBody("torso", None, None, (0.0, 0.0, 0.0)),
    TreeBody("Neck", "torso", "HeadYaw", (0.0, 0.0, c.NECK_OFFSET_Z)),
    TreeBody("Head", "Neck", "HeadPitch", (0.0, 0.0, 0.0)),
    *_side_bodies("left"),
    *_side_bodies("right"),
)
SOLE_BODY: Final = {"left": "l_ankle", "right": "r_ankle"}
SOLE_SITE: Final = {"left": "l_sole", "right": "r_sole"}


def children(name: str) -> list[TreeBody]:
    """Direct children of a body, in declaration order."""
    return [b for b in BODIES if b.parent == name]
