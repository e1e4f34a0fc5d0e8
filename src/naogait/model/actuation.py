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

The motors' electrical side, for current estimates (:class:`MotorParams`,
:func:`motor_current`): per joint group a torque constant, a gearbox efficiency and a no-load
current (docs/simulation.md, "Energy and currents").
"""

from __future__ import annotations

import copyreg
import math
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Final, Literal

import numpy as np

from naogait.errors import ParameterError
from naogait.model import constants as c
from naogait.model.profile import JointServo


def _mappingproxy(d: dict[Any, Any]) -> MappingProxyType[Any, Any]:
    return MappingProxyType(d)


def _reduce_mappingproxy(m: MappingProxyType[Any, Any]) -> tuple[Any, tuple[dict[Any, Any]]]:
    return _mappingproxy, (dict(m),)


# The servo model holds read-only tables (MappingProxyType), which pickle cannot send to a
# worker process by default (the optimiser's, the engine's WorldPool): send them as the dict
# they wrap.
copyreg.pickle(MappingProxyType, _reduce_mappingproxy)

#: Estimated rotor inertia of the Nao's DC motors [kg m^2] (order of a 17-22 mm coreless motor).
ROTOR_INERTIA: Final = 2.5e-8


Group = Literal["leg", "arm", "head"]
GROUPS: Final[tuple[Group, ...]] = ("leg", "arm", "head")


def joint_group(name: str) -> Group:
    """The servo group of a NAOqi joint: "leg", "arm" or "head"."""
    if "Head" in name:
        return "head"
    if any(k in name for k in ("Shoulder", "Elbow", "Wrist")):
        return "arm"
    return "leg"


def _group_table(name: str, table: MappingProxyType[str, float], lo: float = 0.0) -> None:
    if set(table) != set(GROUPS):
        raise ParameterError(name, dict(table), "needs exactly the keys leg, arm, head")
    for k, v in table.items():
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise ParameterError(f"{name}.{k}", v, "must be a finite number")
        if v < lo:
            raise ParameterError(f"{name}.{k}", v, f"must be >= {lo}")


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
        joints: per-joint numbers that replace the group's and the model's (a robot profile,
            :class:`naogait.model.profile.JointServo` by NAOqi joint name: kp, passive
            damping, armature, Coulomb friction, torque limit); the servo's ``kd`` stays the
            group's.
    """

    kp: MappingProxyType[str, float] = field(
        default_factory=lambda: MappingProxyType({"leg": 250.0, "arm": 100.0, "head": 60.0})
    )
    kd: MappingProxyType[str, float] = field(
        default_factory=lambda: MappingProxyType({"leg": 2.0, "arm": 0.6, "head": 0.3})
    )
    back_emf: float = 1.0
    rotor_inertia: float = ROTOR_INERTIA
    joints: MappingProxyType[str, JointServo] = field(default_factory=lambda: MappingProxyType({}))

    def __post_init__(self) -> None:
        object.__setattr__(self, "joints", MappingProxyType(dict(self.joints)))
        for name, servo in self.joints.items():
            if name not in c.JOINT_INDEX or not isinstance(servo, JointServo):
                raise ParameterError(f"joints.{name}", servo, "must be a JointServo of a joint")
        for attr in ("kp", "kd"):
            table = getattr(self, attr)
            if not isinstance(table, MappingProxyType):
                object.__setattr__(self, attr, MappingProxyType(dict(table)))
            _group_table(attr, getattr(self, attr))
        for name in ("back_emf", "rotor_inertia"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ParameterError(name, v, "must be a finite number")
            if v < 0.0:
                raise ParameterError(name, v, "must be >= 0")

    def __hash__(self) -> int:
        return hash(
            (
                tuple(sorted(self.kp.items())),
                tuple(sorted(self.kd.items())),
                self.back_emf,
                self.rotor_inertia,
                tuple(sorted(self.joints.items())),
            )
        )

    def joint_kp(self, joint: str) -> float:
        """Position gain of one joint [N m/rad]."""
        if joint in self.joints:
            return self.joints[joint].kp
        return float(self.kp[joint_group(joint)])

    def joint_kd(self, joint: str) -> float:
        """Derivative gain of one joint's servo [N m s/rad]."""
        return float(self.kd[joint_group(joint)])

    def joint_damping(self, joint: str) -> float:
        """Passive viscous damping of one joint [N m s/rad]: ``back_emf`` times the slope of
        the motor's speed-torque line through the joint, max torque / max velocity."""
        if joint in self.joints:
            return self.joints[joint].damping
        j = c.JOINTS[joint]
        return self.back_emf * j.max_torque / float(c.MAX_VELOCITY[c.JOINT_INDEX[joint]])

    def joint_armature(self, joint: str) -> float:
        """Reflected rotor inertia of one joint [kg m^2]."""
        if joint in self.joints:
            return self.joints[joint].armature
        return self.rotor_inertia * c.JOINTS[joint].gear_ratio ** 2

    def joint_frictionloss(self, joint: str) -> float:
        """Coulomb friction of one joint [N m] (0 in the nominal model)."""
        return self.joints[joint].frictionloss if joint in self.joints else 0.0

    def joint_torque_limit(self, joint: str) -> float:
        """The servo's torque limit of one joint [N m] (nominal: the motor's maximum)."""
        if joint in self.joints:
            return self.joints[joint].torque_limit
        return c.JOINTS[joint].max_torque


def _mp(d: dict[str, float]) -> MappingProxyType[str, float]:
    return MappingProxyType(d)


@dataclass(frozen=True)
class MotorParams:
    """Electrical model of the Nao's DC motors, by joint group ("leg", "arm", "head"), for
    current estimates. No torque constant is published for the Nao's motors: the defaults are
    orders of magnitude of 17-22 mm coreless DC motors (docs/simulation.md).

    Attributes:
        torque_constant: k_t [N m/A] (motor side).
        efficiency: gearbox efficiency eta in (0, 1] [-].
        no_load_current: current of the unloaded motor [A].
    """

    torque_constant: MappingProxyType[str, float] = field(
        default_factory=lambda: _mp({"leg": 0.0068, "arm": 0.0043, "head": 0.0043})
    )
    efficiency: MappingProxyType[str, float] = field(
        default_factory=lambda: _mp({"leg": 0.8, "arm": 0.8, "head": 0.8})
    )
    no_load_current: MappingProxyType[str, float] = field(
        default_factory=lambda: _mp({"leg": 0.05, "arm": 0.03, "head": 0.03})
    )

    def __post_init__(self) -> None:
        for attr in ("torque_constant", "efficiency", "no_load_current"):
            table = getattr(self, attr)
            if not isinstance(table, MappingProxyType):
                object.__setattr__(self, attr, MappingProxyType(dict(table)))
            _group_table(attr, getattr(self, attr))
        for k, v in self.torque_constant.items():
            if v <= 0.0:
                raise ParameterError(f"torque_constant.{k}", v, "must be > 0 N m/A")
        for k, v in self.efficiency.items():
            if not 0.0 < v <= 1.0:
                raise ParameterError(f"efficiency.{k}", v, "must be in (0, 1]")

    def __hash__(self) -> int:
        return hash(
            tuple(
                tuple(sorted(getattr(self, a).items()))
                for a in ("torque_constant", "efficiency", "no_load_current")
            )
        )

    def per_motor(self, names: tuple[str, ...] = c.MOTOR_NAMES) -> np.ndarray:
        """(k_t, eta, I0, gear ratio) per motor, shape (len(names), 4)."""
        return np.array(
            [
                (
                    self.torque_constant[joint_group(n)],
                    self.efficiency[joint_group(n)],
                    self.no_load_current[joint_group(n)],
                    c.JOINTS[n].gear_ratio,
                )
                for n in names
            ]
        )


#: Joint speed [rad/s] over which the gearbox goes from back-driven to driving in the current
#: model (a regularised friction: at rest the static friction may act either way).
GEAR_SPEED_SCALE: Final = 0.1


def motor_current(
    tau: np.ndarray, omega: np.ndarray, motors: MotorParams, names: tuple[str, ...] = c.MOTOR_NAMES
) -> np.ndarray:
    """Estimated motor current [A] from joint torque tau [N m] and joint speed omega [rad/s],
    (..., len(names)).

    The gearbox's losses are supplied by the motor when it drives the joint and taken from the
    load when the joint back-drives it: the motor torque is ``tau / N * eta**-s`` with
    ``s = tanh(sign(tau) omega / GEAR_SPEED_SCALE)`` (``tau / (N eta)`` driving, ``tau eta / N``
    back-driven, ``tau / N`` at rest, smoothly in between); the current is
    ``|tau_motor| / k_t + I0``."""
    k = motors.per_motor(names)
    kt, eta, i0, ratio = k[:, 0], k[:, 1], k[:, 2], k[:, 3]
    s = np.tanh(omega * np.sign(tau) / GEAR_SPEED_SCALE)
    return np.abs(tau) * np.exp(-s * np.log(eta)) / (ratio * kt) + i0
