"""Footstep plans: the walk as data, a sequence of steps and the body's oscillation parameters.

A :class:`FootstepPlan` holds, per step, the swing foot, its landing pose in the floor plane
(x, y [m], yaw [rad] of the sole frame, floor coordinates: for a flat floor the world), the
step's duration and double-support time [s] and the foot lift [m]; and, from a
:class:`~naogait.gait.params.GaitParams` (``body``), the pelvis height, sway and oscillations,
the free foot's lateral excursion and rotations, the initial stance width (``y_fini``) and the
phases before and after the walk. The body's ``ns``, ``T1``-``T3``, ``Td``, ``dx_p``,
``dz_f`` and ``first_swing`` are not used by a plan: its steps say all of that.

A gait (:class:`GaitParams`) is the straight plan :func:`plan_from_params`; planners
(:mod:`naogait.gait.planners`) make plans to a target pose or from a velocity command.
Stages: the first step is the start, the last the stop, the others cruise (staged body
parameters take their value per stage).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Final

import numpy as np

from naogait.errors import ParameterError, ProblemSizeError
from naogait.gait.floor import Floor
from naogait.gait.params import MAX_DURATION, MAX_STEPS, MIN_SINGLE_SUPPORT, GaitParams, Stage
from naogait.model.constants import Side

SIDES: Final[tuple[Side, Side]] = ("left", "right")


@dataclass(frozen=True)
class Footstep:
    """One step: the ``side`` that swings lands its sole frame at (``x``, ``y``) [m] with
    heading ``yaw`` [rad] (floor coordinates), after ``duration`` [s] of which the first
    ``double_support`` [s] keep both feet down; the foot rises ``lift`` [m] at mid-swing."""

    side: Side
    x: float
    y: float
    yaw: float
    duration: float
    double_support: float
    lift: float

    def __post_init__(self) -> None:
        if self.side not in SIDES:
            raise ParameterError("side", self.side, "must be 'left' or 'right'")
        for name in ("x", "y", "yaw", "duration", "double_support", "lift"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ParameterError(name, v, "must be a finite number")
        if self.duration <= 0.0:
            raise ParameterError("duration", self.duration, "must be > 0 s")
        if self.double_support < 0.0:
            raise ParameterError("double_support", self.double_support, "must be >= 0 s")
        if self.duration - self.double_support < MIN_SINGLE_SUPPORT:
            raise ParameterError(
                "double_support",
                self.double_support,
                f"leaves less than {MIN_SINGLE_SUPPORT} s of swing in a {self.duration:.6g} s step",
            )
        if self.lift <= 0.0:
            raise ParameterError("lift", self.lift, "the foot lift must be > 0 m")

    @property
    def pose(self) -> tuple[float, float, float]:
        """(x, y, yaw) [m, m, rad]."""
        return (self.x, self.y, self.yaw)


@dataclass(frozen=True)
class FootstepPlan:
    """A walk: ``steps`` (at least two), the ``body`` parameters, the ``floor``, and the
    initial stance ``start`` (left and right sole poses (x, y, yaw) [m, m, rad]; default
    side by side at +-``body.y_fini`` around the origin)."""

    steps: tuple[Footstep, ...]
    body: GaitParams = field(default_factory=GaitParams)
    floor: Floor = field(default_factory=Floor)
    start: tuple[tuple[float, float, float], tuple[float, float, float]] | None = None

    def __post_init__(self) -> None:
        steps = tuple(self.steps)
        object.__setattr__(self, "steps", steps)
        if len(steps) < 2:
            raise ParameterError("steps", len(steps), "a walk needs at least 2 steps")
        if len(steps) > MAX_STEPS:
            raise ProblemSizeError(
                "steps", len(steps), MAX_STEPS, f"naogait walks at most {MAX_STEPS} steps"
            )
        if self.duration > MAX_DURATION:
            raise ProblemSizeError(
                "duration", self.duration, MAX_DURATION, f"a walk lasts at most {MAX_DURATION} s"
            )
        if self.start is None:
            w = self.body.y_fini
            object.__setattr__(self, "start", ((0.0, w, 0.0), (0.0, -w, 0.0)))

    @property
    def ns(self) -> int:
        """Number of steps."""
        return len(self.steps)

    @property
    def duration(self) -> float:
        """Total walk time [s], the phases before and after the steps included."""
        return self.body.T_before + sum(s.duration for s in self.steps) + self.body.T_after

    def stage(self, k: int) -> Stage:
        """Stage of step k (0-based)."""
        return "start" if k == 0 else "stop" if k == self.ns - 1 else "cruise"

    def initial(self, side: Side) -> tuple[float, float, float]:
        """Initial sole pose of one foot (x, y, yaw)."""
        assert self.start is not None
        return self.start[0] if side == "left" else self.start[1]

    def stances(self) -> np.ndarray:
        """Sole poses (x, y, yaw) of both feet after each step, (ns + 1, 2, 3) (index 0 the
        initial stance; foot axis 0 left, 1 right)."""
        out = np.empty((self.ns + 1, 2, 3))
        out[0, 0], out[0, 1] = self.initial("left"), self.initial("right")
        for k, s in enumerate(self.steps):
            out[k + 1] = out[k]
            out[k + 1, SIDES.index(s.side)] = s.pose
        return out

    def replace_steps(self, steps: tuple[Footstep, ...]) -> FootstepPlan:
        return FootstepPlan(steps, self.body, self.floor, self.start)


def plan_from_params(p: GaitParams, floor: Floor | None = None) -> FootstepPlan:
    """The straight plan of a cycloidal gait: step k (1-based) lands its foot at k dx_p ahead
    of the start, the last step beside the other foot, feet alternating from ``first_swing``,
    durations T1 / T2 / T3, double support Td, lift dz_f per stage (docs/gait.md)."""
    other = {"left": "right", "right": "left"}
    steps = []
    for k in range(p.ns):
        side: Side = p.first_swing if k % 2 == 0 else other[p.first_swing]  # type: ignore[assignment]
        stage: Stage = "start" if k == 0 else "stop" if k == p.ns - 1 else "cruise"
        duration = p.T1 if stage == "start" else p.T3 if stage == "stop" else p.T2
        y = p.y_fini if side == "left" else -p.y_fini
        x = p.dx_p * float(min(k + 1, p.ns - 1))
        steps.append(Footstep(side, x, y, 0.0, duration, p.Td, p.dz_f.at(stage)))
    return FootstepPlan(tuple(steps), p, floor or Floor())
