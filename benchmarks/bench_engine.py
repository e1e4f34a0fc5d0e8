"""The online walk engine's cost (issue 29): its core's tick in plain Python, and the engine
in the simulator against open-loop playback of a planned walk, one world and many.

Run: .venv/bin/python benchmarks/bench_engine.py [--gait double-support] [--worlds 16]
     [--threads 2] [--repeats 2]

All in one run, on the same machine, best of ``--repeats``:

1. the core's tick (``WalkEngine.tick`` with a measurement, walking), plain Python [µs], and
   the robot's whole tick (``EngineRobot.tick``: the estimate, the core, the coupled IK, the
   gyro damping: what ``export --engine`` runs every 10 ms) on a simulated walk's readings;
2. one world: a 10-s engine walk at 0.1 m/s against open-loop ``simulate`` of ``--gait``;
3. ``--worlds`` worlds on ``--threads`` cores: ``simulate_batch`` of as many copies of the
   gait on that many threads, against the engine's batch on as many threads
   (``engine_walk(worlds=..., threads=...)``) and over as many worker processes
   (``WorldPool.walk``, what ``robustness --engine`` and ``pushes --engine`` run; the pool
   started before the timing, its start printed apart); goal: engine / open >= 0.5.

Throughput = simulated seconds per wall second. Timings on this machine vary by about 30 %.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import argparse
import math
import time
from dataclasses import asdict

from timing import best

from naogait.engine.core import WalkEngine
from naogait.engine.motion import EngineMotion, straight
from naogait.engine.params import EngineParams
from naogait.engine.run import engine_model, engine_walk
from naogait.engine.shard import WorldPool
from naogait.pipeline import prepare
from naogait.sim.config import SimConfig
from naogait.sim.playback import simulate, simulate_batch
from naogait.sim.sensing import SensorReader

WALK = 10.0


def core_tick_us(n: int = 5000) -> float:
    m = EngineMotion(straight(0.2, 0.0, 0.3), 1.0)
    e = WalkEngine(asdict(EngineParams()), m.limits, m.centroid, tuple(m.offset))
    e.command(0.2, 0.0, 0.3)
    for _ in range(100):
        e.tick(None)
    t0 = time.perf_counter()
    for _ in range(n):
        e.tick([e.c[0], e.c[1], e.v[0], e.v[1], 20.0, 20.0, 0.0])
    return (time.perf_counter() - t0) / n * 1e6


def robot_tick_us() -> float:
    """The robot code's whole tick on the readings of a 3-s simulated walk at 0.2 m/s [µs]."""
    from naogait.engine.robot import Commands
    from naogait.engine.run import run_engine

    cfg = SimConfig()
    r = run_engine(straight(0.2), 3.0, cfg=cfg, robot_ik=True, record=True)
    sim, s = r.sim, r.run.sensors[0, r.run.n_settle :: 5]
    q = r.run.states[0, r.run.n_settle :: 5, 1 : 1 + sim.mj.nq]
    sensors = SensorReader(sim, cfg.fsr_max)(s, q)
    readings = r.motion.readings(sensors)
    fresh = EngineMotion(straight(0.2), 3.0, robot_ik=True)
    bot, sched = fresh.robots[0], Commands(fresh.commands)
    t0 = time.perf_counter()
    for k, reading in enumerate(readings):
        sched.apply([bot.engine], k * 0.01)
        bot.tick(reading)
    return (time.perf_counter() - t0) / len(readings) * 1e6


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--gait", default="double-support")
    ap.add_argument("--worlds", type=int, default=16)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    cfg = SimConfig()
    jt = prepare(args.gait).joints
    walk = float(jt.t[-1] - jt.t[0])
    sim = engine_model(cfg)
    simulate(jt, cfg)  # warm-up: model builds, numba caches
    engine_walk(straight(0.1), 1.0, sim=sim)
    print(f"1. the core's tick, plain Python: {core_tick_us():.1f} µs (the cycle is 10 ms)")
    print(f"   the robot's whole tick (estimate, core, IK, damping): {robot_tick_us():.0f} µs")
    t_open = best(lambda: simulate(jt, cfg), args.repeats)
    t_eng = best(lambda: engine_walk(straight(0.1), WALK, sim=sim), args.repeats)
    r_open, r_eng = walk / t_open, WALK / t_eng
    print("2. one world (simulated s per wall s):")
    print(f"   open-loop simulate({args.gait})  {r_open:6.1f}x")
    print(f"   engine_walk 0.1 m/s            {r_eng:6.1f}x  engine/open {r_eng / r_open:.2f}")
    n, th = args.worlds, args.threads
    t_ob = best(lambda: simulate_batch([jt] * n, cfg, threads=th), args.repeats)
    t_eb = best(
        lambda: engine_walk(straight(0.1), WALK, worlds=n, threads=th, sim=sim), args.repeats
    )
    t0 = time.perf_counter()
    with WorldPool(th) as pool:
        pool.walk(straight(0.1), 1.0, worlds=th, sim=sim)  # the workers up
        t_start = time.perf_counter() - t0
        t_pool = best(lambda: pool.walk(straight(0.1), WALK, worlds=n, sim=sim), args.repeats)
    rb_open, rb_eng, rb_pool = n * walk / t_ob, n * WALK / t_eb, n * WALK / t_pool
    print(f"3. {n} worlds on {th} cores (simulated s per wall s):")
    print(f"   simulate_batch, {th} threads             {rb_open:6.1f}x")
    print(
        f"   engine_walk, {th} threads                {rb_eng:6.1f}x  engine/open "
        f"{rb_eng / rb_open:.2f}"
    )
    print(
        f"   WorldPool({th}).walk, {th} processes      {rb_pool:6.1f}x  engine/open "
        f"{rb_pool / rb_open:.2f} (goal >= 0.5; the pool's start {t_start:.1f} s, once per run)"
    )
    assert math.isfinite(rb_pool)


if __name__ == "__main__":
    main()
