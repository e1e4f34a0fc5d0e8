"""Matplotlib helpers shared by every figure of naogait (headless Agg backend)."""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from naogait.files import write_atomic_bytes


def new_figure(width: float = 12.0, height: float = 8.0) -> Figure:
    """An empty figure of ``width`` x ``height`` inches at 100 dpi, constrained layout."""
    return plt.figure(figsize=(width, height), dpi=100, constrained_layout=True)


def save(fig: Figure, path: str | Path) -> Path:
    """Write a figure as PNG atomically and close it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return write_atomic_bytes(path, buf.getvalue())


def png_bytes(fig: Figure) -> bytes:
    """A figure as PNG bytes (closed afterwards), for embedding in reports."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()
