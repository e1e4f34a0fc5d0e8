"""Geometric feasibility of a sampled walk: leg reach and foot clearance.

* Reach: the distance from each hip centre to its ankle must lie between the folded leg
  (knee at its limit) and the stretched leg (thigh + tibia = 202.9 mm), less a margin.
* Floor: no corner of a swinging sole may go below the floor.

A failure names what to change: for a footstep plan, the step; for a gait, the parameter
whose neutral value (no oscillation, standing still, the default height) removes most of the
violation, among the parameters the gait file names when it inherits the rest.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Final

import numpy as np

from naogait.errors import InfeasibleGaitError, NaogaitError, PlanError
from naogait.gait.params import GaitParams, Staged
from naogait.gait.plan import plan_from_params
from naogait.gait.trajectory import GaitTrajectory, generate
from naogait.model import constants as c

LEG_MAX: Final = c.THIGH_LENGTH + c.TIBIA_LENGTH  # [m]
_KNEE_MAX = c.JOINTS["LKneePitch"].upper
LEG_MIN: Final = math.sqrt(
    c.THIGH_LENGTH**2
    + c.TIBIA_LENGTH**2
    + 2 * c.THIGH_LENGTH * c.TIBIA_LENGTH * math.cos(_KNEE_MAX)
)
REACH_MARGIN: Final = 1e-4  # keep the knee off the singular straight leg [m]
#: Neutral values used to find the parameter that makes a gait infeasible.
NEUTRAL: Final = {
    "z_pini": 0.275,
    "dx_p": 0.0,
    "dy_p": 0.0,
    "dz_p": 0.0,
    "y_fini": 0.05,
    "dy_f": 0.0,
    "dz_f": 0.015,
    "lambda_pini": 0.0,
    "mu_pini": 0.0,
    "nu_pini": 0.0,
    "dlambda_p": 0.0,
    "dmu_p": 0.0,
    "dnu_p": 0.0,
    "dlambda_f": 0.0,
    "dmu_f": 0.0,
    "dnu_f": 0.0,
    "x_pini": 0.0,
    "y_pini": 0.0,
}


def hip_centres(traj: GaitTrajectory) -> dict[str, np.ndarray]:
    """World positions of the left/right hip centres [m], (N, 3) each."""
    T = traj.T_world_pelvis
    out = {}
    for side, y in (("left", c.HIP_OFFSET_Y), ("right", -c.HIP_OFFSET_Y)):
        offset = np.array([0.0, y, -c.HIP_AXES_INTERSECTION_Z])
        out[side] = T[:, :3, 3] + T[:, :3, :3] @ offset
    return out


def leg_lengths(traj: GaitTrajectory) -> dict[str, np.ndarray]:
    """Hip-centre-to-ankle distance of each leg [m], (N,)."""
    hips = hip_centres(traj)
    return {
        side: np.linalg.norm(hips[side] - traj.foot(side).pos, axis=1) for side in ("left", "right")
    }


def lowest_sole_point(traj: GaitTrajectory) -> np.ndarray:
    """Height of the lowest sole corner of either foot above the floor [m], (N,)."""
    low = np.full(len(traj.t), np.inf)
    n = traj.floor.normal
    for side in ("left", "right"):
        T = traj.T_world_sole(side)
        corners = np.c_[c.sole_polygon(side), np.zeros(4), np.ones(4)]  # (4, 4)
        pts = np.einsum("nij,kj->nki", T[:, :3, :], corners)
        low = np.minimum(low, (pts @ n).min(axis=1))
    return low


@dataclass(frozen=True)
class Problem:
    """The worst violation: ``what`` ("reach", "fold" or "floor"), its sample, the excess
    [m] (> 0 means infeasible), the leg's side, the length or height [m] and its limit [m]."""

    what: str
    k: int
    excess: float
    side: str
    value: float
    limit: float


def worst_problem(traj: GaitTrajectory) -> Problem:
    """The largest of the reach, fold and floor violations (excess <= 0: none)."""
    best = Problem("none", 0, -np.inf, "", 0.0, 0.0)
    for side, length in leg_lengths(traj).items():
        k = int(np.argmax(length))
        e = length[k] - (LEG_MAX - REACH_MARGIN)
        if e > best.excess:
            best = Problem("reach", k, float(e), side, float(length[k]), LEG_MAX)
        k = int(np.argmin(length))
        e = (LEG_MIN + REACH_MARGIN) - length[k]
        if e > best.excess:
            best = Problem("fold", k, float(e), side, float(length[k]), LEG_MIN)
    low = lowest_sole_point(traj)
    k = int(np.argmin(low))
    if -low[k] - 1e-9 > best.excess:
        best = Problem("floor", k, float(-low[k] - 1e-9), "", float(low[k]), 0.0)
    return best


def _neutralised(p: GaitParams, name: str) -> GaitParams:
    old = getattr(p, name)
    value = NEUTRAL[name]
    return p.replace(**{name: Staged.of(value) if isinstance(old, Staged) else value})


def culprit(p: GaitParams, problem: Problem, candidates: Iterable[str] | None = None) -> str:
    """The parameter whose neutral value reduces the violation most (regenerated at 50 Hz)."""
    names = [n for n in (candidates or NEUTRAL) if n in NEUTRAL] or list(NEUTRAL)
    best, gain = names[0], -np.inf
    for name in names:
        try:
            neutral = _neutralised(p, name)
            if getattr(p, name) == getattr(neutral, name):
                continue
            traj = generate(plan_from_params(neutral), 50.0)
        except NaogaitError:  # a neutral value this gait cannot take: not the culprit
            continue
        after = worst_problem(traj)
        g = (
            problem.excess - max(after.excess, 0.0)
            if after.what == problem.what
            else (problem.excess)
        )
        if g > gain:
            best, gain = name, g
    return best


_ADVICE: Final = {
    "reach": "the {side} leg would need {v:.1f} mm at t = {t:.2f} s but reaches {lim:.1f} mm",
    "fold": "the {side} leg would fold to {v:.1f} mm at t = {t:.2f} s, below its {lim:.1f} mm",
    "floor": "a sole corner goes {d:.2f} mm below the floor at t = {t:.2f} s",
}


def check(traj: GaitTrajectory, given: Iterable[str] | None = None, explicit: bool = False) -> None:
    """Raise :class:`InfeasibleGaitError` naming the parameter to change (or, for an explicit
    footstep plan, :class:`PlanError` naming the step) when the walk is not feasible.

    Args:
        traj: the sampled walk.
        given: the parameters the gait file names (the culprit is searched among them first).
        explicit: the walk is a footstep plan (not a gait's straight plan).
    """
    pb = worst_problem(traj)
    if pb.excess <= 0.0:
        return
    t = float(traj.t[pb.k])
    text = _ADVICE[pb.what].format(
        side=pb.side, v=pb.value * 1e3, lim=pb.limit * 1e3, t=t, d=-pb.value * 1e3
    )
    if explicit:
        s = traj.schedule
        step = int(np.clip(np.searchsorted(s.t_start, t, side="right"), 1, traj.plan.ns))
        quantity = {"reach": "leg length", "fold": "leg length", "floor": "sole clearance"}
        raise PlanError(
            step, quantity[pb.what], pb.value * 1e3, pb.limit * 1e3, "mm", text + " (plan)"
        )
    name = culprit(traj.params, pb, given)
    if name not in NEUTRAL:  # pragma: no cover - culprit returns a NEUTRAL key
        name = "z_pini"
    value = getattr(traj.params, name)
    raise InfeasibleGaitError(
        name, value.cruise if isinstance(value, Staged) else value, text + f": change {name}", t
    )
