"""Sensitivity of the stability index to the chapter-7 candidates (thesis 7.1.2).

Each candidate is moved alone to -step and +step around the base gait, and every pair
together (++ and --); the walks are simulated in parallel and the candidates ranked by the
spread of delta_w* they cause (their one-at-a-time range; pairs show interactions).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from naogait.gait import units as u
from naogait.gait.params import GaitParams
from naogait.optimize.objective import CANDIDATES, Evaluation, score, with_variable
from naogait.sim.config import SimConfig

#: Lower limits of the non-negative candidates [mm]: a step below them is clipped.
LOWER = {"dy_p": 0.0, "dy_f": 0.0, "dz_f": 1.0}

#: Default steps [mm or deg].
DEFAULT_STEPS = {"dy_p": 5.0, "dz_p": 1.5, "dy_f": 3.0, "dz_f": 4.0, "dlambda_p": 2.0}


@dataclass(frozen=True)
class Sensitivity:
    """base evaluation; per candidate (minus, plus) evaluations and effect [mm]; pairs."""

    base: Evaluation
    single: dict[str, tuple[Evaluation, Evaluation]]
    effect: dict[str, float]
    pairs: dict[tuple[str, str], tuple[Evaluation, Evaluation]]

    def ranking(self) -> list[tuple[str, float]]:
        return sorted(self.effect.items(), key=lambda kv: -kv[1])


def _moved(p: GaitParams, name: str, sign: int, steps: dict[str, float]) -> GaitParams:
    value = _cruise(p, name) + sign * steps[name]
    return with_variable(p, name, max(value, LOWER.get(name, -np.inf)))


def _cruise(p: GaitParams, name: str) -> float:
    return u.to_units(name, getattr(p, name).cruise, "thesis")


def sensitivity(
    base: GaitParams,
    steps: dict[str, float] | None = None,
    threads: int = 2,
    pairs: bool = True,
    cfg: SimConfig | None = None,
) -> Sensitivity:
    steps = steps or DEFAULT_STEPS
    gaits: list[GaitParams] = [base]
    keys: list[tuple[str, ...]] = [("base",)]
    for name in CANDIDATES:
        for sign in (-1, 1):
            gaits.append(_moved(base, name, sign, steps))
            keys.append((name, str(sign)))
    if pairs:
        for a, b in combinations(CANDIDATES, 2):
            for sign in (-1, 1):
                gaits.append(_moved(_moved(base, a, sign, steps), b, sign, steps))
                keys.append((a, b, str(sign)))
    evals = dict(zip(keys, score(gaits, threads, cfg), strict=True))
    single = {n: (evals[(n, "-1")], evals[(n, "1")]) for n in CANDIDATES}
    effect = {n: abs(single[n][1].objective - single[n][0].objective) for n in CANDIDATES}
    pair_map = (
        {(a, b): (evals[(a, b, "-1")], evals[(a, b, "1")]) for a, b in combinations(CANDIDATES, 2)}
        if pairs
        else {}
    )
    return Sensitivity(evals[("base",)], single, effect, pair_map)
