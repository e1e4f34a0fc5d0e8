"""Simulated stability of gait parameter sets, in parallel batches (the optimiser's objective).

A walk's objective is the thesis's delta_w* (7.4) of its simulated contact ZMP, averaged over
the two feet, in millimetres. A walk that falls, or cannot be generated, is charged a penalty
of 1000 mm plus 100 mm per second of walk it did not complete, so that it always ranks below
every walk that stays up.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields

import numpy as np

from naogait.errors import NaogaitError, ParameterError
from naogait.gait import feasibility
from naogait.gait.params import ANGLE_FIELDS, LENGTH_FIELDS, GaitParams, Staged
from naogait.gait.trajectory import generate
from naogait.kinematics.joints import gait_joints
from naogait.sim.config import SimConfig
from naogait.sim.playback import simulate_batch
from naogait.stability.evaluate import sim_stability

PENALTY_MM = 1000.0

#: The chapter-7 candidate variables (thesis 7.1.2) [mm or deg, as in the thesis's tables].
CANDIDATES = ("dy_p", "dz_p", "dy_f", "dz_f", "dlambda_p")


#: Every gait parameter an optimiser may vary (numeric fields of GaitParams).
TUNABLE = tuple(
    f.name for f in fields(GaitParams) if f.name not in ("ns", "first_swing", "free_foot_yaw")
)


def thesis_unit(name: str) -> float:
    """SI value of one thesis unit of a parameter (mm -> m, deg -> rad, s -> s)."""
    if name in ANGLE_FIELDS:
        return float(np.pi / 180.0)
    return 1e-3 if name in LENGTH_FIELDS else 1.0


def with_variable(p: GaitParams, name: str, value: float) -> GaitParams:
    """Set a parameter, given in thesis units (mm, deg, s). A staged parameter gets ``value``
    as its cruise value and keeps the proportion of its start/stop values (the lateral sway
    keeps start = stop = cruise / 2 when it was so; a zero parameter gets the value in every
    stage, the sway half of it at start and stop)."""
    if name not in TUNABLE:
        raise ParameterError("params", name, f"valid parameters: {', '.join(TUNABLE)}")
    si = value * thesis_unit(name)
    old = getattr(p, name)
    if not isinstance(old, Staged):
        return p.replace(**{name: si})
    if old.cruise != 0.0:
        k = si / old.cruise
        new = Staged(old.start * k, si, old.stop * k)
    else:
        new = Staged(si / 2, si, si / 2) if name == "dy_p" else Staged(si, si, si)
    return p.replace(**{name: new})


@dataclass(frozen=True)
class Evaluation:
    """Objective [mm], delta_w* per foot [mm], whether the walk fell, a note on failures."""

    objective: float
    delta_w_right: float
    delta_w_left: float
    fell: bool
    note: str = ""


def evaluate(
    params: Sequence[GaitParams], threads: int = 2, cfg: SimConfig | None = None
) -> list[Evaluation]:
    """Simulate the gaits in parallel batches and score them."""
    out: list[Evaluation | None] = [None] * len(params)
    jobs, trajs, idx = [], [], []
    for k, p in enumerate(params):
        try:
            traj = generate(p)
            feasibility.check(traj)
            jobs.append(gait_joints(traj))
            trajs.append(traj)
            idx.append(k)
        except NaogaitError as exc:
            out[k] = Evaluation(PENALTY_MM * 2, 0.0, 0.0, True, str(exc))
    results = simulate_batch(jobs, cfg, threads=threads) if jobs else []
    for k, traj, r in zip(idx, trajs, results, strict=True):
        rep = sim_stability(r, traj)
        right, left = rep.delta_w["right"] * 1e3, rep.delta_w["left"] * 1e3
        if r.fell:
            lost = traj.params.duration - r.t_fall
            out[k] = Evaluation(
                PENALTY_MM + 100.0 * lost, right, left, True, f"fell at {r.t_fall:.2f} s"
            )
        else:
            out[k] = Evaluation(0.5 * (right + left), right, left, False)
    return [e for e in out if e is not None]
