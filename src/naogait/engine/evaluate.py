"""The engine under the robustness trials: perturbed worlds with the same draws and
perturbation families as the planned walks (:mod:`naogait.robustness`), and the robustness
report of ``naogait robustness --engine`` (trials, then the push limits at the report's two
phases, :mod:`naogait.engine.pushes`)."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from naogait.engine.motion import Command
from naogait.engine.params import EngineParams
from naogait.engine.run import EngineWalk
from naogait.engine.shard import WorldPool
from naogait.robustness.perturbations import Perturbations, draw
from naogait.robustness.report import RobustnessReport, check_trials, wilson
from naogait.robustness.trials import TrialOutcome, terrain, trial_model, trial_pushes
from naogait.sim.config import SimConfig
from naogait.sim.model import sim_model

#: Trials per batch of worlds.
CHUNK = 16
#: How long each of ``robustness --engine``'s trials walks [s].
TRIAL_TIME = 10.0


@dataclass(frozen=True)
class EngineTrials:
    """Survival of perturbed engine walks: ``survived`` of ``trials``, the Wilson interval."""

    trials: int
    survived: int
    ci95: tuple[float, float]
    walks: tuple[EngineWalk, ...]

    @property
    def survival_rate(self) -> float:
        return self.survived / self.trials


def engine_trials(
    commands: Sequence[Command],
    duration: float,
    trials: int = 200,
    seed: int = 0,
    p: Perturbations | None = None,
    params: EngineParams | None = None,
    cfg: SimConfig | None = None,
    threads: int = 2,
    progress: Callable[[int, int], None] | None = None,
    pool: WorldPool | None = None,
) -> EngineTrials:
    """The engine's walk in ``trials`` perturbed worlds (the robustness families and draws;
    the latency is the engine's own), :data:`CHUNK` worlds at a time, over ``threads`` worker
    processes (:class:`~naogait.engine.shard.WorldPool`; or over ``pool``'s)."""
    check_trials(trials, seed)
    if pool is None:
        with WorldPool(threads) as own:
            return engine_trials(commands, duration, trials, seed, p, params, cfg, threads,
                                 progress, own)  # fmt: skip
    p, cfg = p or Perturbations(), cfg or SimConfig()
    reach = max(abs(v) for _, *vel, _w in commands for v in vel[:2]) * duration + 0.5
    field = None
    if p.unevenness.enabled and p.unevenness.high > 0.0:
        rows = cols = math.ceil(2 * reach / 0.02) + 1
        field = (rows, cols, reach, reach, 2.0 * p.unevenness.high, 0.0, 0.0)
    base = sim_model(cfg.servo, cfg.timestep, hfield=field, sole_name=cfg.sole, robot=cfg.robot)
    n_total = round(cfg.settle / cfg.timestep) + round(duration / cfg.timestep) + 1
    walks: list[EngineWalk] = []
    for a in range(0, trials, CHUNK):
        draws = [
            draw(p, seed, k, base.mj.nbody, duration) for k in range(a, min(a + CHUNK, trials))
        ]
        models = [
            trial_model(base, d, terrain(base, d, np.zeros(2)) if field else None) for d in draws
        ]
        extra = np.stack([trial_pushes(base, d, cfg, p, n_total) for d in draws])
        offsets = np.stack([d.calibration for d in draws])
        walks += pool.walk(
            commands, duration, params, cfg, models=models, extra=extra, offsets=offsets, sim=base
        )
        if progress:
            progress(len(walks), trials)
    ok = sum(not w.fell for w in walks)
    return EngineTrials(trials, ok, wilson(ok, trials), tuple(walks))


def engine_robustness(
    commands: Sequence[Command],
    trials: int = 200,
    seed: int = 0,
    p: Perturbations | None = None,
    params: EngineParams | None = None,
    cfg: SimConfig | None = None,
    threads: int = 2,
    pushes: bool = True,
    progress: Callable[[str], None] | None = None,
    name: str = "engine",
    duration: float = TRIAL_TIME,
) -> RobustnessReport:
    """The robustness report (:class:`~naogait.robustness.report.RobustnessReport`) of the
    engine following ``commands`` for ``duration`` [s] per trial (module docstring)."""
    from naogait.engine.pushes import engine_pushes
    from naogait.robustness.pushes import PHASES, PushLimits

    p = p or Perturbations()
    log = progress or (lambda _msg: None)
    with WorldPool(threads) as pool:  # one pool for the trials and the pushes
        r = engine_trials(
            commands, duration, trials, seed, p, params, cfg, threads,
            lambda n, total: log(f"trials: {n}/{total}"), pool,
        )  # fmt: skip
        b = None
        if pushes:
            b = engine_pushes(
                commands, params, cfg, PHASES, threads=threads, progress=progress, pool=pool
            )
    outcomes = tuple(
        TrialOutcome(k, not w.fell, w.t_fall, w.cause, w.final_pose, None)
        for k, w in enumerate(r.walks)
    )
    limits = None
    if b is not None:
        limits = PushLimits(
            {ph: {d: b.limits[d][ph] for d in b.limits} for ph in PHASES},
            dict(b.push_times),
            {ph: {d: v["N"] for d, v in b.bounds_by_phase[ph].items()} for ph in PHASES},
        )
    return RobustnessReport(name, trials, seed, p, outcomes, limits)


__all__ = ["TRIAL_TIME", "EngineTrials", "engine_robustness", "engine_trials"]
