"""Gait parameters: a frozen, validated dataclass with the thesis's names, SI units inside.

Gait files (TOML) may use the thesis's units (mm, degrees; ``units = "thesis"``, the default)
or SI (``units = "si"``); times are always seconds. The meaning of every parameter is in
docs/gait.md; in short (per step k of ns: start, ns - 2 cruise steps, stop):

* timing: ``T1``, ``T2``, ``T3`` durations of the start step, of each cruise step and of the
  stop step [s]; ``Td`` double-support time at the beginning of every step [s] (0: single
  support only, the Aldebaran gait); ``T_before``/``T_after`` both-feet-down phases before
  the first and after the last step [s];
* pelvis (the thesis's point O_P): initial position ``x_pini, y_pini, z_pini`` [m] (z above
  the floor), initial Bryant angles ``lambda_pini, mu_pini, nu_pini`` [rad]; advance per
  cruise step ``dx_p`` (S_x of (6.1)) [m]; lateral sway ``dy_p`` [m], vertical oscillation
  ``dz_p`` [m] and angle oscillations ``dlambda_p, dmu_p, dnu_p`` [rad];
* free foot: ankles ``y_fini`` [m] either side of the walking line; lateral excursion ``dy_f``
  [m], lift ``dz_f`` [m], angle oscillations ``dlambda_f, dmu_f, dnu_f`` [rad];
  ``free_foot_yaw``: the foot's yaw is not imposed, only that it is flat (the thesis's
  elementary gait, (5.4)); the coupled IK may then turn it.

The oscillation amplitudes are :class:`Staged` (one value per stage: start, cruise, stop).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any, Literal

from naogait.errors import ParameterError, ProblemSizeError
from naogait.gait import units

Stage = Literal["start", "cruise", "stop"]
STAGES: tuple[Stage, ...] = ("start", "cruise", "stop")


@dataclass(frozen=True)
class Staged:
    """A parameter with one value per stage (same unit as the parameter)."""

    start: float
    cruise: float
    stop: float

    @classmethod
    def of(cls, value: float | Staged) -> Staged:
        """A Staged from a scalar (same value in every stage) or a Staged."""
        return value if isinstance(value, Staged) else cls(value, value, value)

    def values(self) -> tuple[float, float, float]:
        return (self.start, self.cruise, self.stop)

    def scaled(self, k: float) -> Staged:
        return Staged(self.start * k, self.cruise * k, self.stop * k)

    def at(self, stage: Stage) -> float:
        """The value of one stage."""
        return float(getattr(self, stage))


def _zero() -> Staged:
    return Staged(0.0, 0.0, 0.0)


#: Limits used by the validation [m] / [rad] / [s].
MAX_ANGLE = math.radians(45.0)
MIN_FOOT_HALF_SPACING = 0.045  # the soles overlap below this (inner edges 40 mm in)
MIN_SINGLE_SUPPORT = 0.05  # swing time left after the double support [s]
MAX_START_RATIO = 4.0 / 3.0  # T1/T2, T3/T2 above this make the pelvis go backwards
#: Problem-size bounds: a gait beyond them is refused before anything is allocated.
MAX_STEPS = 1000
MAX_DURATION = 900.0  # [s]
#: Lengths beyond this [m] are not a Nao's (the robot is 0.57 m tall).
MAX_LENGTH = 1.0

STAGED_FIELDS = (
    "dy_p",
    "dz_p",
    "dlambda_p",
    "dmu_p",
    "dnu_p",
    "dy_f",
    "dz_f",
    "dlambda_f",
    "dmu_f",
    "dnu_f",
)


@dataclass(frozen=True)
class GaitParams:
    """A cycloidal gait (see the module docstring and docs/gait.md). SI units: m, rad, s."""

    ns: int = 4
    T1: float = 0.5
    T2: float = 0.5
    T3: float = 0.5
    Td: float = 0.0
    T_before: float = 0.0
    T_after: float = 0.0
    first_swing: Literal["left", "right"] = "left"
    x_pini: float = 0.0
    y_pini: float = 0.0
    z_pini: float = 0.275
    lambda_pini: float = 0.0
    mu_pini: float = 0.0
    nu_pini: float = 0.0
    dx_p: float = 0.05
    dy_p: Staged = field(default_factory=_zero)
    dz_p: Staged = field(default_factory=_zero)
    dlambda_p: Staged = field(default_factory=_zero)
    dmu_p: Staged = field(default_factory=_zero)
    dnu_p: Staged = field(default_factory=_zero)
    y_fini: float = 0.05
    dy_f: Staged = field(default_factory=_zero)
    dz_f: Staged = field(default_factory=lambda: Staged(0.015, 0.015, 0.015))
    dlambda_f: Staged = field(default_factory=_zero)
    dmu_f: Staged = field(default_factory=_zero)
    dnu_f: Staged = field(default_factory=_zero)
    free_foot_yaw: bool = False

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in STAGED_FIELDS:
                staged = (
                    Staged.of(float(value))
                    if isinstance(value, int | float) and not isinstance(value, bool)
                    else value
                )
                if not isinstance(staged, Staged):
                    raise ParameterError(f.name, value, "must be a number or start/cruise/stop")
                object.__setattr__(self, f.name, staged)
                for stage, v in zip(STAGES, staged.values(), strict=True):
                    _finite(f"{f.name}.{stage}", v)
            elif f.name == "free_foot_yaw":
                if not isinstance(value, bool):
                    raise ParameterError("free_foot_yaw", value, "must be true or false")
            elif f.name == "first_swing":
                if value not in ("left", "right"):
                    raise ParameterError("first_swing", value, "must be 'left' or 'right'")
            elif f.name == "ns":
                if isinstance(value, bool) or not isinstance(value, int) or value < 2:
                    raise ParameterError("ns", value, "must be an integer number of steps >= 2")
                if value > MAX_STEPS:
                    raise ProblemSizeError(
                        "ns", value, MAX_STEPS, f"naogait walks at most {MAX_STEPS} steps"
                    )
            else:
                _finite(f.name, value)
        self._check_ranges()

    def _check_ranges(self) -> None:
        for name in ("T1", "T2", "T3"):
            if getattr(self, name) <= 0.0:
                _bad(name, getattr(self, name), "must be a duration > 0 s")
        for name in ("Td", "T_before", "T_after"):
            if getattr(self, name) < 0.0:
                _bad(name, getattr(self, name), "must be a duration >= 0 s")
        if self.duration > MAX_DURATION:
            raise ProblemSizeError(
                "duration",
                self.duration,
                MAX_DURATION,
                f"the walk lasts {self.duration:.6g} s; naogait walks at most {MAX_DURATION} s",
            )
        shortest = min(self.T1, self.T2, self.T3) if self.ns > 2 else min(self.T1, self.T3)
        if shortest - self.Td < MIN_SINGLE_SUPPORT:
            _bad(
                "Td",
                self.Td,
                f"leaves less than {MIN_SINGLE_SUPPORT} s of single support in the shortest "
                f"step ({shortest:.6g} s)",
            )
        # the speed at the support exchanges is that of the cruise steps (S / T2); a two-step
        # walk has no cruise: its exchange speed is S / ((T1 + T3) / 2) (docs/gait.md)
        t2 = self.T2 if self.ns > 2 else 0.5 * (self.T1 + self.T3)
        for name in ("T1", "T3"):
            if getattr(self, name) > MAX_START_RATIO * t2:
                what = "T2" if self.ns > 2 else "(T1 + T3)/2 (a two-step walk)"
                _bad(
                    name,
                    getattr(self, name),
                    f"must be <= 4/3 {what} = {MAX_START_RATIO * t2:.6g} s, or the pelvis "
                    "would move backwards during the start/stop stage",
                )
        if self.dx_p < 0.0:
            _bad("dx_p", self.dx_p, "must be >= 0 (the pelvis advances; plans walk backwards)")
        if self.z_pini <= 0.0:
            _bad("z_pini", self.z_pini, "must be a height above the floor > 0")
        if self.y_fini < MIN_FOOT_HALF_SPACING:
            _bad(
                "y_fini",
                self.y_fini,
                f"must be >= {units.show_both('y_fini', MIN_FOOT_HALF_SPACING)} "
                "or the soles overlap",
            )
        for f in fields(self):
            if f.name not in units.LENGTH_FIELDS:
                continue
            value = getattr(self, f.name)
            for v in value.values() if isinstance(value, Staged) else (value,):
                if abs(v) > MAX_LENGTH:
                    _bad(f.name, v, f"must be within {units.show_both(f.name, MAX_LENGTH)}")
        for name in ("dy_p", "dy_f"):
            for stage, v in zip(STAGES, getattr(self, name).values(), strict=True):
                if v < 0.0:
                    _bad(f"{name}.{stage}", v, "must be >= 0", name)
        for stage, v in zip(STAGES, self.dz_f.values(), strict=True):
            if v <= 0.0:
                _bad(f"dz_f.{stage}", v, "the foot lift must be > 0", "dz_f")
        for name in sorted(units.ANGLE_FIELDS & {f.name for f in fields(self)}):
            value = getattr(self, name)
            for v in value.values() if isinstance(value, Staged) else (value,):
                if abs(v) > MAX_ANGLE:
                    _bad(name, v, "must be within +-45 deg (+-0.785 rad)")

    # -- derived quantities ------------------------------------------------------------------
    @property
    def n_cruise(self) -> int:
        """Number of cruise steps (ns - 2)."""
        return self.ns - 2

    @property
    def duration(self) -> float:
        """Total walk time [s]."""
        return self.T_before + self.T1 + self.n_cruise * self.T2 + self.T3 + self.T_after

    @property
    def distance(self) -> float:
        """Pelvis advance over the walk [m]: (ns - 1) S_x."""
        return (self.ns - 1) * self.dx_p

    def replace(self, **changes: Any) -> GaitParams:
        """A copy with some fields changed (validated again)."""
        data = {f.name: getattr(self, f.name) for f in fields(self)} | changes
        return GaitParams(**data)


def _finite(name: str, value: Any) -> None:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ParameterError(name, value, "must be a finite number")


def _bad(name: str, value: float, reason: str, field_name: str | None = None) -> None:
    """Raise a ParameterError showing the value in SI and thesis units."""
    raise ParameterError(name, value, reason, units.show_both(field_name or name, value))


def sway_extremes(dy_p: Staged) -> Staged:
    """The lateral pelvis extremes [m] per stage from the sway parameter dy_p: in the cruise
    the pelvis moves dy_p from one extreme to the other (+-dy_p/2), in the start from rest to
    its first extreme (dy_p.start) and in the stop back to rest (dy_p.stop) (docs/gait.md)."""
    return Staged(dy_p.start, dy_p.cruise / 2.0, dy_p.stop)


def sway_from_extremes(start: float, cruise: float, stop: float) -> Staged:
    """Inverse of :func:`sway_extremes`: dy_p from the extremes [m] of each stage."""
    return Staged(start, 2.0 * cruise, stop)


def with_cruise(name: str, old: Staged, value: float) -> Staged:
    """A staged parameter with a new cruise value [SI]: start and stop keep their proportion
    to the cruise; a parameter that was zero in the cruise gets the value in every stage (the
    sway: the same extreme in every stage, i.e. value/2 at start and stop)."""
    if old.cruise != 0.0:
        k = value / old.cruise
        return Staged(old.start * k, value, old.stop * k)
    return (
        sway_from_extremes(value / 2, value / 2, value / 2) if name == "dy_p" else Staged.of(value)
    )
