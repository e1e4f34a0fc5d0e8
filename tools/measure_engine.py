"""The walk engine's figures (docs/engine.md): speeds reached, survival over perturbed trials,
push limits, and the command sequence of issue 29.

Usage: .venv/bin/python tools/measure_engine.py [speeds] [trials] [pushes] [sequence]
(all by default; on this project's 2-core machine 2 min 23 s in all: the trials and pushes
over two worker processes). Prints ``key = value`` lines (tools/docs_figures.py's engine group
reads the same functions).
"""

from __future__ import annotations

import math
import sys

from naogait.engine.evaluate import engine_trials
from naogait.engine.motion import straight
from naogait.engine.pushes import engine_pushes
from naogait.engine.run import engine_walk

SPEEDS = {
    "forward_0.10": (0.10, 0.0, 0.0),
    "forward_0.20": (0.20, 0.0, 0.0),
    "forward_0.25": (0.25, 0.0, 0.0),
    "forward_0.30": (0.30, 0.0, 0.0),
    "backward_0.10": (-0.10, 0.0, 0.0),
    "sideways_0.06": (0.0, 0.06, 0.0),
    "sideways_0.12": (0.0, 0.12, 0.0),
    "turn_20": (0.0, 0.0, math.radians(20.0)),
    "turn_45": (0.0, 0.0, math.radians(45.0)),
}
SEQUENCE = [
    (0.0, 0.0, 0.0, 0.0),
    (1.0, 0.2, 0.0, 0.0),
    (6.0, -0.1, 0.0, 0.0),
    (10.0, 0.0, 0.0, math.radians(45.0)),
    (12.0, 0.0, 0.1, 0.0),
]


def speeds() -> dict[str, float]:
    out: dict[str, float] = {}
    for name, v in SPEEDS.items():
        (w,) = engine_walk(straight(*v), 10.0)
        out[f"engine.speed.{name}.fell"] = float(w.fell)
        out[f"engine.speed.{name}.t_fall_s"] = w.t_fall if w.fell else 0.0
        out[f"engine.speed.{name}.vx"] = w.velocity[0]
        out[f"engine.speed.{name}.vy"] = w.velocity[1]
        out[f"engine.speed.{name}.turn_deg"] = math.degrees(w.velocity[2])
    return out


def trials() -> dict[str, float]:
    out: dict[str, float] = {}
    for name, v in (("forward_0.10", 0.10), ("forward_0.20", 0.20)):
        r = engine_trials(straight(v), 10.0, 200, 0, threads=2)
        out[f"engine.trials.{name}.survival_pct"] = 100 * r.survival_rate
        out[f"engine.trials.{name}.ci_lo_pct"] = 100 * r.ci95[0]
        out[f"engine.trials.{name}.ci_hi_pct"] = 100 * r.ci95[1]
    return out


def pushes() -> dict[str, float]:
    b = engine_pushes(straight(0.07), threads=2)
    ratio = b.ratio()
    out: dict[str, float] = {}
    for d, row in b.limits.items():
        out[f"engine.push.{d}.min_Ns"] = min(row.values())
        out[f"engine.push.{d}.min_ratio"] = min(ratio[d].values())
        for ph, v in row.items():
            out[f"engine.push.{d}.{ph}_Ns"] = v
            out[f"engine.push.{d}.{ph}_bound_Ns"] = b.bounds_by_phase[ph][d]["N"]
    return out


def sequence() -> dict[str, float]:
    (w,) = engine_walk(SEQUENCE, 20.0)
    return {
        "engine.sequence.fell": float(w.fell),
        "engine.sequence.t_fall_s": float(w.t_fall),
        "engine.sequence.steps": float(len(w.footsteps)),
    }


GROUPS = {"speeds": speeds, "trials": trials, "pushes": pushes, "sequence": sequence}

if __name__ == "__main__":
    for name in sys.argv[1:] or list(GROUPS):
        for k, v in GROUPS[name]().items():
            print(f"{k} = {v:.6g}", flush=True)
