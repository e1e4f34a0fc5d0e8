"""Summaries of gaits and plans for reports and the command line (JSON-ready dicts)."""

from __future__ import annotations

from dataclasses import fields

import numpy as np

from naogait.gait import feasibility
from naogait.gait import units as u
from naogait.gait.params import GaitParams, Staged
from naogait.gait.trajectory import GaitTrajectory


def params_table(p: GaitParams, units: str = "thesis") -> dict[str, object]:
    """Parameters in ``units`` (thesis: mm, deg, s) for reports."""
    out: dict[str, object] = {}
    for f in fields(p):
        v = getattr(p, f.name)
        if isinstance(v, Staged):
            out[f.name] = {
                s: u.to_units(f.name, x, units)
                for s, x in zip(("start", "cruise", "stop"), v.values(), strict=True)
            }
        elif isinstance(v, float):
            out[f.name] = u.to_units(f.name, v, units)
        else:
            out[f.name] = v
    return out


def gait_summary(traj: GaitTrajectory, name: str) -> dict[str, object]:
    """Steps, duration, distance, footprints and parameters of a sampled walk (SI, the
    parameters in thesis units)."""
    plan = traj.plan
    lengths = feasibility.leg_lengths(traj)
    stances = traj.schedule.stances
    start, end = stances[0].mean(axis=0), stances[-1].mean(axis=0)
    distance = float(np.hypot(*(end[:2] - start[:2])))
    return {
        "gait": name,
        "steps": plan.ns,
        "duration_s": plan.duration,
        "distance_m": distance,
        "mean_speed_m_s": distance / plan.duration,
        "final_pose": {
            "x_m": float(end[0] - start[0]),
            "y_m": float(end[1] - start[1]),
            "yaw_rad": float(end[2] - start[2]),
        },
        "floor": {
            "slope_rad": float(plan.floor.slope),
            "direction_rad": float(plan.floor.direction),
        },
        "samples": len(traj.t),
        "footprints": [
            {
                "side": f.side,
                "x_m": f.x,
                "y_m": f.y,
                "yaw_rad": float(f.yaw),
                "t_s": f.t,
            }
            for f in traj.footprints
        ],
        "max_leg_extension_m": float(max(v.max() for v in lengths.values())),
        "units": "parameters in mm, deg, s (thesis units)",
        "parameters": params_table(traj.params),
    }
