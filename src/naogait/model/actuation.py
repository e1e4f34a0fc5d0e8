"""Servo model of the Nao V5 joints for simulation: stiffness, damping, armature.

Each motor is a PD position servo on the tracking error, capped at the joint's maximum torque:
``tau = kp (q* - q) + kd (dq* - dq) [+ feedforward]``, and each joint has passive viscous
damping (motor back-EMF and gearbox friction) besides. No official servo gains are published.
The values below are naogait's documented choices (docs/simulation.md, "Servos"), overridable
through :class:`ServoParams`:

* position gain ``kp`` [N m/rad] per joint group: a geared position servo at full stiffness
  (NAOqi stiffness 1.0) reaches its torque limit within about a degree of error:
  250 for the legs (3.0-3.3 N m at 0.7 deg), 100 for the arms, 60 for the head; the force is
  capped at each joint's maximum torque (:data:`naogait.model.constants.MAX_TORQUE`). Stiffer
  legs (400) vibrate on the floor with the 2 ms step; softer ones (60) cannot keep the
  chapter-7 gaits up (docs/simulation.md);
* derivative gain ``kd`` [N m s/rad] on the error velocity (the servo's D term);
* passive joint damping [N m s/rad]: the slope of each motor's speed-torque line seen at the
  joint, max torque / max velocity (a voltage-driven DC motor loses torque linearly with
  speed; this is its back-EMF), scaled by ``back_emf``;
* armature = rotor inertia x gear ratio^2 [kg m^2], with an estimated rotor inertia of the
  Nao's small coreless DC motors (:data:`ROTOR_INERTIA`).
"""

from __future__ import annotations

import math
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
        kd: derivative gain on the error velocity per group [N m s/rad].
        back_emf: passive joint damping as a fraction of the motor's speed-torque slope
            (1: ``max_torque / max_velocity`` of each joint, 0.47-0.80 N m s/rad at the legs;
            0: none) [-].
        rotor_inertia: motor rotor inertia [kg m^2]; armature = rotor_inertia * ratio^2.
    """

    kp: MappingProxyType[str, float] = field(
        default_factory=lambda: MappingProxyType({"leg": 250.0, "arm": 100.0, "head": 60.0})
    )
    kd: MappingProxyType[str, float] = field(
        default_factory=lambda: MappingProxyType({"leg": 2.0, "arm": 0.6, "head": 0.3})
    )
    back_emf: float = 1.0
    rotor_inertia: float = ROTOR_INERTIA

    def __post_init__(self) -> None:
        for attr in ("kp", "kd"):
            table = getattr(self, attr)
            if set(table) != {"leg", "arm", "head"}:
                raise ParameterError(attr, dict(table), "needs exactly the keys leg, arm, head")
            for k, v in table.items():
                if not (math.isfinite(v) and v >= 0.0):
                    raise ParameterError(f"{attr}[{k}]", v, "must be a finite number >= 0")
        if not (math.isfinite(self.back_emf) and self.back_emf >= 0.0):
            raise ParameterError("back_emf", self.back_emf, "must be a finite fraction >= 0")
        if not (math.isfinite(self.rotor_inertia) and self.rotor_inertia >= 0.0):
            raise ParameterError("rotor_inertia", self.rotor_inertia, "must be >= 0 kg m^2")

    def __hash__(self) -> int:
        return hash(
            (
                tuple(sorted(self.kp.items())),
                tuple(sorted(self.kd.items())),
                self.back_emf,
                self.rotor_inertia,
            )
        )

    def joint_kp(self, joint: str) -> float:
        """Position gain of one joint [N m/rad]."""
        return float(self.kp[_group(joint)])

    def joint_kd(self, joint: str) -> float:
        """Derivative gain of one joint's servo [N m s/rad]."""
        return float(self.kd[_group(joint)])

    def joint_damping(self, joint: str) -> float:
        """Passive viscous damping of one joint [N m s/rad]: ``back_emf`` times the slope of
        the motor's speed-torque line through the joint, max torque / max velocity."""
        j = c.JOINTS[joint]
        return self.back_emf * j.max_torque / float(c.MAX_VELOCITY[c.JOINT_INDEX[joint]])

    def joint_armature(self, joint: str) -> float:
        """Reflected rotor inertia of one joint [kg m^2]."""
        return self.rotor_inertia * c.JOINTS[joint].gear_ratio ** 2
