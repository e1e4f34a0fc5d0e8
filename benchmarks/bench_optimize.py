"""The optimiser's throughput: the thesis's method, and simulated walks per second at scale on
the local backend and on Ray, in one run (issue goals in brackets).

Run: .venv/bin/python benchmarks/bench_optimize.py [--walks 512] [--no-ray]
Prints:
* the thesis's optimisation (7 walks + paraboloid fit + the optimum's walk) on 2 threads [<= 5 s];
* ``--walks`` distinct 10.5-s walks (double-support around its chapter-7 point, 19 steps)
  measured as the optimiser measures them (generation, feasibility, coupled IK, MuJoCo,
  delta_w*, speed, cost of transport, joint/torque limits) on the local backend, 2 worker
  processes, after one warm-up batch [>= 500 walks in <= 60 s], walks/s per core (to plan a
  cluster);
* 128 of the walks on the local backend and on a local Ray instance with 2 CPUs, alternately,
  best of two each [Ray throughput >= 0.9 of local], after a warm-up batch (worker start-up
  and numba caches are not counted);
* the raw MuJoCo stepping of the same number of steps on one core, as the floor.
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import mujoco
import numpy as np

from naogait.gait.presets import load
from naogait.optimize.executors import LocalExecutor, RayExecutor
from naogait.optimize.measure import measure
from naogait.optimize.search import gait_at
from naogait.optimize.thesis_method import thesis_optimisation
from naogait.pipeline import prepare
from naogait.sim.config import SimConfig
from naogait.sim.controls import controls, floor_quat, frozen_joints, initial_state
from naogait.sim.model import sim_model


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--walks", type=int, default=512)
    ap.add_argument("--no-ray", action="store_true")
    args = ap.parse_args()
    base = dataclasses.replace(load("double-support").params, ns=19)
    measure([base], threads=1)  # warm-up (kernel cache, model build)
    t0 = time.perf_counter()
    res = thesis_optimisation(load("double-support").params, threads=2)
    dt = time.perf_counter() - t0
    print(
        f"thesis optimisation (7 walks of 14.5 s + fit + the optimum's walk): {dt:.2f} s on "
        f"2 threads (goal <= 5 s); optimum W1 = {res.fit.optimum[0]:.3f} mm, "
        f"W2 = {res.fit.optimum[1]:.3f} mm"
    )
    rng = np.random.default_rng(0)
    pts = np.column_stack([rng.uniform(30, 45, args.walks), rng.uniform(15, 25, args.walks)])
    gaits = [gait_at(base, ("dy_p", "dz_f"), tuple(x)) for x in pts]
    duration = prepare(base).spec.plan.duration
    local = LocalExecutor(2)
    try:
        local.measure(gaits[:8], None, None)  # warm-up: the worker processes start
        t0 = time.perf_counter()
        m_local = local.measure(gaits, None, None)
        t_local = time.perf_counter() - t0
    finally:
        local.close()
    n = len(gaits)
    print(
        f"local backend, 2 processes: {n} walks of {duration:.1f} s in {t_local:.1f} s "
        f"(goal: >= 500 in <= 60 s): {n / t_local:.2f} walks/s, "
        f"{n / t_local / 2:.2f} walks/s per core, {sum(not m.fell for m in m_local)} stayed up"
    )
    cfg = SimConfig()
    g = prepare(base)
    sim = sim_model(cfg.servo, cfg.timestep, frozen_joints(g.joints, cfg), floor_quat(g.joints))
    u = controls(g.joints, sim, cfg)
    data = mujoco.MjData(sim.mj)
    steps = len(u.ctrl)
    mujoco.mj_setState(
        sim.mj, data, initial_state(g.joints, sim), mujoco.mjtState.mjSTATE_FULLPHYSICS
    )
    t0 = time.perf_counter()
    for k in range(steps):
        data.ctrl[:] = u.ctrl[k]
        mujoco.mj_step(sim.mj, data)
    t_raw = time.perf_counter() - t0
    print(
        f"raw mujoco.mj_step of one walk ({steps} steps): {t_raw * 1e3:.0f} ms, i.e. at most "
        f"{2 / t_raw:.2f} walks/s on 2 cores for the physics alone"
    )
    if args.no_ray:
        return
    # backend ratio: the same 128 walks, local and Ray alternately, best of two each (the
    # machine's speed drifts by tens of percent over minutes)
    part = gaits[:128]
    local = LocalExecutor(2)
    ray = RayExecutor(cpus=2)
    best = {"local": float("inf"), "ray": float("inf")}
    same = True
    try:
        local.measure(part[:8], None, None)
        ray.measure(part[:8], None, None)  # warm-up: workers import naogait, build the model
        for _ in range(2):
            for name, run in (("local", local), ("ray", ray)):
                t0 = time.perf_counter()
                got = run.measure(part, None, None)
                best[name] = min(best[name], time.perf_counter() - t0)
                same = same and got == m_local[:128]
    finally:
        local.close()
        ray.close()
    print(
        f"128 walks, best of 2: local {128 / best['local']:.2f} walks/s, ray (local instance, "
        f"2 CPUs) {128 / best['ray']:.2f} walks/s; ray / local throughput "
        f"{best['local'] / best['ray']:.2f} (goal >= 0.9); same metrics: {same}"
    )


if __name__ == "__main__":
    main()
