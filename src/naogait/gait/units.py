"""The units of gait parameters: SI inside, the thesis's millimetres and degrees at the edges.

Gait files (``units = "thesis"``, the default) and reports give lengths in mm and angles in
degrees, as the thesis's tables do; times are always seconds. This module is the one table of
which parameter is which quantity, and the one way to convert and print them.
"""

from __future__ import annotations

import math
from typing import Final, Literal

from naogait.errors import ParameterError

Units = Literal["thesis", "si"]
UNIT_SYSTEMS: Final[tuple[Units, ...]] = ("thesis", "si")

#: Lengths [m] and angles [rad] among the gait parameters and plan fields.
LENGTH_FIELDS: Final = frozenset(
    {
        "x_pini",
        "y_pini",
        "z_pini",
        "dx_p",
        "dy_p",
        "dz_p",
        "y_fini",
        "dy_f",
        "dz_f",
        "x",
        "y",
        "lift",
    }
)
ANGLE_FIELDS: Final = frozenset(
    {
        "lambda_pini",
        "mu_pini",
        "nu_pini",
        "dlambda_p",
        "dmu_p",
        "dnu_p",
        "dlambda_f",
        "dmu_f",
        "dnu_f",
        "yaw",
        "slope",
        "direction",
    }
)
TIME_FIELDS: Final = frozenset(
    {"T1", "T2", "T3", "Td", "T_before", "T_after", "duration", "double_support"}
)


def _check(units: str) -> None:
    if units not in UNIT_SYSTEMS:
        raise ParameterError("units", units, "must be 'thesis' (mm, deg) or 'si' (m, rad)")


def scale(name: str, units: str = "thesis") -> float:
    """SI value of one unit of parameter ``name`` in ``units`` (1e-3 for a length in thesis
    units, pi/180 for an angle, 1 for times, counts and SI)."""
    _check(units)
    if units == "si":
        return 1.0
    if name in LENGTH_FIELDS:
        return 1e-3
    if name in ANGLE_FIELDS:
        return math.pi / 180.0
    return 1.0


def symbol(name: str, units: str = "thesis") -> str:
    """Unit symbol of a parameter in ``units``: mm/deg/s (thesis) or m/rad/s (SI), or ''."""
    _check(units)
    if name in LENGTH_FIELDS:
        return "mm" if units == "thesis" else "m"
    if name in ANGLE_FIELDS:
        return "deg" if units == "thesis" else "rad"
    if name in TIME_FIELDS:
        return "s"
    return ""


def to_units(name: str, si_value: float, units: str = "thesis") -> float:
    """An SI value expressed in ``units``."""
    return float(si_value) / scale(name, units)


def from_units(name: str, value: float, units: str = "thesis") -> float:
    """A value in ``units`` converted to SI."""
    return float(value) * scale(name, units)


def show(name: str, si_value: float, units: str = "thesis") -> str:
    """``"38.5 mm"``: an SI value printed in ``units`` with its symbol (6 significant digits)."""
    v = to_units(name, si_value, units)
    sym = symbol(name, units)
    return f"{v:.6g} {sym}".rstrip()


def show_both(name: str, si_value: float) -> str:
    """``"45 mm (0.045 m)"``: thesis units, then SI when they differ."""
    a, b = show(name, si_value, "thesis"), show(name, si_value, "si")
    return a if a == b else f"{a} ({b})"
