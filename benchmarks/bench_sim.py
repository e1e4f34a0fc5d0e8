"""Simulation throughput: naogait's playback vs raw ``mujoco.mj_step`` on the same model.

Run: .venv/bin/python benchmarks/bench_sim.py
Prints, in one run: raw mj_step steps/s (Python loop, no sensors processed), naogait's
simulate() physics steps/s including trajectory interpolation, rollout and all sensor
post-processing (goal >= 0.85 of raw), the real-time factor of a ~10 s walk on one core
(goal >= 100x), and batch throughput on 1 and 2 threads.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from naogait.gait.presets import load_gait
from naogait.gait.trajectory import generate
from naogait.kinematics.joints import gait_joints
from naogait.sim.config import SimConfig
from naogait.sim.model import sim_model
from naogait.sim.playback import simulate, simulate_batch


def main() -> None:
    p = load_gait("aldebaran")[0].replace(ns=19)  # 10.5 s of walking
    jt = gait_joints(generate(p))
    cfg = SimConfig()
    sim = sim_model(cfg.servo, cfg.timestep)
    n_steps = round((jt.t[-1] + cfg.settle) / cfg.timestep)

    data = mujoco.MjData(sim.model)
    sim.set_posture(data, jt.q[0])
    t0 = time.perf_counter()
    for _ in range(n_steps):
        mujoco.mj_step(sim.model, data)
    raw = n_steps / (time.perf_counter() - t0)

    simulate(jt, cfg)  # warm-up
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        simulate(jt, cfg)
        best = min(best, time.perf_counter() - t0)
    ours = n_steps / best
    print(
        f"walk: {jt.t[-1]:.1f} s + {cfg.settle} s settling = {n_steps} physics steps of "
        f"{cfg.timestep * 1e3:.0f} ms"
    )
    print(f"raw mj_step loop:      {raw:9.0f} steps/s")
    print(f"naogait simulate():    {ours:9.0f} steps/s  ({ours / raw:.2f} of raw; goal >= 0.85)")
    print(
        f"real-time factor of the {jt.t[-1]:.1f} s walk on one core: "
        f"{jt.t[-1] / best:.0f}x (goal >= 100x)"
    )
    jts = [jt] * 8
    for threads in (1, 2):
        t0 = time.perf_counter()
        simulate_batch(jts, cfg, threads=threads)
        dt = time.perf_counter() - t0
        print(
            f"batch of 8 walks on {threads} thread(s): {8 / dt:.2f} walks/s, "
            f"{8 * n_steps / dt:.0f} steps/s"
        )


if __name__ == "__main__":
    main()
