"""The push benchmark of the engine's walk (``naogait pushes --engine``): the largest survived
push per direction and phase of its middle step, beside the capturability bounds of the same
instant (:mod:`naogait.pushes`), as a :class:`~naogait.pushes.result.PushBenchmark`.

The engine has a state of its own, so every push trial walks from the start, all cases of a
bisection round as the worlds of one simulator. The phases are fractions of the nominal walk's
middle step, from one support exchange to the next (``early_single`` 0.2, ``single_support``
0.5, ``late_single`` 0.8); ``double_support`` is the exchange itself (the engine exchanges the
support in one tick). The bounds come from the engine's own state at the push's instant in the
nominal walk: its pattern's capture point, the stance sole (both soles at the exchange), the
time left of the swing for the first capture step, the planners' step limits.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import mujoco
import numpy as np

from naogait.engine.core import GRAVITY
from naogait.engine.motion import Command, EngineMotion
from naogait.engine.params import EngineParams
from naogait.engine.run import engine_model
from naogait.engine.shard import WorldPool
from naogait.engine.steps import step_time
from naogait.errors import ParameterError
from naogait.gait.plan_check import DEFAULT_LIMITS
from naogait.model.inertial import total_mass
from naogait.model.robot import robot as robot_of
from naogait.model.sole import sole
from naogait.pushes.benchmark import (
    BENCHMARK_PHASES,
    DURATION,
    PHASES,
    RECOVERY,
    bisect_limits,
    check_benchmark,
)
from naogait.pushes.bounds import capturable_regions, hull, impulse_bounds
from naogait.pushes.capturability import Pendulum
from naogait.pushes.result import PushBenchmark
from naogait.sim.config import SimConfig
from naogait.sim.controls import add_push
from naogait.sim.model import SimModel
from naogait.sim.simulator import Simulator

#: How long the engine walks for its push benchmark [s] (its middle step near 4 s).
WALK_TIME = 8.0


class _Recorded(EngineMotion):
    """An engine motion that keeps its first world's engine state after every tick."""

    def reset(self, worlds: int, dt: float, per_tick: int) -> None:
        super().reset(worlds, dt, per_tick)
        self.states: list[dict[str, Any]] = []

    def tick(self, sensors: Any, t: np.ndarray) -> Any:
        out = super().tick(sensors, t)
        e = self.engines[0]
        self.states.append(
            {
                "time": e.time,
                "stance": e.stance,
                "feet": {s: list(e.feet[s]) for s in ("left", "right")},
                "xi": [e.c[i] + e.v[i] / e.omega for i in range(2)],
                "left": max(e.T - e.t_step, 0.0),
                "exchange": e.t_step == 0.0,
            }
        )
        return out


def _nominal(
    commands: Sequence[Command], params: EngineParams | None, cfg: SimConfig, sim: SimModel
) -> _Recorded:
    m = _Recorded(commands, WALK_TIME, params, sole_name=cfg.sole, cycle=robot_of(cfg.robot).cycle)
    data = mujoco.MjData(sim.mj)
    sim.set_posture(data, m.q0)
    Simulator(sim, cfg).run(m, sim.state(data), 1, WALK_TIME)
    return m


def _outline(side: str, pose: list[float], sole_name: str) -> np.ndarray:
    c, s = math.cos(pose[2]), math.sin(pose[2])
    p = sole(sole_name).polygon(side)  # type: ignore[arg-type]
    return np.c_[pose[0] + c * p[:, 0] - s * p[:, 1], pose[1] + s * p[:, 0] + c * p[:, 1]]


