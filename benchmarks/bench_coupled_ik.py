"""Coupled 11-DOF IK for a 4-step gait at 100 Hz (issue goal: <= 0.2 s on one core).

Run: .venv/bin/python benchmarks/bench_coupled_ik.py
Prints the wall time of the vectorised coupled solver on the `oscillating` preset (4 steps,
pelvis roll and foot pitch, so the coupling is active), microseconds per sample, and the same
per-sample cost of a general SciPy SLSQP solve (baseline, measured on 20 samples).
"""

from __future__ import annotations

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np
from scipy.optimize import minimize
from scipy.spatial.transform import Rotation

from naogait.gait.presets import load
from naogait.gait.track import poses
from naogait.gait.trajectory import generate
from naogait.kinematics.coupled_ik import solve_coupled
from naogait.kinematics.joints import support_is_left
from naogait.kinematics.leg_ik import leg_fk
from naogait.spatial import bryant_angles


def main() -> None:
    traj = generate(load("oscillating").params, 100.0)
    args = (traj.T_world_torso, poses(traj.lfoot), poses(traj.rfoot), support_is_left(traj))
    solve_coupled(*args)  # warm-up
    best = np.inf
    for _ in range(5):
        t0 = time.perf_counter()
        sol = solve_coupled(*args, t=traj.t)
        best = min(best, time.perf_counter() - t0)
    n = len(traj.t)
    print(f"oscillating gait: {n} samples at 100 Hz, converged: {bool(sol.converged.all())}")
    print(
        f"coupled IK (vectorised): {best * 1e3:.1f} ms total, {best / n * 1e6:.1f} us/sample"
        f" (goal <= 200 ms)"
    )

    # baseline: a general per-sample constrained solve (SLSQP over the 11 joints)
    idx = np.linspace(0, n - 1, 20).astype(int)
    T_inv = np.linalg.inv(traj.T_world_torso)
    t0 = time.perf_counter()
    for k in idx:
        sl = args[3][k]
        T_s = T_inv[k] @ (args[1][k] if sl else args[2][k])
        T_f = T_inv[k] @ (args[2][k] if sl else args[1][k])
        s_side, f_side = ("left", "right") if sl else ("right", "left")
        a_star = bryant_angles(T_f[None, :3, :3])[0]
        x0 = (
            np.r_[
                sol.q_left[k] if sl else sol.q_right[k],
                (sol.q_right[k] if sl else sol.q_left[k])[1:],
            ]
            + 0.01
        )

        def legs(x: np.ndarray, s_side: str = s_side, f_side: str = f_side) -> tuple:
            return (leg_fk(x[None, :6], s_side)[0], leg_fk(np.r_[x[0], x[6:]][None], f_side)[0])

        def f(x: np.ndarray, a_star: np.ndarray = a_star, legs=legs) -> float:
            return float(np.sum((bryant_angles(legs(x)[1][None, :3, :3])[0] - a_star) ** 2))

        def eq(x: np.ndarray, T_s: np.ndarray = T_s, T_f: np.ndarray = T_f, legs=legs):
            s, fr = legs(x)
            rot = Rotation.from_matrix(T_s[:3, :3].T @ s[:3, :3]).as_rotvec()
            return np.r_[s[:3, 3] - T_s[:3, 3], rot, fr[:3, 3] - T_f[:3, 3]]

        minimize(f, x0, method="SLSQP", constraints=[{"type": "eq", "fun": eq}])
    per = (time.perf_counter() - t0) / len(idx)
    print(
        f"baseline SLSQP per sample: {per * 1e6:.0f} us/sample "
        f"(-> {per * n:.2f} s for the gait); speed-up {per / (best / n):.0f}x"
    )


if __name__ == "__main__":
    main()
