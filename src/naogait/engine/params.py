"""The walk engine's parameters (:class:`EngineParams`), with their ranges, from TOML or code.

Lengths in m, times in s, angles in rad, speeds in m/s and rad/s. Every number is checked
before a walk starts; unknown keys in a file are errors (docs/engine.md, "Parameters").
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, Final

from naogait.errors import ParameterError
from naogait.files import read_toml, strict_keys

#: Per field: (lowest, highest) allowed value, and what it is.
RANGES: Final = {
    "step_time": (0.15, 0.8, "s, one step (single support; the support exchange is instant)"),
    "side_step_time": (
        0.15,
        0.8,
        "s, one step of a sideways walk (from a sideways command of 0.04 m/s on; slower, "
        "between it and step_time: docs/engine.md, 'Sideways steps')",
    ),
    "lift": (0.005, 0.04, "m, the swing foot's lift"),
    "torso_height": (0.27, 0.325, "m, the torso origin above the floor"),
    "width": (0.09, 0.14, "m, the soles' nominal separation (centre to centre)"),
    "start_time": (0.2, 2.0, "s, the weight shift onto the first stance foot"),
    "stop_time": (0.2, 2.0, "s, the weight shift back to both feet"),
    "max_vx": (0.0, 0.4, "m/s, the fastest forward command"),
    "max_vx_back": (0.0, 0.2, "m/s, the fastest backward command"),
    "max_vy": (0.0, 0.25, "m/s, the fastest sideways command"),
    "max_turn": (0.0, 2.0, "rad/s, the fastest turn command"),
    "feedback": (0.0, 1.0, "the share of the measured CoM state taken into the pattern per tick"),
    "latency": (0.0, 0.1, "s, sensing-to-actuation delay the engine models (a 10-ms multiple)"),
    "compare_delay": (
        0.0,
        0.1,
        "s, the measured state is compared with the pattern of this long ago (0: the "
        "current pattern; a 10-ms multiple; docs/engine.md, 'Feedback')",
    ),
    "contact_load": (0.5, 30.0, "N, a swing foot carrying this much has landed"),
    "max_late": (0.0, 0.2, "s, how long a swing foot may be late before the exchange is forced"),
    "min_step_time": (0.1, 0.5, "s, the shortest a catching step may be"),
    "fall_tilt": (0.2, 1.2, "rad, a torso tilted this much has fallen: the engine crouches"),
    "gyro_pitch": (0.0, 0.2, "s, support ankle pitch [rad] per torso pitch rate [rad/s]"),
    "gyro_roll": (0.0, 0.2, "s, support ankle roll [rad] per torso roll rate [rad/s]"),
    "gyro_hip_roll": (0.0, 0.2, "s, support hip roll [rad] per torso roll rate [rad/s]"),
}

#: The gyro damping's gains (of the robot code, :class:`naogait.engine.robot.EngineRobot`).
GYRO_GAINS: Final = ("gyro_pitch", "gyro_roll", "gyro_hip_roll")


@dataclass(frozen=True)
class EngineParams:
    """The online walk engine's settings (see :data:`RANGES` for each one's unit and range)."""

    step_time: float = 0.36
    side_step_time: float = 0.32
    lift: float = 0.02
    torso_height: float = 0.31
    width: float = 0.12
    start_time: float = 0.4
    stop_time: float = 0.4
    max_vx: float = 0.3
    max_vx_back: float = 0.1
    max_vy: float = 0.15
    max_turn: float = 1.0
    feedback: float = 0.1
    latency: float = 0.02
    compare_delay: float = 0.0
    contact_load: float = 3.0
    max_late: float = 0.08
    min_step_time: float = 0.16
    fall_tilt: float = 0.6
    gyro_pitch: float = 0.02
    gyro_roll: float = 0.02
    gyro_hip_roll: float = 0.02

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            lo, hi, what = RANGES[f.name]
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ParameterError(f.name, v, f"must be a number ({what})")
            if not lo <= v <= hi:
                raise ParameterError(f.name, v, f"must be in [{lo}, {hi}] ({what})")
        for name in ("latency", "compare_delay"):
            v = getattr(self, name)
            if abs(v / 0.01 - round(v / 0.01)) > 1e-9:
                raise ParameterError(name, v, "must be a multiple of the 10-ms cycle")
        if self.min_step_time > self.step_time:
            raise ParameterError("min_step_time", self.min_step_time, "must not exceed step_time")

    def replace(self, **changes: Any) -> EngineParams:
        return dataclasses.replace(self, **changes)


def engine_params_from_dict(data: dict[str, Any], where: str = "engine settings") -> EngineParams:
    """EngineParams from a table (SI units); unknown keys are errors."""
    strict_keys(data, [f.name for f in fields(EngineParams)], where)
    return EngineParams(**data)


def load_engine_params(path: str | Path) -> EngineParams:
    """EngineParams from a TOML file (a bare table, or an ``[engine]`` table)."""
    data = read_toml(path, "engine settings")
    table = data.get("engine", data) if isinstance(data.get("engine"), dict) else data
    return engine_params_from_dict(table, str(path))


__all__ = ["GYRO_GAINS", "RANGES", "EngineParams", "engine_params_from_dict", "load_engine_params"]
