"""Simulation settings (frozen, validated) and the motor model used for current estimates."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import MappingProxyType

from naogait.errors import ParameterError
from naogait.model.actuation import ServoParams

#: Estimated motor data per joint group (no torque constant is published for the Nao's
#: motors): torque constant [N m/A], gearbox efficiency [-], no-load current [A].
#: Orders of magnitude of 17-22 mm coreless DC motors; docs/simulation.md.
MOTOR_CONSTANTS = MappingProxyType(
    {
        "leg": (0.0068, 0.8, 0.05),
        "arm": (0.0043, 0.8, 0.03),
        "head": (0.0043, 0.8, 0.03),
    }
)


@dataclass(frozen=True)
class SimConfig:
    """How a joint trajectory is played back in MuJoCo.

    Attributes:
        timestep: physics step [s] (<= 2 ms).
        control_rate: rate of the joint targets [Hz] (NAOqi's motion cycle is 10 ms); the
            targets are linearly interpolated between control samples at every physics step.
        settle: time at rest on the first posture before the walk starts [s].
        record_rate: rate of the exact-contact post-processing (CoP, ZMP) [Hz].
        fall_tilt: the robot has fallen when the torso tilts more than this [rad] ...
        fall_height: ... or the torso origin drops below this fraction of its start height.
        fsr_max: upper end of the FSR range [N] (readings are clipped and flagged).
        servo: servo parameters of the model.
        feedforward: add the model's inverse-dynamics torques of the planned motion to the
            servo commands (:mod:`naogait.sim.feedforward`); False: pure PD servos.
        freeze_still_joints: weld the arm and head joints whose target never moves at that
            angle (rigid, as infinitely stiff servos would hold them; their torque and current
            are the feedforward's); a quarter less work per physics step.
        motor_constants: per group (torque constant [N m/A], efficiency, no-load current [A]).
    """

    timestep: float = 0.002
    control_rate: float = 100.0
    settle: float = 0.5
    record_rate: float = 100.0
    fall_tilt: float = math.radians(45.0)
    fall_height: float = 0.6
    fsr_max: float = 25.0
    servo: ServoParams = field(default_factory=ServoParams)
    feedforward: bool = True
    freeze_still_joints: bool = True
    motor_constants: MappingProxyType[str, tuple[float, float, float]] = field(
        default_factory=lambda: MOTOR_CONSTANTS
    )

    def __post_init__(self) -> None:
        if not (0.0 < self.timestep <= 0.002):
            raise ParameterError("timestep", self.timestep, "must be in (0, 0.002] s")
        for name in ("control_rate", "record_rate"):
            v = getattr(self, name)
            if not (v > 0.0 and math.isfinite(v)):
                raise ParameterError(name, v, "must be a rate > 0 Hz")
        if not (self.settle >= 0.0 and math.isfinite(self.settle)):
            raise ParameterError("settle", self.settle, "must be a duration >= 0 s")
        if not (0.0 < self.fall_tilt < math.pi):
            raise ParameterError("fall_tilt", self.fall_tilt, "must be in (0, pi) rad")
        if not (0.0 < self.fall_height < 1.0):
            raise ParameterError("fall_height", self.fall_height, "must be a fraction in (0, 1)")
        if not (self.fsr_max > 0.0):
            raise ParameterError("fsr_max", self.fsr_max, "must be > 0 N")
        for group, (kt, eta, i0) in self.motor_constants.items():
            if not (kt > 0 and 0 < eta <= 1 and i0 >= 0):
                raise ParameterError(
                    f"motor_constants[{group}]",
                    (kt, eta, i0),
                    "needs k_t > 0 N m/A, 0 < efficiency <= 1, I0 >= 0 A",
                )

    @property
    def substeps(self) -> int:
        """Physics steps per recorded sample."""
        return max(1, round(1.0 / (self.record_rate * self.timestep)))
