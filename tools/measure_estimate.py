"""The engine's state estimate against the simulation's truth (docs/engine.md, "Between the
engine and the servos"): the RMS error of the estimated CoM velocity (forward, sideways)
against the velocity of the point it models (the torso plus the walking posture's CoM
offset, from MuJoCo's torso pose), walking at a commanded speed for 6 s (the last 3 s).

Usage: .venv/bin/python tools/measure_estimate.py [SPEED]   (default 0.2 m/s; ~10 s)
"""

from __future__ import annotations

import sys

import numpy as np

from naogait.engine import robot as R
from naogait.engine.motion import straight
from naogait.engine.run import run_engine
from naogait.sim.config import SimConfig
from naogait.spatial import quat_to_matrix


def main(speed: float) -> dict[str, float]:
    log: list[list[float] | None] = []
    original = R.Estimator.__call__

    def call(self: R.Estimator, reading: list[float], stance: str, pose: list[float]) -> object:
        out = original(self, reading, stance, pose)
        log.append(out)
        return out

    R.Estimator.__call__ = call  # type: ignore[method-assign]
    try:
        cfg = SimConfig()
        r = run_engine(straight(speed), 6.0, cfg=cfg)
    finally:
        R.Estimator.__call__ = original  # type: ignore[method-assign]
    s = r.run.sensors[0, r.run.n_settle :]
    per = round(0.01 / cfg.timestep)
    est = np.array([x[2:4] if x is not None else [np.nan, np.nan] for x in log[1:]])
    n = min(len(est), len(s) // per)
    pos = r.sim.sensor(s, "torso_pos")[::per][:n]
    R_wt = quat_to_matrix(r.sim.sensor(s, "torso_quat")[::per][:n])
    point = pos + np.einsum("nij,j->ni", R_wt, np.asarray(r.motion.engines[0].com_offset))
    truth = np.gradient(point[:, :2], 0.01, axis=0)
    keep = slice(n // 2, n)
    err = est[:n][keep] - truth[keep]
    return {
        "estimate.vx_rms_error_m_s": float(np.sqrt(np.nanmean(err[:, 0] ** 2))),
        "estimate.vy_rms_error_m_s": float(np.sqrt(np.nanmean(err[:, 1] ** 2))),
        "estimate.vy_rms_m_s": float(np.sqrt(np.nanmean(truth[keep, 1] ** 2))),
    }


if __name__ == "__main__":
    for k, v in main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.2).items():
        print(f"{k} = {v:.4g}")
