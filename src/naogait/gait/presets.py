"""Load a gait by name or path: a packaged preset (:mod:`naogait.gait.registry`) or a TOML gait
or plan file (:mod:`naogait.gait.io`)."""

from __future__ import annotations

from pathlib import Path

from naogait.errors import ParameterError
from naogait.gait.io import GaitSpec, load_spec
from naogait.gait.registry import PRESETS, preset_path

__all__ = ["PRESETS", "load", "preset_path"]


def load(spec: str | Path) -> GaitSpec:
    """A preset name or a path to a .toml gait or plan file -> :class:`GaitSpec`."""
    text = str(spec)
    if text in PRESETS:
        return load_spec(preset_path(text))
    if text.endswith(".toml") or "/" in text or Path(text).exists():
        return load_spec(text)
    raise ParameterError("gait", text, f"unknown preset; valid presets: {', '.join(PRESETS)}")
