"""Walk somewhere: plan (to a target pose or from a velocity command), generate, solve the
joints, simulate, and compare where the torso ends with where it was sent.

Poses are (x, y [m], yaw [rad]) of the torso relative to its start pose, in floor
coordinates (:class:`~naogait.gait.floor.Floor`); the start pose is the centre of the feet,
heading along x.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from naogait.errors import ParameterError
from naogait.gait.floor import Floor
from naogait.gait.plan import FootstepPlan
from naogait.gait.plan_check import DEFAULT_LIMITS, StepGeometry, StepLimits, check_plan
from naogait.gait.planners import plan_to, plan_velocity, se2_exp
from naogait.pipeline import GaitLike, GaitRun, resolve, run_many
from naogait.sim.config import SimConfig
from naogait.sim.result import torso_path
from naogait.spatial import matrix_to_quat

Pose2 = tuple[float, float, float]
#: The gait whose body and timing a walk uses unless told: the double-support gait of the
#: thesis, the one that walks straight on pure-PD servos and the measured sole (the
#: single-support aldebaran gait turns off its path there: docs/gait.md, "Measured walks").
DEFAULT_BODY = "double-support"


@dataclass(frozen=True)
class Walk:
    """A planned and simulated walk: the commanded ``target``, the plan's own final torso
    pose ``planned_final`` and the simulated one ``sim_final`` (each (x, y, yaw) [m, m,
    rad]), the plan's step ``geometry`` and the ``run``."""

    target: np.ndarray
    planned_final: np.ndarray
    sim_final: np.ndarray
    geometry: StepGeometry
    run: GaitRun

    @property
    def plan(self) -> FootstepPlan:
        return self.run.prepared.spec.plan

    @property
    def error(self) -> tuple[float, float]:
        """Distance [m] and absolute heading difference [rad] of the simulated final pose
        from the target."""
        d = self.sim_final - self.target
        return float(math.hypot(d[0], d[1])), abs(math.remainder(float(d[2]), 2 * math.pi))


def make_plan(
    base: GaitLike = DEFAULT_BODY,
    to: Pose2 | None = None,
    velocity: Pose2 | None = None,
    duration: float | None = None,
    floor: Floor | None = None,
    limits: StepLimits = DEFAULT_LIMITS,
) -> tuple[FootstepPlan, np.ndarray]:
    """A plan to the target pose ``to`` or from ``velocity`` (vx, vy [m/s], omega [rad/s])
    for ``duration`` [s], on ``floor``, with the body and timing of the gait ``base``; and
    the target pose (for a velocity command, the constant twist integrated over the plan's
    cruise-step periods)."""
    body = resolve(base).params
    if (to is None) == (velocity is None):
        raise ParameterError("walk", "to/velocity", "give either a target pose or a velocity")
    if to is not None:
        return plan_to(body, to, floor, limits), np.asarray(to, dtype=float)
    if duration is None:
        raise ParameterError("duration", None, "a velocity command needs a duration [s]")
    plan = plan_velocity(body, velocity, duration, floor, limits)  # type: ignore[arg-type]
    return plan, se2_exp(np.asarray(velocity, dtype=float) * (plan.ns - 1) * body.T2)


def planned_final(run: GaitRun) -> np.ndarray:
    """The plan's torso pose at its end relative to its start (x, y, yaw) [m, m, rad]."""
    traj = run.traj
    T = traj.T_world_torso
    state0 = np.r_[0.0, T[0, :3, 3], matrix_to_quat(T[0, :3, :3])]
    Rf = traj.floor.R_world_floor
    return torso_path(T[:, :3, 3], T[:, :3, :3], state0, Rf, len(T) - 1)[1]


@dataclass(frozen=True)
class WalkCommand:
    """Where to walk: a target pose ``to`` (x, y [m], yaw [rad]) or a ``velocity`` (vx, vy
    [m/s], omega [rad/s]) for ``duration`` [s]; on a floor of ``slope`` [rad] rising toward
    ``direction`` [rad]."""

    to: Pose2 | None = None
    velocity: Pose2 | None = None
    duration: float | None = None
    slope: float = 0.0
    direction: float = 0.0

    def __post_init__(self) -> None:
        for name in ("to", "velocity"):
            v = getattr(self, name)
            if v is None:
                continue
            ok = isinstance(v, tuple | list | np.ndarray) and len(v) == 3
            if not ok or not all(
                isinstance(x, int | float | np.floating) and not isinstance(x, bool) for x in v
            ):
                raise ParameterError(name, v, "must be three numbers (x, y [m], yaw [rad])")
        if self.duration is not None and (
            isinstance(self.duration, bool) or not isinstance(self.duration, int | float)
        ):
            raise ParameterError("duration", self.duration, "must be a number of seconds")

    def plan(
        self, base: GaitLike = DEFAULT_BODY, limits: StepLimits = DEFAULT_LIMITS
    ) -> tuple[FootstepPlan, np.ndarray]:
        floor = Floor(self.slope, self.direction)
        return make_plan(base, self.to, self.velocity, self.duration, floor, limits)


