"""The step schedule of a footstep plan: step times, swing feet, stages, footprints, sway knots."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.gait.params import STAGES, GaitParams, Stage, sway_extremes
from naogait.gait.plan import SIDES, FootstepPlan, plan_from_params


@dataclass(frozen=True)
class Footprint:
    """Where a foot stands: ``side``, sole origin (x, y) [m] and heading ``yaw`` [rad] in floor
    coordinates, from time ``t`` [s]."""

    side: str
    x: float
    y: float
    t: float
    yaw: float = 0.0


@dataclass(frozen=True)
class Schedule:
    """Timing of the ns steps (arrays of shape (ns,) unless stated).

    Attributes:
        t_start: step start times [s] (the double support of the step begins).
        t_lift: swing-foot lift-off times [s] (= t_start + double support).
        t_end: step end times [s] (the swing foot lands).
        swing: swing side per step, "left"/"right".
        stage: "start" / "cruise" / "stop" per step.
        foot_from, foot_to: swing-foot sole pose (x, y, yaw) before and after the step,
            (ns, 3) [m, m, rad].
        lift: foot lift per step [m].
        stances: both feet's sole poses after each step, (ns + 1, 2, 3) (0: initial).
        sway_t, sway_y: knots of the lateral pelvis sway (time [s], offset toward the left
            [m] in the pelvis heading frame), shape (ns + 2,).
        duration: total walk time [s].
        footprints: every foot placement, initial ones first.
    """

    t_start: np.ndarray
    t_lift: np.ndarray
    t_end: np.ndarray
    swing: tuple[str, ...]
    stage: tuple[Stage, ...]
    foot_from: np.ndarray
    foot_to: np.ndarray
    lift: np.ndarray
    stances: np.ndarray
    sway_t: np.ndarray
    sway_y: np.ndarray
    duration: float
    footprints: tuple[Footprint, ...]

    def stage_index(self) -> np.ndarray:
        """Stage of each step as an index into :data:`~naogait.gait.params.STAGES`."""
        return np.array([STAGES.index(s) for s in self.stage])

    @property
    def x_from(self) -> np.ndarray:
        """Swing-foot x before each step [m] (ns,)."""
        return self.foot_from[:, 0]

    @property
    def x_to(self) -> np.ndarray:
        """Swing-foot x after each step [m] (ns,)."""
        return self.foot_to[:, 0]


def _support_distance(stances: np.ndarray, swing: tuple[str, ...]) -> np.ndarray:
    """Per step, the support foot's offset [m] to the left of the pelvis's path at mid-swing
    (approximated by the mean of the stance midpoints before and after the step), in the
    mean heading there: y_fini for a straight walk, more for a stance opened sideways."""
    mid = stances[:, :, :2].mean(axis=1)  # (ns + 1, 2)
    heading = stances[:, :, 2].mean(axis=1)
    centre = 0.5 * (mid[:-1] + mid[1:])
    psi = 0.5 * (heading[:-1] + heading[1:])
    support = np.array([stances[k, 1 - SIDES.index(sw), :2] for k, sw in enumerate(swing)])
    d = support - centre
    return -np.sin(psi) * d[:, 0] + np.cos(psi) * d[:, 1]


def build_schedule(plan: FootstepPlan | GaitParams) -> Schedule:
    """Step times, feet and sway knots of a plan (or of a gait's straight plan)."""
    if isinstance(plan, GaitParams):
        plan = plan_from_params(plan)
    p = plan.body
    ns = plan.ns
    durations = np.array([s.duration for s in plan.steps])
    t_start = p.T_before + np.concatenate([[0.0], np.cumsum(durations)[:-1]])
    t_end = t_start + durations
    t_lift = t_start + np.array([s.double_support for s in plan.steps])
    swing = tuple(s.side for s in plan.steps)
    stage = tuple(plan.stage(k) for k in range(ns))
    stances = plan.stances()
    foot_from = np.array([stances[k, SIDES.index(sw)] for k, sw in enumerate(swing)])
    foot_to = np.array([stances[k + 1, SIDES.index(sw)] for k, sw in enumerate(swing)])
    prints = [Footprint(s, *plan.initial(s)[:2], 0.0, plan.initial(s)[2]) for s in SIDES]
    for k, st in enumerate(plan.steps):
        prints.append(Footprint(st.side, st.x, st.y, float(t_end[k]), st.yaw))
    # Lateral sway: toward the support foot, extreme at mid single support (docs/gait.md),
    # plus how much farther than y_fini the support foot is from the pelvis's path.
    extremes = sway_extremes(p.dy_p)
    support_sign = np.array([-1.0 if s == "left" else 1.0 for s in swing])  # +1: left support
    t_mid = 0.5 * (t_lift + t_end)
    duration = plan.duration
    extra = support_sign * _support_distance(stances, swing) - p.y_fini
    amplitude = np.array([extremes.at(s) for s in stage]) + extra
    sway_y = np.concatenate([[0.0], support_sign * amplitude, [0.0]])
    sway_t = np.concatenate([[0.0], t_mid, [duration]])
    return Schedule(
        t_start=t_start,
        t_lift=t_lift,
        t_end=t_end,
        swing=swing,
        stage=stage,
        foot_from=foot_from,
        foot_to=foot_to,
        lift=np.array([s.lift for s in plan.steps]),
        stances=stances,
        sway_t=sway_t,
        sway_y=sway_y,
        duration=duration,
        footprints=tuple(prints),
    )
