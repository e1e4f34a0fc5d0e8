"""Gait files (TOML): load with unit conversion and strict keys, write them back.

A file is a flat table of :class:`~naogait.gait.params.GaitParams` fields plus the metadata
keys ``name``, ``description``, ``source`` and ``units``. With ``units = "thesis"`` (the
default) lengths are in millimetres and angles in degrees, as in the thesis's tables; with
``units = "si"`` in metres and radians. Times are always seconds. A staged parameter is a
number or an inline table ``{ start = ..., cruise = ..., stop = ... }``.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import fields
from pathlib import Path
from typing import Any

from naogait.errors import ParameterError
from naogait.gait.params import ANGLE_FIELDS, LENGTH_FIELDS, STAGED_FIELDS, GaitParams, Staged

META_KEYS = ("name", "description", "source", "units")
UNITS = {"thesis": (1e-3, math.pi / 180.0), "si": (1.0, 1.0)}


def _field_names() -> tuple[str, ...]:
    return tuple(f.name for f in fields(GaitParams))


def params_from_dict(data: dict[str, Any], where: str = "gait") -> GaitParams:
    """GaitParams from a parsed table (file units); unknown keys are errors."""
    names = _field_names()
    unknown = sorted(set(data) - set(names) - set(META_KEYS))
    if unknown:
        raise ParameterError(
            unknown[0],
            data[unknown[0]],
            f"unknown key in {where}; valid keys: {', '.join(names + META_KEYS)}",
        )
    units = data.get("units", "thesis")
    if units not in UNITS:
        raise ParameterError("units", units, "must be 'thesis' (mm, deg) or 'si' (m, rad)")
    length, angle = UNITS[units]
    kwargs: dict[str, Any] = {}
    for key in names:
        if key not in data:
            continue
        value = data[key]
        scale = length if key in LENGTH_FIELDS else angle if key in ANGLE_FIELDS else 1.0
        if key in STAGED_FIELDS and isinstance(value, dict):
            extra = sorted(set(value) - {"start", "cruise", "stop"})
            missing = sorted({"start", "cruise", "stop"} - set(value))
            if extra or missing:
                raise ParameterError(key, value, "needs exactly the keys start, cruise, stop")
            value = Staged(
                *(_num(f"{key}.{s}", value[s]) * scale for s in ("start", "cruise", "stop"))
            )
        elif key in ("ns", "first_swing", "free_foot_yaw"):
            pass
        else:
            value = _num(key, value) * scale
        kwargs[key] = value
    return GaitParams(**kwargs)


def _num(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ParameterError(name, value, "must be a number")
    return float(value)


def load_gait_file(path: str | Path) -> tuple[GaitParams, dict[str, str]]:
    """Parse a gait file; returns the parameters and the metadata strings."""
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text())
    except FileNotFoundError:
        raise ParameterError("gait file", str(p), "does not exist") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError("gait file", str(p), f"is not valid TOML ({exc})") from None
    meta = {k: str(data[k]) for k in META_KEYS if k in data}
    return params_from_dict(data, where=p.name), meta


def _fmt(x: float) -> str:
    """Shortest text that reads back as the same float."""
    text = repr(float(x))
    return text if any(ch in text for ch in ".en") else text + ".0"


def dump_gait(
    params: GaitParams, name: str = "gait", description: str = "", units: str = "thesis"
) -> str:
    """TOML text of a gait, in ``units`` ("thesis": mm/deg, or "si")."""
    if units not in UNITS:
        raise ParameterError("units", units, "must be 'thesis' or 'si'")
    length, angle = UNITS[units]
    lines = [f'name = "{name}"']
    if description:
        lines.append(f'description = "{description}"')
    lines.append(
        f'units = "{units}"  # times in s; '
        + ("lengths mm, angles deg" if units == "thesis" else "lengths m, angles rad")
    )
    for f in fields(GaitParams):
        value = getattr(params, f.name)
        scale = length if f.name in LENGTH_FIELDS else angle if f.name in ANGLE_FIELDS else 1.0
        if isinstance(value, Staged):
            s = value.scaled(1.0 / scale)
            text = (
                f"{{ start = {_fmt(s.start)}, cruise = {_fmt(s.cruise)}, stop = {_fmt(s.stop)} }}"
            )
        elif f.name == "free_foot_yaw":
            text = "true" if value else "false"
        elif f.name == "first_swing":
            text = f'"{value}"'
        elif f.name == "ns":
            text = str(value)
        else:
            text = _fmt(value / scale)
        lines.append(f"{f.name} = {text}")
    return "\n".join(lines) + "\n"
