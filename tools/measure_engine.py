"""The walk engine's figures (docs/engine.md): speeds reached, survival over perturbed trials,
push limits, and the command sequence of issue 29.

Usage: .venv/bin/python tools/measure_engine.py [speeds] [trials] [pushes] [sequence]
       [sequence_pushes] [widths] [compare]
(all but ``widths`` and ``compare`` by default; on this project's 2-core machine 5 min 18 s
in all: the trials and pushes over two worker processes; ``widths``, the stance-width
comparison, about 30 min; ``compare``, the measured state compared with the pattern of as
long ago, about 25 min).
Prints ``key = value`` lines, the figures of docs/engine.md "Measured" and "The stance
width".
"""

from __future__ import annotations

import dataclasses
import math
import sys

from naogait.engine.evaluate import engine_trials
from naogait.engine.motion import straight
from naogait.engine.params import EngineParams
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


#: The perturbed trials' commands (issue 29: forward 0.25 m/s, sideways 0.12 m/s, turning
#: 45 deg/s, each >= 0.9 of 200 trials).
TRIALS = {
    k: SPEEDS[k]
    for k in ("forward_0.10", "forward_0.20", "forward_0.25", "sideways_0.12", "turn_45")
}


def trials(
    params: EngineParams | None = None,
    prefix: str = "engine.trials",
    names: tuple[str, ...] = tuple(TRIALS),
) -> dict[str, float]:
    out: dict[str, float] = {}
    for name in names:
        v = TRIALS[name]
        r = engine_trials(straight(*v), 10.0, 200, 0, params=params, threads=2)
        out[f"{prefix}.{name}.survival_pct"] = 100 * r.survival_rate
        out[f"{prefix}.{name}.ci_lo_pct"] = 100 * r.ci95[0]
        out[f"{prefix}.{name}.ci_hi_pct"] = 100 * r.ci95[1]
        # what the survivors walked: the mean of their last 2 s, the share that reached the
        # command (naogait.engine.response) and the median steps it took them
        ok = [w for w in r.walks if not w.fell]
        steps = sorted(w.response[-1].steps for w in ok if w.response[-1].steps >= 0)
        for i, key in enumerate(("vx", "vy", "turn_deg")):
            mean = sum(w.velocity[i] for w in ok) / max(len(ok), 1)
            out[f"{prefix}.{name}.walked_{key}"] = math.degrees(mean) if i == 2 else mean
        out[f"{prefix}.{name}.reached_pct"] = 100 * len(steps) / max(len(ok), 1)
        out[f"{prefix}.{name}.steps_median"] = float(steps[len(steps) // 2]) if steps else -1.0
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


def sequence(
    params: EngineParams | None = None, prefix: str = "engine.sequence"
) -> dict[str, float]:
    """The command sequence: fell, steps, per command the velocity of its last second in the
    body frame (vx, vy [m/s], turn [deg/s]) and the steps it took to be walked
    (:mod:`naogait.engine.response`), the servos held at their torque limit longer than the
    export allows."""
    from naogait.engine.export_checks import saturation
    from naogait.engine.response import stride_velocity
    from naogait.engine.run import run_engine
    from naogait.sim.config import SimConfig
    from naogait.spatial import quat_to_matrix, yaw

    cfg = SimConfig()
    r = run_engine(SEQUENCE, 20.0, params, cfg=cfg, record=True)
    (w,) = [r.walk(0, cfg)]
    s = r.run.sensors[0, r.run.n_settle :]
    pos, h = r.sim.sensor(s, "torso_pos"), yaw(quat_to_matrix(r.sim.sensor(s, "torso_quat")))
    out = {
        f"{prefix}.fell": float(w.fell),
        f"{prefix}.t_fall_s": float(w.t_fall),
        f"{prefix}.steps": float(len(w.footsteps)),
        f"{prefix}.saturated_servos": float(len(saturation(r, cfg))),
    }
    ends = [t for t, *_ in SEQUENCE[1:]] + [20.0]
    for k, (_t, vx, vy, turn) in enumerate(SEQUENCE):
        a, b = (round(t / cfg.timestep) for t in (ends[k] - 1.0, ends[k]))
        b = min(b, len(pos) - 1)
        v = stride_velocity(a, b, pos[:, :2], h, cfg.timestep)
        out[f"{prefix}.{k}.vx"] = v[0]
        out[f"{prefix}.{k}.vy"] = v[1]
        out[f"{prefix}.{k}.turn_deg"] = math.degrees(v[2])
        out[f"{prefix}.{k}.steps_to_reach"] = float(w.response[k].steps)
        out[f"{prefix}.{k}.commanded_vx"] = vx
        out[f"{prefix}.{k}.commanded_vy"] = vy
        out[f"{prefix}.{k}.commanded_turn_deg"] = math.degrees(turn)
    return out


def sequence_pushes(
    trials: int = 100,
    impulse: float = 1.5,
    every: float = 3.0,
    params: EngineParams | None = None,
    prefix: str = "engine.sequence_pushes",
) -> dict[str, float]:
    """The command sequence in ``trials`` worlds, each pushed by ``impulse`` [N s] over 0.1 s
    every ``every`` [s] from 3 s on, in a direction drawn per push (seed: the trial): the
    share that does not fall (issue 29: >= 0.9 of 100 with 1.5 N s every 3 s)."""
    import numpy as np

    from naogait.engine.run import engine_model
    from naogait.engine.shard import WorldPool
    from naogait.robustness.report import wilson
    from naogait.sim.config import SimConfig
    from naogait.sim.controls import add_push

    cfg = SimConfig()
    sim = engine_model(cfg)
    n0 = round(cfg.settle / cfg.timestep)
    n = n0 + round(20.0 / cfg.timestep) + 1
    extra = np.zeros((trials, n, sim.mj.nu))
    for k in range(trials):
        rng = np.random.default_rng(k)
        for t in np.arange(every, 20.0 - 1.0, every):
            a = rng.uniform(0.0, 2 * math.pi)
            j = n0 + round(t / cfg.timestep)
            add_push(
                extra[k], sim, j, (impulse * math.cos(a), impulse * math.sin(a)), 0.1, cfg.timestep
            )
    with WorldPool(2) as pool:
        walks = []
        for a in range(0, trials, 16):
            walks += pool.walk(SEQUENCE, 20.0, params, cfg=cfg, worlds=min(16, trials - a),
                               extra=extra[a : a + 16], sim=sim)  # fmt: skip
    ok = sum(not w.fell for w in walks)
    lo, hi = wilson(ok, trials)
    return {
        f"{prefix}.survival_pct": 100 * ok / trials,
        f"{prefix}.ci_lo_pct": 100 * lo,
        f"{prefix}.ci_hi_pct": 100 * hi,
    }


#: The stance widths docs/engine.md compares ("The stance width") [m].
WIDTHS = (0.10, 0.11, 0.12, 0.125, 0.13)


def widths() -> dict[str, float]:
    """The perturbed trials and the pushed command sequence at each of :data:`WIDTHS` (about
    6 min a width here)."""
    out: dict[str, float] = {}
    for w in WIDTHS:
        p = dataclasses.replace(EngineParams(), width=w)
        out |= trials(p, f"engine.width.{w:g}.trials")
        out |= sequence_pushes(params=p, prefix=f"engine.width.{w:g}.sequence_pushes")
    return out


#: The measured state compared with the pattern of ``compare_delay`` ago, at these
#: (compare_delay [s], feedback) (docs/engine.md, "Feedback"; about 4 min a row here).
COMPARE = ((0.02, 0.03), (0.02, 0.05), (0.02, 0.07), (0.02, 0.1), (0.02, 0.2), (0.01, 0.1))


def compare() -> dict[str, float]:
    """Per :data:`COMPARE` row: the command sequence's steps to reach each command and the
    perturbed trials of forward 0.25 m/s, sideways 0.12 m/s and turning 45 deg/s."""
    out: dict[str, float] = {}
    for delay, k in COMPARE:
        p = dataclasses.replace(EngineParams(), compare_delay=delay, feedback=k)
        tag = f"engine.compare.{delay:g}.{k:g}"
        out |= sequence(p, f"{tag}.sequence")
        out |= trials(p, f"{tag}.trials", ("forward_0.25", "sideways_0.12", "turn_45"))
    return out


GROUPS = {
    "speeds": speeds,
    "trials": trials,
    "pushes": pushes,
    "sequence": sequence,
    "sequence_pushes": sequence_pushes,
    "widths": widths,
    "compare": compare,
}

if __name__ == "__main__":
    for name in sys.argv[1:] or [g for g in GROUPS if g not in ("widths", "compare")]:
        for k, v in GROUPS[name]().items():
            print(f"{k} = {v:.6g}", flush=True)