def _bounds(
    m: _Recorded, t: float, dirs: Mapping[str, float], sole_name: str, mass: float
) -> dict[str, dict[str, float]]:
    """The capturability bounds [N s] at the engine's tick nearest ``t`` [s] (module docstring)."""
    st = min(m.states, key=lambda s: abs(s["time"] - t))
    e = m.engines[0]
    stance = st["stance"]
    swing = "left" if stance == "right" else "right"
    feet = {s: _outline(s, st["feet"][s], sole_name) for s in ("left", "right")}
    support = hull(np.vstack([feet["left"], feet["right"]])) if st["exchange"] else feet[stance]
    T = step_time(e.cmd, e.p)  # the walk's steps (sideways ones: side_step_time)
    pend = Pendulum(mass, GRAVITY / e.omega**2, T)
    first = T if st["exchange"] else st["left"]
    yaws = [st["feet"][s][2] for s in ("left", "right")]
    heading = math.atan2(sum(map(math.sin, yaws)), sum(map(math.cos, yaws)))
    regions = capturable_regions(support, feet[stance], swing, heading, pend, first, DEFAULT_LIMITS)
    return impulse_bounds(regions, np.array(st["xi"]), heading, pend, dirs)


def engine_pushes(
    commands: Sequence[Command],
    params: EngineParams | None = None,
    cfg: SimConfig | None = None,
    phases: Sequence[str] = BENCHMARK_PHASES,
    directions: Mapping[str, float] | None = None,
    duration: float = DURATION,
    threads: int = 2,
    progress: Callable[[str], None] | None = None,
    name: str = "engine",
    pool: WorldPool | None = None,
) -> PushBenchmark:
    """The push benchmark of the engine following ``commands`` (module docstring): pushes of
    ``duration`` [s] on the torso, centred on each phase's instant, in the walk's heading frame;
    each bisection round's cases over ``threads`` worker processes (or ``pool``'s)."""
    cfg, duration, dirs = check_benchmark(cfg, duration, phases, directions)
    if pool is None:
        with WorldPool(threads) as own:
            return engine_pushes(commands, params, cfg, phases, directions, duration, threads,
                                 progress, name, own)  # fmt: skip
    sim = engine_model(cfg)
    nominal = _nominal(commands, params, cfg, sim)
    ex = nominal.engines[0].exchanges
    if len(ex) < 3:
        raise ParameterError("--velocity", commands[-1][1:], "the engine takes no steps")
    k = len(ex) // 2
    t_a, t_b = ex[k], ex[k + 1]
    at = {
        ph: t_a + (PHASES[ph][1] if PHASES[ph][0] == "single" else 0.0) * (t_b - t_a)
        for ph in phases
    }
    heading = nominal.engines[0].feet["left"][2]  # the commands' walk keeps its heading here
    n_settle = round(cfg.settle / cfg.timestep)

    def survive(batch: list[tuple[tuple[str, str], float]]) -> list[bool]:
        span = min(WALK_TIME, max(at[ph] for (ph, _), _ in batch) + duration / 2 + RECOVERY)
        n = n_settle + round(span / cfg.timestep) + 1
        extra = np.zeros((len(batch), n, sim.mj.nu))
        for b, ((ph, d), J) in enumerate(batch):
            a = heading + dirs[d]
            kk = n_settle + round((at[ph] - duration / 2) / cfg.timestep)
            add_push(extra[b], sim, kk, (J * math.cos(a), J * math.sin(a)), duration, cfg.timestep)
        walks = pool.walk(commands, span, params, cfg, worlds=len(batch), extra=extra, sim=sim)
        return [not w.fell for w in walks]

    cases = [(ph, d) for ph in phases for d in dirs]
    lo = bisect_limits(cases, survive, progress)
    limits = {d: {ph: round(lo[(ph, d)], 3) for ph in phases} for d in dirs}
    mass = total_mass(cfg.robot)
    by_phase = {ph: _bounds(nominal, at[ph], dirs, cfg.sole, mass) for ph in phases}
    starts = {ph: at[ph] - duration / 2 for ph in phases}
    return PushBenchmark(name, "engine", limits, {}, {}, by_phase, starts, duration, cfg.robot)


__all__ = ["WALK_TIME", "engine_pushes"]
