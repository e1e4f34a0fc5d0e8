"""Simulation throughput: naogait's playback vs raw ``mujoco.mj_step`` on the same model.

Run: .venv/bin/python benchmarks/bench_sim.py
Prints, in one run:
* raw ``mj_step`` steps/s: a Python loop stepping the model the walk is played on (still arm
  and head joints welded, as ``simulate`` does by default), from the same initial state with
  the same controls, processing no sensors;
* naogait's ``simulate()`` physics steps/s, including the servo feedforward, the control
  interpolation, ``mujoco.rollout`` and all sensor post-processing (goal >= 0.85 of raw);
* the same raw loop on the full 30-DOF model, for reference;
* the real-time factor of a 10.5 s walk on one core (goal >= 100x);
* batch throughput on 1 and 2 threads.
Each figure is the best of several runs (this machine's timings vary by ~30 % between runs).
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from naogait.gait.presets import load
from naogait.gait.trajectory import generate
from naogait.kinematics.joints import gait_joints
from naogait.sim.config import SimConfig
from naogait.sim.controls import controls as sim_controls
from naogait.sim.controls import initial_state, playback_model
from naogait.sim.playback import simulate, simulate_batch

REPEATS = 5


def raw_loop(model: mujoco.MjModel, state0: np.ndarray, controls: np.ndarray) -> float:
    """Best wall time [s] of a Python mj_step loop over the controls."""
    data = mujoco.MjData(model)
    best = np.inf
    for _ in range(REPEATS):
        mujoco.mj_setState(model, data, state0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        t0 = time.perf_counter()
        for u in controls:
            data.ctrl[:] = u
            mujoco.mj_step(model, data)
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    p = load("aldebaran").params.replace(ns=19)  # 10.5 s of walking
    jt = gait_joints(generate(p))
    cfg = SimConfig()
    sims = {
        "played": playback_model(jt, cfg),
        "full": playback_model(jt, SimConfig(freeze_still_joints=False)),
    }
    raw = {}
    for name, sim in sims.items():
        controls = sim_controls(jt, sim, cfg).ctrl
        raw[name] = len(controls) / raw_loop(sim.mj, initial_state(jt, sim), controls)
    n_steps = len(controls)

    simulate(jt, cfg)  # warm-up (model build, compiled kernels)
    best = np.inf
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        simulate(jt, cfg)
        best = min(best, time.perf_counter() - t0)
    ours = n_steps / best
    played = sims["played"].mj
    print(
        f"walk: {jt.t[-1]:.1f} s + {cfg.settle} s settling = {n_steps} physics steps of "
        f"{cfg.timestep * 1e3:.0f} ms; played on nv = {played.nv} (arms and head welded), "
        f"full model nv = {sims['full'].mj.nv}"
    )
    print(f"raw mj_step loop, played model: {raw['played']:9.0f} steps/s")
    print(
        f"naogait simulate():             {ours:9.0f} steps/s  "
        f"({ours / raw['played']:.2f} of raw; goal >= 0.85)"
    )
    print(f"raw mj_step loop, full model:   {raw['full']:9.0f} steps/s")
    print(
        f"real-time factor of the {jt.t[-1]:.1f} s walk on one core: "
        f"{jt.t[-1] / best:.0f}x (goal >= 100x)"
    )
    jts = [jt] * 8
    for threads in (1, 2):
        dt = np.inf
        for _ in range(3):
            t0 = time.perf_counter()
            simulate_batch(jts, cfg, threads=threads)
            dt = min(dt, time.perf_counter() - t0)
        print(
            f"batch of 8 walks on {threads} thread(s): {8 / dt:.2f} walks/s, "
            f"{8 * n_steps / dt:.0f} steps/s"
        )


if __name__ == "__main__":
    main()
