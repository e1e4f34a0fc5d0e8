"""The step schedule of a gait: step times, swing feet, stages, footprints, sway knots."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.gait.params import STAGES, GaitParams, Stage

SIDES = ("left", "right")


@dataclass(frozen=True)
class Footprint:
    """Where a foot stands: ``side``, ankle ground point (x, y) [m], from time ``t`` [s]."""

    side: str
    x: float
    y: float
    t: float


@dataclass(frozen=True)
class Schedule:
    """Timing of the ns steps (arrays of shape (ns,) unless stated).

    Attributes:
        t_start: step start times [s] (the double support of the step begins).
        t_lift: swing-foot lift-off times [s] (= t_start + Td).
        t_end: step end times [s] (the swing foot lands).
        swing: swing side per step, "left"/"right".
        stage: "start" / "cruise" / "stop" per step.
        x_from, x_to: swing-foot ankle x before and after the step [m].
        sway_t, sway_y: knots of the lateral pelvis sway (time [s], offset [m]), shape (ns + 2,).
        duration: total walk time [s].
        footprints: every foot placement, initial ones first.
    """

    t_start: np.ndarray
    t_lift: np.ndarray
    t_end: np.ndarray
    swing: tuple[str, ...]
    stage: tuple[Stage, ...]
    x_from: np.ndarray
    x_to: np.ndarray
    sway_t: np.ndarray
    sway_y: np.ndarray
    duration: float
    footprints: tuple[Footprint, ...]

    def stage_index(self) -> np.ndarray:
        """Stage of each step as an index into :data:`~naogait.gait.params.STAGES`."""
        return np.array([STAGES.index(s) for s in self.stage])


def build_schedule(p: GaitParams) -> Schedule:
    """Step times, feet and sway knots of a gait (see docs/gait.md)."""
    ns = p.ns
    durations = np.array([p.T1] + [p.T2] * (ns - 2) + [p.T3])
    t_start = p.T_before + np.concatenate([[0.0], np.cumsum(durations)[:-1]])
    t_end = t_start + durations
    other = {"left": "right", "right": "left"}
    swing = tuple(p.first_swing if k % 2 == 0 else other[p.first_swing] for k in range(ns))
    stage: tuple[Stage, ...] = tuple(
        "start" if k == 0 else "stop" if k == ns - 1 else "cruise" for k in range(ns)
    )
    # Footprints: step k (1-based) lands its foot at k S_x, the last one beside the other foot.
    x_to = p.dx_p * np.minimum(np.arange(1, ns + 1), ns - 1).astype(float)
    last = {"left": 0.0, "right": 0.0}
    x_from = np.empty(ns)
    y_side = {"left": p.y_fini, "right": -p.y_fini}
    prints = [Footprint(s, 0.0, y_side[s], 0.0) for s in SIDES]
    for k, side in enumerate(swing):
        x_from[k] = last[side]
        last[side] = float(x_to[k])
        prints.append(Footprint(side, float(x_to[k]), y_side[side], float(t_end[k])))
    # Lateral sway: toward the support foot, extreme at mid single support (docs/gait.md).
    amplitude = {"start": p.dy_p.start, "cruise": p.dy_p.cruise / 2.0, "stop": p.dy_p.stop}
    support_sign = np.array([-1.0 if s == "left" else 1.0 for s in swing])  # +1: left support
    t_lift = t_start + p.Td
    t_mid = 0.5 * (t_lift + t_end)
    sway_y = np.concatenate([[0.0], support_sign * [amplitude[s] for s in stage], [0.0]])
    duration = p.duration
    sway_t = np.concatenate([[0.0], t_mid, [duration]])
    return Schedule(
        t_start=t_start,
        t_lift=t_lift,
        t_end=t_end,
        swing=swing,
        stage=stage,
        x_from=x_from,
        x_to=x_to,
        sway_t=sway_t,
        sway_y=sway_y + p.y_pini,
        duration=duration,
        footprints=tuple(prints),
    )
