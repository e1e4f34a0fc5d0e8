"""Planning + generation + coupled IK of a 30-step walk (issue goal: <= 0.5 s on one core).

Run: .venv/bin/python benchmarks/bench_walk.py
Prints the best-of-5 wall time of plan_velocity (an arc: 0.06 m/s forward, 0.02 m/s left,
10 deg/s), generate (100 Hz) and the coupled IK of the 30-step plan, each stage's share, and
as the baseline in the same run the same IK solved one sample at a time.
"""

from __future__ import annotations

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import math

import numpy as np

from naogait.gait.planners import plan_velocity
from naogait.gait.presets import load
from naogait.gait.trajectory import generate
from naogait.kinematics.coupled_ik import solve_coupled
from naogait.kinematics.joints import gait_joints, support_is_left


def main() -> None:
    body = load("aldebaran").params
    command = (0.06, 0.02, math.radians(10.0))
    duration = body.T_before + body.T_after + body.T1 + body.T3 + 28 * body.T2
    gait_joints(generate(plan_velocity(body, command, duration)))  # warm-up
    best = {"plan": np.inf, "generate": np.inf, "IK": np.inf}
    for _ in range(5):
        t0 = time.perf_counter()
        plan = plan_velocity(body, command, duration)
        t1 = time.perf_counter()
        traj = generate(plan)
        t2 = time.perf_counter()
        jt = gait_joints(traj)
        t3 = time.perf_counter()
        for key, dt in zip(best, (t1 - t0, t2 - t1, t3 - t2), strict=True):
            best[key] = min(best[key], dt)
    total = sum(best.values())
    n = len(traj.t)
    print(
        f"{plan.ns}-step plan, {n} samples at 100 Hz, IK converged: {bool(jt.ik.converged.all())}"
    )
    for key, dt in best.items():
        print(f"  {key:9s} {dt * 1e3:7.1f} ms")
    print(f"plan + generate + coupled IK: {total * 1e3:.1f} ms (goal <= 500 ms)")

    # baseline: the same coupled IK, one sample per call (40 samples, scaled to the walk)
    args = (traj.T_world_torso, traj.T_world_ankle("left"), traj.T_world_ankle("right"))
    left = support_is_left(traj)
    idx = np.linspace(0, n - 1, 40).astype(int)
    t0 = time.perf_counter()
    for k in idx:
        solve_coupled(*(a[k : k + 1] for a in args), left[k : k + 1])
    per_sample = (time.perf_counter() - t0) / len(idx)
    print(
        f"baseline, one sample per call: {per_sample * 1e3:.2f} ms/sample, "
        f"{per_sample * n:.2f} s for the walk "
        f"({per_sample * n / best['IK']:.0f}x the vectorised IK)"
    )


if __name__ == "__main__":
    main()
