"""The packaged gaits: the thesis's five gaits and naogait's own, as TOML presets
(``naogait gait PRESET``), and :func:`load` for a preset name or a gait/plan file."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from naogait.errors import ParameterError
from naogait.gait.io import GaitSpec, load_spec

#: The presets (the thesis's chapter 5-7 gaits first).
PRESETS = ("elementary", "oscillating", "aldebaran", "double-support", "optimized")


def preset_path(name: str) -> Path:
    """Path of a packaged preset file."""
    if name not in PRESETS:
        raise ParameterError("gait", name, f"unknown preset; valid presets: {', '.join(PRESETS)}")
    return Path(str(resources.files("naogait.gait").joinpath(f"presets/{name}.toml")))


def load(spec: str | Path) -> GaitSpec:
    """A preset name or a path to a .toml gait or plan file -> :class:`GaitSpec`."""
    text = str(spec)
    if text in PRESETS:
        return load_spec(preset_path(text))
    if text.endswith(".toml") or "/" in text or Path(text).exists():
        return load_spec(text)
    raise ParameterError("gait", text, f"unknown preset; valid presets: {', '.join(PRESETS)}")
