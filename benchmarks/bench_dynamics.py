"""Whole-body Newton-Euler + ZMP for 1000 samples vs a per-sample Pinocchio RNEA loop.

Run: .venv/bin/python benchmarks/bench_dynamics.py
Goal (issue): <= 6 ms on one core and at least as fast as the Pinocchio loop; prints both
times, the ratio, and the numpy reference backend for comparison. Single-threaded.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np
import pinocchio as pin

from naogait.dynamics.newton_euler import inverse_dynamics
from naogait.dynamics.zmp import zmp_from_wrench
from naogait.model import constants as c
from naogait.model.urdf import build_urdf


def best_of(fn, repeat: int = 20) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main(n: int = 1000) -> None:
    rng = np.random.default_rng(0)
    q = rng.uniform(c.LOWER, c.UPPER, (n, c.N_JOINTS))
    qd, qdd = rng.normal(0, 1, q.shape), rng.normal(0, 5, q.shape)
    support = rng.random(n) < 0.5

    def naogait(backend: str = "compiled") -> None:
        r = inverse_dynamics(q, qd, qdd, support, backend=backend)
        zmp_from_wrench(r.force, r.moment)

    naogait()  # compile / load the cached kernel
    t_ng = best_of(naogait)
    t_np = best_of(lambda: naogait("numpy"), 5)

    path = Path(tempfile.mkdtemp()) / "nao.urdf"
    path.write_text(build_urdf())
    model = pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
    data = model.createData()
    idx_q = [model.joints[model.getJointId(j)].idx_q for j in c.JOINT_NAMES]
    idx_v = [model.joints[model.getJointId(j)].idx_v for j in c.JOINT_NAMES]
    X = np.tile(pin.neutral(model), (n, 1))
    X[:, idx_q] = q
    V, A = np.zeros((n, model.nv)), np.zeros((n, model.nv))
    V[:, idx_v], A[:, idx_v] = qd, qdd

    def pinocchio_loop() -> None:
        for k in range(n):
            pin.rnea(model, data, X[k], V[k], A[k])

    t_pin = best_of(pinocchio_loop)
    print(f"samples: {n} (random postures, both support feet)")
    print(
        f"naogait Newton-Euler + ZMP (compiled kernel): {t_ng * 1e3:6.2f} ms "
        f"({t_ng / n * 1e6:.2f} us/sample; goal <= 6 ms)"
    )
    print(f"naogait Newton-Euler + ZMP (numpy backend):   {t_np * 1e3:6.2f} ms")
    print(
        f"Pinocchio RNEA, per-sample Python loop:        {t_pin * 1e3:6.2f} ms "
        f"({t_pin / n * 1e6:.2f} us/sample)"
    )
    print(f"ratio Pinocchio loop / naogait: {t_pin / t_ng:.2f}x")


if __name__ == "__main__":
    main()
