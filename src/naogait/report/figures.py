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


#: Colours of an embedded figure's palette: line plots keep their look at about a quarter
#: of the full-colour PNG's size (measured 110 -> 27 KB for a 1300 x 400 figure).
PALETTE_COLOURS = 64


def png_bytes(fig: Figure, dpi: float = 100.0, colours: int = PALETTE_COLOURS) -> bytes:
    """A figure as PNG bytes (closed afterwards), for embedding in reports: a palette image
    of ``colours`` colours at ``dpi``."""
    from PIL import Image

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    img = Image.open(io.BytesIO(buf.getvalue())).convert("RGB")
    out = io.BytesIO()
    img.quantize(colours, method=Image.Quantize.FASTOCTREE).save(out, format="PNG", optimize=True)
    return out.getvalue()


def img_tag(
    fig: Figure, alt: str = "figure", dpi: float = 100.0, colours: int = PALETTE_COLOURS
) -> str:
    """An ``<img>`` with the figure embedded (a palette PNG, base64)."""
    import base64
    import html

    data = base64.b64encode(png_bytes(fig, dpi, colours)).decode()
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}"/>'
