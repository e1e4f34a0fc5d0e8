"""How robust a walk is: survival over perturbed trials (with a Wilson confidence interval),
push limits, delta_w* of the surviving trials, failures by cause (``naogait robustness``)."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from naogait.errors import ParameterError, ProblemSizeError, expect
from naogait.pipeline import Prepared
from naogait.robustness.perturbations import Perturbations
from naogait.robustness.pushes import PushLimits, push_limits
from naogait.robustness.store import TrialStore, trial_context
from naogait.robustness.trials import CHUNK, TrialOutcome, run_trials
from naogait.sim.config import SimConfig

MAX_TRIALS = 100_000


def wilson(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (95 % by default)."""
    if n <= 0:
        return (0.0, 1.0)
    p = successes / n
    d = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, centre - half), min(1.0, centre + half))


@dataclass(frozen=True)
class RobustnessReport:
    """Trials, seed, the perturbations used, every trial's outcome, and the push limits (None
    when not measured)."""

    name: str
    trials: int
    seed: int
    perturbations: Perturbations
    outcomes: tuple[TrialOutcome, ...]
    pushes: PushLimits | None

    @property
    def survived(self) -> int:
        return sum(o.survived for o in self.outcomes)

    @property
    def survival_rate(self) -> float:
        return self.survived / max(self.trials, 1)

    @property
    def survival_ci95(self) -> tuple[float, float]:
        return wilson(self.survived, self.trials)

    def delta_w_mm(self) -> dict[str, dict[str, float] | None]:
        """Median and 90th percentile of delta_w* [mm] per foot over the surviving trials."""
        dws = [o.delta_w for o in self.outcomes if o.survived and o.delta_w]
        if not dws:
            return {"median": None, "p90": None}
        out: dict[str, dict[str, float] | None] = {}
        for name, q in (("median", 50), ("p90", 90)):
            out[name] = {
                side: float(np.percentile([d[side] for d in dws], q) * 1e3)
                for side in ("right", "left")
            }
        return out

    def failures(self) -> dict[str, int]:
        return dict(sorted(Counter(o.cause for o in self.outcomes if not o.survived).items()))

    def summary(self) -> dict[str, object]:
        """The JSON of ``naogait robustness``."""
        info: dict[str, object] = {
            "gait": self.name,
            "trials": self.trials,
            "seed": self.seed,
            "survival_rate": self.survival_rate,
            "survival_ci95": list(self.survival_ci95),
            "delta_w_mm": self.delta_w_mm(),
            "failures": self.failures(),
            "perturbations": self.perturbations.table(),
        }
        if self.pushes is not None:
            info["max_push_Ns"] = self.pushes.worst()
            info["max_push_by_phase_Ns"] = self.pushes.limits
            info["push_times_s"] = self.pushes.push_times
        return info


def check_trials(trials: int, seed: int) -> None:
    """A number of trials in 1..MAX_TRIALS and a seed in 0..2^32-1, or a ParameterError."""
    if isinstance(trials, bool) or not isinstance(trials, int) or trials < 1:
        raise ParameterError("--trials", trials, "must be an integer >= 1")
    if trials > MAX_TRIALS:
        raise ProblemSizeError("--trials", trials, MAX_TRIALS, f"at most {MAX_TRIALS} trials")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**32:
        raise ParameterError("--seed", seed, "must be an integer in 0..2^32-1")


def robustness(
    g: Prepared,
    trials: int = 200,
    seed: int = 0,
    p: Perturbations | None = None,
    cfg: SimConfig | None = None,
    threads: int = 2,
    pushes: bool = True,
    progress: Callable[[str], None] | None = None,
    keep: Path | None = None,
) -> RobustnessReport:
    """Perturbed trials and push limits of a prepared walk. With ``keep`` (a JSON-lines file,
    :mod:`naogait.robustness.store`), every finished chunk of trials is kept there as it
    finishes, and the trials a previous run with the same settings finished are not run
    again."""
    expect(g, Prepared, "gait")
    check_trials(trials, seed)
    p = p or Perturbations()
    cfg = cfg or SimConfig()
    log = progress or (lambda _msg: None)
    store = None
    if keep is not None:
        walk = repr((g.spec.plan, g.spec.generator, g.spec.lipm, g.joints.t[-1]))
        store = TrialStore(keep, trial_context(walk, seed, p, cfg))
    try:
        outs = _trials(g, trials, seed, p, cfg, threads, log, store)
    finally:
        if store is not None:
            store.close()
    limits = push_limits(g, cfg, threads, log) if pushes else None
    return RobustnessReport(g.name, trials, seed, p, tuple(outs), limits)


def _trials(
    g: Prepared,
    trials: int,
    seed: int,
    p: Perturbations,
    cfg: SimConfig,
    threads: int,
    log: Callable[[str], None],
    store: TrialStore | None,
) -> list[TrialOutcome]:
    done = dict(store.done) if store is not None else {}
    todo = [k for k in range(trials) if k not in done]
    if done:
        log(f"{g.name}: {trials - len(todo)}/{trials} perturbed trials kept from a previous run")
    size = CHUNK * max(1, threads)
    for a in range(0, len(todo), size):
        part = run_trials(g.joints, g.trajectory, p, seed, todo[a : a + size], cfg, threads)
        if store is not None:
            store.add(part)
        done.update((o.trial, o) for o in part)
        log(f"{g.name}: {len(done)}/{trials} perturbed trials")
    return [done[k] for k in range(trials)]
