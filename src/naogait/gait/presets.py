"""The thesis's gaits as packaged TOML presets (``naogait gait PRESET``)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from naogait.errors import ParameterError
from naogait.gait.io import load_gait_file
from naogait.gait.params import GaitParams

PRESETS = ("elementary", "oscillating", "aldebaran", "double-support", "optimized")


def preset_path(name: str) -> Path:
    """Path of a packaged preset file."""
    if name not in PRESETS:
        raise ParameterError("gait", name, f"unknown preset; valid presets: {', '.join(PRESETS)}")
    return Path(str(resources.files("naogait.gait").joinpath(f"presets/{name}.toml")))


def load_gait(spec: str) -> tuple[GaitParams, dict[str, str]]:
    """A preset name or a path to a .toml gait file -> (parameters, metadata)."""
    if spec.endswith(".toml") or "/" in spec or Path(spec).is_file():
        return load_gait_file(spec)
    return load_gait_file(preset_path(spec))
