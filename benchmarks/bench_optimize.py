"""The thesis's optimisation (7 simulated walks + the paraboloid fit), and simulated walks per
second of the general optimiser on 1 and 2 cores.

Run: .venv/bin/python benchmarks/bench_optimize.py
Goal (issue): the thesis's method in <= 5 s on 2 cores.
"""

from __future__ import annotations

import time

from naogait.gait.presets import load
from naogait.optimize.objective import score
from naogait.optimize.search import gait_at
from naogait.optimize.thesis_method import thesis_optimisation


def main() -> None:
    base = load("double-support").params
    score([base], threads=1)  # warm-up (kernel cache, model build)
    t0 = time.perf_counter()
    res = thesis_optimisation(base, threads=2)
    dt = time.perf_counter() - t0
    print(
        f"thesis optimisation (7 walks of {base.duration:.1f} s + fit + the optimum's walk): "
        f"{dt:.2f} s on 2 threads (goal <= 5 s); optimum W1 = {res.fit.optimum[0]:.3f} mm, "
        f"W2 = {res.fit.optimum[1]:.3f} mm"
    )
    gaits = [gait_at(base, ("dy_p", "dz_f"), (35 + k, 20 + k / 2)) for k in range(8)]
    for threads in (1, 2):
        t0 = time.perf_counter()
        score(gaits, threads=threads)
        dt = time.perf_counter() - t0
        print(
            f"general optimiser evaluations on {threads} thread(s): {len(gaits) / dt:.2f} "
            f"walks/s (gait generation + IK + simulation + indices)"
        )


if __name__ == "__main__":
    main()
