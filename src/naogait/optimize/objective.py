"""Simulated stability of gait parameter sets, in parallel batches (the optimiser's objective).

A walk's objective is the thesis's delta_w* (7.4) of its simulated contact ZMP, averaged over
the two feet, in millimetres. A walk that falls, or cannot be generated, is charged a penalty
of 1000 mm plus 100 mm per second of walk it did not complete, so that it always ranks below
every walk that stays up.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields

from naogait.errors import NaogaitError, ParameterError
from naogait.gait import units as u
from naogait.gait.params import GaitParams, Staged, with_cruise
from naogait.pipeline import Prepared, prepare
from naogait.sim.config import SimConfig
from naogait.sim.playback import simulate_batch
from naogait.stability.sources import sim_stability

PENALTY_MM = 1000.0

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
    (:func:`naogait.gait.params.with_cruise`)."""
    if name not in TUNABLE:
        raise ParameterError("params", name, f"valid parameters: {', '.join(TUNABLE)}")
    si = u.from_units(name, value, "thesis")
    old = getattr(p, name)
    if not isinstance(old, Staged):
        return p.replace(**{name: si})
    return p.replace(**{name: with_cruise(name, old, si)})


@dataclass(frozen=True)
class Evaluation:
    """Objective [mm], delta_w* per foot [mm], whether the walk fell, a note on failures."""

    objective: float
    delta_w_right: float
    delta_w_left: float
    fell: bool
    note: str = ""


def score(
    params: Sequence[GaitParams], threads: int = 2, cfg: SimConfig | None = None
) -> list[Evaluation]:
    """Simulate the gaits in parallel batches and score them (see the module docstring)."""
    out: list[Evaluation | None] = [None] * len(params)
    jobs: list[Prepared] = []
    idx: list[int] = []
    for k, p in enumerate(params):
        try:
            jobs.append(prepare(p))
            idx.append(k)
        except NaogaitError as exc:
            out[k] = Evaluation(PENALTY_MM * 2, 0.0, 0.0, True, str(exc))
    results = simulate_batch([j.joints for j in jobs], cfg, threads=threads) if jobs else []
    for k, g, r in zip(idx, jobs, results, strict=True):
        rep = sim_stability(r, g.trajectory)
        right, left = rep.delta_w["right"] * 1e3, rep.delta_w["left"] * 1e3
        if r.fell:
            lost = g.spec.plan.duration - r.t_fall
            out[k] = Evaluation(
                PENALTY_MM + 100.0 * lost, right, left, True, f"fell at {r.t_fall:.2f} s"
            )
        else:
            out[k] = Evaluation(0.5 * (right + left), right, left, False)
    return [e for e in out if e is not None]
