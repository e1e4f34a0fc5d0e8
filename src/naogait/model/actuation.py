"""Servo model of the Nao V5 joints for simulation: stiffness, damping, armature.

No official servo gains are published. The values below are naogait's documented choices
(docs/robot-model.md, "Servos"), overridable through :class:`ServoParams`:

* position gain ``kp`` [N m/rad] per joint group: a geared position servo at full stiffness
  (NAOqi stiffness 1.0) reaches its torque limit within about a degree of error:
  250 for the legs (3.0-3.3 N m at 0.7 deg), 100 for the arms, 60 for the head; the force is
  capped at each joint's maximum torque (:data:`naogait.model.constants.MAX_TORQUE`). Stiffer
  legs (400) vibrate on the floor with the 2 ms step; softer ones (60) cannot keep the
  chapter-7 gaits up (docs/simulation.md);
* viscous damping [N m s/rad];
* armature = rotor inertia x gear ratio^2 [kg m^2], with an estimated rotor inertia of the
  Nao's small coreless DC motors (:data:`ROTOR_INERTIA`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Final

from naogait.errors import ParameterError
from naogait.model import constants as c

#: Estimated rotor inertia of the Nao's DC motors [kg m^2] (order of a 17-22 mm coreless motor).
ROTOR_INERTIA: Final = 2.5e-8


def _group(name: str) -> str:
    if "Head" in name:
        return "head"
    if any(k in name for k in ("Shoulder", "Elbow", "Wrist")):
        return "arm"
    return "leg"


@dataclass(frozen=True)
class ServoParams:
    """Servo parameters by joint group ("leg", "arm", "head").

    Attributes:
        kp: position gain per group [N m/rad].
        damping: joint viscous damping per group [N m s/rad].
        rotor_inertia: motor rotor inertia [kg m^2]; armature = rotor_inertia * ratio^2.
    """

    kp: MappingProxyType[str, float] = field(
        default_factory=lambda: MappingProxyType({"leg": 250.0, "arm": 100.0, "head": 60.0})
    )
    damping: MappingProxyType[str, float] = field(
        default_factory=lambda: MappingProxyType({"leg": 1.0, "arm": 0.3, "head": 0.2})
    )
    rotor_inertia: float = ROTOR_INERTIA

    def __post_init__(self) -> None:
        for attr in ("kp", "damping"):
            table = getattr(self, attr)
            if set(table) != {"leg", "arm", "head"}:
                raise ParameterError(attr, dict(table), "needs exactly the keys leg, arm, head")
            for k, v in table.items():
                if not (v >= 0.0):
                    raise ParameterError(f"{attr}[{k}]", v, "must be a finite number >= 0")
        if not (self.rotor_inertia >= 0.0):
            raise ParameterError("rotor_inertia", self.rotor_inertia, "must be >= 0 kg m^2")

    def __hash__(self) -> int:
        return hash(
            (
                tuple(sorted(self.kp.items())),
                tuple(sorted(self.damping.items())),
                self.rotor_inertia,
            )
        )

    def joint_kp(self, joint: str) -> float:
        """Position gain of one joint [N m/rad]."""
        return float(self.kp[_group(joint)])

    def joint_damping(self, joint: str) -> float:
        """Viscous damping of one joint [N m s/rad]."""
        return float(self.damping[_group(joint)])

    def joint_armature(self, joint: str) -> float:
        """Reflected rotor inertia of one joint [kg m^2]."""
        return self.rotor_inertia * c.JOINTS[joint].gear_ratio ** 2
