"""The numbers that guard a real Nao: what an export accepts, and what its scripts check on
the robot before and while it moves (docs/export.md, "What is checked", lists each with its
source).

Two kinds:

* **export checks** (run by ``naogait export`` before anything is written): how far the
  simulated walk may end from its plan (:data:`PATH_TOLERANCE_M`, ...), and the range every
  controller number must lie in before it reaches the robot (:data:`ROBOT_RANGES`; a number
  outside is refused even with ``--force``: an abort that cannot trigger is no abort);
* **robot-side checks** (:class:`GuardLimits`): written into ``walk.json`` under ``"guard"``
  and read there by the robot module ``naogait_guard.py`` (:mod:`naogait.export.guard`), so
  that the code on the robot holds no threshold of its own and the manifest's hash of
  ``walk.json`` covers them.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Final

from naogait.control.config import ControllerConfig
from naogait.errors import ParameterError

_D = math.pi / 180.0

#: The simulated walk's final torso pose may be this far from the plan's [m], plus
#: :data:`PATH_TOLERANCE_FRACTION` of the planned distance: pure-PD playback of the thesis's
#: double-support gaits ends 12 cm off a 1-m plan (measured), a walk driven off its path by a
#: bad controller 35 cm.
PATH_TOLERANCE_M: Final = 0.10
PATH_TOLERANCE_FRACTION: Final = 0.10
#: ... and its heading this far from the plan's [rad] (pure PD: up to 11 deg, measured).
HEADING_TOLERANCE: Final = 20.0 * _D

#: The export's fall test is never looser than the simulation's defaults: a ``--sim-config``
#: with a larger tilt or a lower height fraction is judged by these [rad], [-].
FALL_TILT_MAX: Final = 45.0 * _D
FALL_HEIGHT_MIN: Final = 0.6

#: Controller numbers that reach the robot: field -> (low, high), SI. Tighter than what the
#: simulation accepts (:class:`~naogait.control.config.ControllerConfig`): gains up to five
#: times the tuned ones (docs/control.md), correction limits a little above the defaults, and
#: safety thresholds that keep the aborts alive (a tilt abort beyond 45 deg comes after the
#: robot is down; a zero load threshold never fires).
ROBOT_RANGES: Final[dict[str, tuple[float, float]]] = {
    "gyro_ankle_pitch": (0.0, 0.1),
    "gyro_ankle_roll": (0.0, 0.1),
    "gyro_hip_roll": (0.0, 0.1),
    "gyro_filter": (0.0, 0.2),
    "cop_pitch": (0.0, 5.0),
    "cop_roll": (0.0, 5.0),
    "cop_leak": (0.0, 20.0),
    "sag_fraction": (0.0, 1.5),
    "contact_load": (2.0, 40.0),
    "max_shift": (0.0, 0.1),
    "max_ankle": (0.0, 10.0 * _D),
    "max_hip": (0.0, 8.0 * _D),
    "safety_tilt": (10.0 * _D, 45.0 * _D),
    "safety_min_load": (5.0, 40.0),
}


def check_robot_ranges(ctl: ControllerConfig) -> None:
    """Refuse (:class:`ParameterError`, never forceable) a controller number outside its
    robot range (:data:`ROBOT_RANGES`)."""
    for name, (lo, hi) in ROBOT_RANGES.items():
        v = float(getattr(ctl, name))
        if not lo <= v <= hi:
            scale, unit = (1.0 / _D, "deg") if name in _ANGLES else (1.0, _UNITS.get(name, ""))
            raise ParameterError(
                f"controller {name}",
                v,
                f"must be in [{lo * scale:.4g}, {hi * scale:.4g}] {unit} to run on the robot "
                "(docs/export.md; not exported even with --force)",
                f"{v * scale:.6g} {unit}".strip(),
            )


#: Engine numbers that reach the robot (``export --engine``): field -> (low, high), SI; the
#: others are the engine's own ranges (:data:`naogait.engine.params.RANGES`). The gyro gains
#: as the controller's; the engine's fall test no later than the guard's 45-deg ceiling; the
#: speeds no faster than what was measured in simulation (docs/engine.md).
ENGINE_ROBOT_RANGES: Final[dict[str, tuple[float, float]]] = {
    "gyro_pitch": (0.0, 0.1),
    "gyro_roll": (0.0, 0.1),
    "gyro_hip_roll": (0.0, 0.1),
    "fall_tilt": (10.0 * _D, 45.0 * _D),
    "max_vx": (0.0, 0.3),
    "max_vy": (0.0, 0.15),
    "max_turn": (0.0, 1.0),
}
#: A motor of an engine walk may sit at its torque limit in simulation for at most this long
#: in a row [s] (40 % of the default 0.36-s step: a servo saturated longer cannot hold its
#: leg through a support phase); the engine's unperturbed 8-s walks measure 0.08-0.09 s at
#: 0.1-0.3 m/s (with 0.28-s steps 0.12 s at 0.1 m/s, 0.21 s at 0.2 m/s).
SATURATION_MAX: Final = 0.15


def check_engine_ranges(params: object) -> None:
    """Refuse (:class:`ParameterError`, never forceable) an engine number outside its robot
    range (:data:`ENGINE_ROBOT_RANGES`)."""
    for name, (lo, hi) in ENGINE_ROBOT_RANGES.items():
        v = float(getattr(params, name))
        if not lo <= v <= hi:
            raise ParameterError(
                f"engine {name}",
                v,
                f"must be in [{lo:.4g}, {hi:.4g}] (SI) to run on the robot "
                "(docs/export.md; not exported even with --force)",
            )


_ANGLES: Final = frozenset({"max_ankle", "max_hip", "safety_tilt"})
_UNITS: Final = {
    "gyro_ankle_pitch": "rad per rad/s",
    "gyro_ankle_roll": "rad per rad/s",
    "gyro_hip_roll": "rad per rad/s",
    "gyro_filter": "s",
    "cop_pitch": "rad per m s",
    "cop_roll": "rad per m s",
    "cop_leak": "1/s",
    "contact_load": "N",
    "max_shift": "s",
    "safety_min_load": "N",
}


@dataclass(frozen=True)
class GuardLimits:
    """What the robot scripts check (SI; docs/export.md gives each source).

    Attributes:
        battery_min: least battery charge to start, as a fraction of full [0-1].
        temperature_max: hottest leg joint to start [deg C] ...
        temperature_status_max: ... and the highest NAOqi temperature status (0 normal, 1 hot:
            NAOqi starts reducing the joint's stiffness; 2 very hot; 3 critical).
        min_standing_load: the FSRs must carry at least this to start [N].
        tilt: the walk aborts to a crouch when the torso tilts more [rad] ...
        min_load: ... or when the FSRs carry less than this [N] (lifted, or falling) for
            ``min_load_time`` [s] in a row.
        slope_tolerance: the inertial angles when standing may differ from those the walk's
            floor implies by this much [rad].
        late_tick: a loop tick that starts this much after it was due is late [s] ...
        max_late_ticks: ... and this many late ticks in a row abort the walk.
    """

    battery_min: float = 0.30
    temperature_max: float = 70.0
    temperature_status_max: int = 0
    min_standing_load: float = 15.0
    tilt: float = 30.0 * _D
    min_load: float = 15.0
    min_load_time: float = 0.1
    slope_tolerance: float = 3.0 * _D
    late_tick: float = 0.005
    max_late_ticks: int = 5

    def __post_init__(self) -> None:
        checks = {
            "battery_min": (0.1, 1.0),
            "temperature_max": (30.0, 80.0),
            "temperature_status_max": (0, 1),
            "min_standing_load": (5.0, 40.0),
            "tilt": ROBOT_RANGES["safety_tilt"],
            "min_load": ROBOT_RANGES["safety_min_load"],
            "min_load_time": (0.02, 0.5),
            "slope_tolerance": (0.5 * _D, 10.0 * _D),
            "late_tick": (0.001, 0.02),
            "max_late_ticks": (1, 50),
        }
        for name, (lo, hi) in checks.items():
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ParameterError(name, v, "must be a finite number")
            if not lo <= v <= hi:
                raise ParameterError(name, v, f"must be in [{lo:g}, {hi:g}] (docs/export.md)")

    def as_dict(self) -> dict[str, float]:
        return {k: float(v) for k, v in asdict(self).items()}


def guard_limits(ctl: ControllerConfig | None = None) -> GuardLimits:
    """The robot-side limits; with a controller, its safety thresholds (checked against
    :data:`ROBOT_RANGES` first)."""
    if ctl is None:
        return GuardLimits()
    check_robot_ranges(ctl)
    return GuardLimits(tilt=ctl.safety_tilt, min_load=ctl.safety_min_load)


__all__ = [
    "ENGINE_ROBOT_RANGES",
    "FALL_HEIGHT_MIN",
    "FALL_TILT_MAX",
    "HEADING_TOLERANCE",
    "PATH_TOLERANCE_FRACTION",
    "PATH_TOLERANCE_M",
    "ROBOT_RANGES",
    "SATURATION_MAX",
    "GuardLimits",
    "check_engine_ranges",
    "check_robot_ranges",
    "guard_limits",
]
