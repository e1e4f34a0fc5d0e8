"""Forward kinematics throughput: vectorised MDH (naogait) vs a per-sample MuJoCo loop.

Run: .venv/bin/python benchmarks/bench_fk.py [N]
Prints microseconds per sample for the right-support leg chain (support sole -> torso and
swing sole) computed both ways on the same random postures, and their ratio.
"""

from __future__ import annotations

import sys
import time

import mujoco
import numpy as np

from naogait.model import constants as c
from naogait.model import fk
from naogait.sim.model import sim_model


def main(n: int = 10_000) -> None:
    q = np.random.default_rng(0).uniform(c.LOWER, c.UPPER, size=(n, c.N_JOINTS))
    fk.leg_fk(q[:10], "right")  # warm-up
    t0 = time.perf_counter()
    fk.leg_fk(q, "right")
    t_mdh = time.perf_counter() - t0

    sim = sim_model()
    data = mujoco.MjData(sim.mj)
    t0 = time.perf_counter()
    for k in range(n):
        data.qpos[sim.qpos_idx] = q[k]
        mujoco.mj_kinematics(sim.mj, data)
    t_mj = time.perf_counter() - t0
    print(f"samples: {n}")
    print(f"naogait MDH leg FK (vectorised): {1e6 * t_mdh / n:8.3f} us/sample")
    print(f"MuJoCo mj_kinematics per-sample loop: {1e6 * t_mj / n:8.3f} us/sample")
    print(f"speed-up: {t_mj / t_mdh:.2f}x")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 10_000)
