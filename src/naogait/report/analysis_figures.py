"""The figure of a real-robot recording's analysis (``naogait analyze --plot``)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from naogait.export.analyze import Analysis
from naogait.report.figures import new_figure
from naogait.sim.result import SimResult


def analysis_figure(res: Analysis, sim: SimResult | None = None) -> Figure:
    """The recorded FSR ZMP path (beside the simulated one of the played gait) and delta_k*
    per step."""
    fig = new_figure(12.0, 8.0)
    ax = fig.add_subplot(2, 1, 1)
    ax.plot(res.zmp[:, 0] * 1e3, res.zmp[:, 1] * 1e3, label="recorded ZMP (FSR)")
    if sim is not None:
        ax.plot(sim.zmp_fsr[:, 0] * 1e3, sim.zmp_fsr[:, 1] * 1e3, label="simulated (FSR)")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.legend()
    ax.set_aspect("equal", adjustable="datalim")
    ax = fig.add_subplot(2, 1, 2)
    dk = [s.delta_k * 1e3 for s in res.stability.steps]
    ax.bar(np.arange(len(dk)), dk)
    ax.set_xlabel("step")
    ax.set_ylabel("delta_k* [mm]")
    return fig
