"""Real-time factor of closed-loop simulation against open-loop playback, one core, same run.

Run: .venv/bin/python benchmarks/bench_closed_loop.py [--gait aldebaran] [--repeats 3]
Prints, for the same walk (the aldebaran gait, 14.5 s): open-loop ``simulate`` (MuJoCo's
rollout over the whole walk), closed-loop ``simulate`` with the default controller (MuJoCo
rollout in 10-ms chunks between controller ticks, docs/control.md) and raw ``mj_step`` of the
same number of steps, each the best of ``--repeats`` runs; real-time factor = simulated time /
wall time [goal: closed loop >= 50x]. Timings on this machine vary by about 30 %.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import mujoco

from naogait.control.config import ControllerConfig
from naogait.pipeline import prepare
from naogait.sim.config import SimConfig
from naogait.sim.controls import controls, initial_state, playback_model
from naogait.sim.playback import simulate


def best(f: Callable[[], object], repeats: int) -> float:
    out = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        out = min(out, time.perf_counter() - t0)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--gait", default="aldebaran")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    g = prepare(args.gait)
    jt = g.joints
    duration = float(jt.t[-1] - jt.t[0])
    open_cfg = SimConfig()
    closed_cfg = SimConfig(controller=ControllerConfig())
    simulate(jt, open_cfg)  # warm-up: model build, numba caches
    simulate(jt, closed_cfg)
    t_open = best(lambda: simulate(jt, open_cfg), args.repeats)
    t_closed = best(lambda: simulate(jt, closed_cfg), args.repeats)
    sim = playback_model(jt, open_cfg)
    u = controls(jt, sim, open_cfg).ctrl
    data = mujoco.MjData(sim.mj)
    s0 = initial_state(jt, sim)

    def raw() -> None:
        mujoco.mj_setState(sim.mj, data, s0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        for k in range(len(u)):
            data.ctrl[:] = u[k]
            mujoco.mj_step(sim.mj, data)

    t_raw = best(raw, args.repeats)
    print(f"{args.gait}: {duration:.1f} s walk, {len(u)} physics steps, one core")
    print(f"raw mujoco.mj_step loop:        {t_raw:6.2f} s  RTF {duration / t_raw:6.1f}x")
    print(f"open-loop simulate():           {t_open:6.2f} s  RTF {duration / t_open:6.1f}x")
    print(
        f"closed-loop simulate() (10 ms): {t_closed:6.2f} s  RTF {duration / t_closed:6.1f}x "
        f"(goal >= 50x); closed / open wall time {t_closed / t_open:.2f}"
    )


if __name__ == "__main__":
    main()
