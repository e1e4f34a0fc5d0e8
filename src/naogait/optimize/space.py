"""The search space: which gait parameters an optimiser varies and their default bounds.

Every numeric gait parameter may be searched (:data:`naogait.optimize.objective.TUNABLE`);
these have default bounds, in the thesis's units (mm, deg, s), chosen to hold gaits the Nao
can walk (docs/optimization.md, "Search space"):

| parameter | bounds | why |
|---|---|---|
| ``T2`` | 0.25 - 0.6 s | the step time (T1, T3 scale with it): NAOqi walks 0.3-0.6-s steps |
| ``Td`` | 0 - 0.12 s | double support; at most 0.12 s leaves a 0.13-s swing at T2 = 0.25 s |
| ``dx_p`` | 20 - 80 mm | the forward step; 80 mm is NAOqi's max_step_x |
| ``z_pini`` | 250 - 290 mm | pelvis height: 290 mm nearly stretches the legs, 250 mm crouches |
| ``dy_p`` | 10 - 60 mm | lateral sway (cruise, end to end) |
| ``dz_p`` | -3 - 3 mm | pelvis bob |
| ``dy_f`` | 0 - 8 mm | swing foot's outward excursion |
| ``dz_f`` | 10 - 30 mm | foot lift |
| ``dlambda_p`` | -4 - 4 deg | pelvis roll oscillation |
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Final

from naogait.errors import ParameterError

DEFAULT_BOUNDS: Final[dict[str, tuple[float, float]]] = {
    "T2": (0.25, 0.6),
    "Td": (0.0, 0.12),
    "dx_p": (20.0, 80.0),
    "z_pini": (250.0, 290.0),
    "dy_p": (10.0, 60.0),
    "dz_p": (-3.0, 3.0),
    "dy_f": (0.0, 8.0),
    "dz_f": (10.0, 30.0),
    "dlambda_p": (-4.0, 4.0),
}
#: The default variables of a speed / stability / efficiency search.
SPEED_SEARCH: Final = ("T2", "Td", "dx_p", "z_pini", "dy_p", "dz_f")


def bounds_for(
    names: Sequence[str], given: Sequence[tuple[float, float]] | None = None
) -> list[tuple[float, float]]:
    """Bounds per variable: ``given`` (validated), or the defaults (a one-line error naming a
    variable that has none)."""
    if given is None:
        missing = [n for n in names if n not in DEFAULT_BOUNDS]
        if missing:
            raise ParameterError(
                "--bounds",
                missing[0],
                f"has no default bounds (defaults: {', '.join(DEFAULT_BOUNDS)})",
            )
        return [DEFAULT_BOUNDS[n] for n in names]
    if len(given) != len(names):
        raise ParameterError(
            "--bounds", list(given), f"needs one (low, high) per parameter ({len(names)})"
        )
    for n, (lo, hi) in zip(names, given, strict=True):
        if not (lo == lo and hi == hi and abs(lo) < float("inf") and abs(hi) < float("inf")):
            raise ParameterError(f"--bounds[{n}]", (lo, hi), "needs finite numbers")
        if not lo < hi:
            raise ParameterError(
                f"--bounds[{n}]", (lo, hi), "is empty or inverted: needs low < high"
            )
    return list(given)


__all__ = ["DEFAULT_BOUNDS", "SPEED_SEARCH", "bounds_for"]
