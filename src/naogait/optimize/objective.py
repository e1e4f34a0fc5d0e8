"""Simulated stability of gait parameter sets, in parallel batches (the optimiser's objective).

By default a walk's objective is the thesis's delta_w* (7.4) of its simulated contact ZMP,
averaged over the two feet, in millimetres; ``robust`` averages it over fixed perturbed trials
(:mod:`naogait.optimize.objectives` lists every objective). A walk that falls is charged a
penalty of 1000 mm plus 100 mm per second of walk it did not complete, one that cannot be
generated 2000 mm, so that they always rank below every walk that stays up.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields

from naogait.errors import ParameterError
from naogait.gait import units as u
from naogait.gait.params import GaitParams, Staged, with_cruise
from naogait.optimize.measure import PENALTY_MM, Metrics, TrialSet, measure
from naogait.optimize.objectives import OBJECTIVES, Objective, objectives
from naogait.sim.config import SimConfig

__all__ = ["CANDIDATES", "OBJECTIVES", "PENALTY_MM", "TUNABLE", "Evaluation", "score"]

#: The chapter-7 candidate variables (thesis 7.1.2) [mm or deg, as in the thesis's tables].
CANDIDATES = ("dy_p", "dz_p", "dy_f", "dz_f", "dlambda_p")


#: Every gait parameter an optimiser may vary (numeric fields of GaitParams).
TUNABLE = tuple(
    f.name for f in fields(GaitParams) if f.name not in ("ns", "first_swing", "free_foot_yaw")
)


def check_names(names: Sequence[str]) -> tuple[str, ...]:
    """Validate optimisation variables: known, tunable, each once."""
    for n in names:
        if n not in TUNABLE:
            raise ParameterError("--params", n, f"valid parameters: {', '.join(TUNABLE)}")
    dup = sorted({n for n in names if list(names).count(n) > 1})
    if dup:
        raise ParameterError("--params", dup[0], "is given more than once")
    if not names:
        raise ParameterError("--params", "", "name at least one parameter")
    return tuple(names)


def with_variable(p: GaitParams, name: str, value: float) -> GaitParams:
    """Set a parameter, given in thesis units (mm, deg, s). A staged parameter gets ``value``
    as its cruise value and keeps the proportion of its start/stop values
    (:func:`naogait.gait.params.with_cruise`); ``T2`` (the step time) scales ``T1`` and ``T3``
    with it, so that the start and stop steps keep their proportion to the cruise."""
    if name not in TUNABLE:
        raise ParameterError("params", name, f"valid parameters: {', '.join(TUNABLE)}")
    si = u.from_units(name, value, "thesis")
    old = getattr(p, name)
    if name == "T2" and old > 0.0:
        k = si / old
        return p.replace(T1=p.T1 * k, T2=si, T3=p.T3 * k)
    if not isinstance(old, Staged):
        return p.replace(**{name: si})
    return p.replace(**{name: with_cruise(name, old, si)})


@dataclass(frozen=True)
class Evaluation:
    """One point's ``objective`` (the loss minimised, :mod:`naogait.optimize.objectives`; for
    the default ``delta_w`` the mean delta_w* [mm]), whether the walk ``fell``, a ``note`` on
    failures, and every measurement (``metrics``)."""

    objective: float
    fell: bool
    metrics: Metrics
    note: str = ""

    @property
    def delta_w_right(self) -> float:
        """delta_w* of the right foot [mm]."""
        return self.metrics.delta_w_right_mm

    @property
    def delta_w_left(self) -> float:
        """delta_w* of the left foot [mm]."""
        return self.metrics.delta_w_left_mm


def evaluation(m: Metrics, objective: Objective) -> Evaluation:
    """The evaluation of measured metrics under one objective."""
    note = m.note or (f"fell at {m.t_fall_s:.2f} s" if m.fell else "")
    return Evaluation(objective.loss(m), m.fell or bool(m.note), m, note)


def score(
    params: Sequence[GaitParams],
    threads: int = 2,
    cfg: SimConfig | None = None,
    objective: str = "delta_w",
    trials: TrialSet | None = None,
) -> list[Evaluation]:
    """Simulate the gaits in parallel batches and score them under ``objective`` (perturbed
    ``trials`` for the objectives that need them, :data:`OBJECTIVES`)."""
    (obj,) = objectives([objective])
    if obj.needs_trials and trials is None:
        trials = TrialSet()
    return [
        evaluation(m, obj)
        for m in measure(params, cfg, threads, trials if obj.needs_trials else None)
    ]