_D = math.radians
#: The walks of issue 14, measured in docs/gait.md ("Measured walks") and tested.
SUITE: dict[str, WalkCommand] = {
    "forward 1 m": WalkCommand(to=(1.0, 0.0, 0.0)),
    "backward 0.5 m": WalkCommand(to=(-0.5, 0.0, 0.0)),
    "left 0.3 m": WalkCommand(to=(0.0, 0.3, 0.0)),
    "right 0.3 m": WalkCommand(to=(0.0, -0.3, 0.0)),
    "turn +180 deg": WalkCommand(to=(0.0, 0.0, _D(180.0))),
    "turn -180 deg": WalkCommand(to=(0.0, 0.0, _D(-180.0))),
    "arc (1, 0.5) 90 deg": WalkCommand(to=(1.0, 0.5, _D(90.0))),
    "diagonal (0.6, -0.4) -45 deg": WalkCommand(to=(0.6, -0.4, _D(-45.0))),
    "5 deg slope, uphill 0.5 m": WalkCommand(to=(0.5, 0.0, 0.0), slope=_D(5.0)),
    "5 deg slope, downhill 0.5 m": WalkCommand(
        to=(0.5, 0.0, 0.0), slope=_D(5.0), direction=_D(180.0)
    ),
    "5 deg slope, across 0.5 m": WalkCommand(to=(0.5, 0.0, 0.0), slope=_D(5.0), direction=_D(90.0)),
}


def walks(
    commands: Sequence[WalkCommand],
    base: GaitLike = DEFAULT_BODY,
    cfg: SimConfig | None = None,
    limits: StepLimits = DEFAULT_LIMITS,
    threads: int = 2,
) -> list[Walk]:
    """Plan every command, then generate, solve and simulate them (``threads`` in parallel)."""
    spec = resolve(base)
    planned = [c.plan(base, limits) for c in commands]
    geometries = [check_plan(p, limits) for p, _ in planned]
    specs = [
        dataclasses.replace(
            resolve(p, f"{spec.name} walk"), generator=spec.generator, lipm=spec.lipm
        )
        for p, _ in planned
    ]  # the base gait's generator walks the plan (cycloidal or LIPM)
    runs = run_many(specs, cfg, threads)
    return [
        Walk(target, planned_final(g), g.sim.final_pose.copy(), geo, g)
        for (_, target), geo, g in zip(planned, geometries, runs, strict=True)
    ]


def walk(
    base: GaitLike = DEFAULT_BODY,
    to: Pose2 | None = None,
    velocity: Pose2 | None = None,
    duration: float | None = None,
    floor: Floor | None = None,
    cfg: SimConfig | None = None,
    limits: StepLimits = DEFAULT_LIMITS,
) -> Walk:
    """Plan (see :func:`make_plan`), generate, solve and simulate one walk."""
    f = floor or Floor()
    command = WalkCommand(to, velocity, duration, f.slope, f.direction)
    return walks([command], base, cfg, limits, threads=1)[0]


def _pose(p: np.ndarray) -> dict[str, float]:
    return {
        "x_m": round(float(p[0]), 4),
        "y_m": round(float(p[1]), 4),
        "yaw_rad": round(math.remainder(float(p[2]), 2 * math.pi), 5),
    }


def walk_summary(w: Walk) -> dict[str, object]:
    """The JSON summary of a walk (docs/gait.md, "naogait walk"): SI, angles in radians."""
    r = w.run
    dist, dyaw = w.error
    g = w.geometry
    return {
        "gait": r.name,
        "target": _pose(w.target),
        "planned_final": _pose(w.planned_final),
        "sim_final": _pose(w.sim_final),
        "error_m": round(dist, 4),
        "error_rad": round(dyaw, 5),
        "fell": r.sim.fell,
        "t_fall_s": round(r.sim.t_fall, 3) if r.sim.fell else None,
        "steps": w.plan.ns,
        "duration_s": round(w.plan.duration, 3),
        "speed_m_s": round(math.hypot(*w.planned_final[:2]) / w.plan.duration, 4),
        "turn_rate_rad_s": round(abs(w.planned_final[2]) / w.plan.duration, 5),
        "delta_w_mm": {k: round(v * 1e3, 2) for k, v in r.contact.delta_w.items()},
        "delta_w_model_mm": {k: round(v * 1e3, 2) for k, v in r.model.delta_w.items()},
        "floor": {
            "slope_rad": round(w.plan.floor.slope, 6),
            "direction_rad": round(w.plan.floor.direction, 6),
        },
        "largest_step": {
            "forward_m": round(float(g.forward.max()), 4),
            "backward_m": round(float(max(0.0, -g.forward.min())), 4),
            "separation_m": round(float(g.separation.max()), 4),
            "turn_rad": round(float(np.abs(g.turn).max()), 5),
            "sole_clearance_mm": round(float(g.clearance.min()) * 1e3, 1),
        },
        "limit_violations": [str(v) for v in r.joints.violations],
    }


__all__ = [
    "SUITE",
    "Walk",
    "WalkCommand",
    "make_plan",
    "planned_final",
    "walk",
    "walk_summary",
    "walks",
]
