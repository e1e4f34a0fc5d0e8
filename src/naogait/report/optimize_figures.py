"""Figures of the optimisation verbs: the sensitivity ranking (thesis 7.1.2)."""

from __future__ import annotations

from matplotlib.figure import Figure

from naogait.optimize.sensitivity import Sensitivity
from naogait.report.figures import new_figure


def sensitivity_figure(res: Sensitivity) -> Figure:
    """The chapter-7 candidates ranked by the change of the mean delta_w* they cause [mm]."""
    ranking = res.ranking()
    fig = new_figure(7.0, 4.0)
    ax = fig.add_subplot(1, 1, 1)
    ax.bar([n for n, _ in ranking], [v for _, v in ranking])
    ax.set_ylabel("change of mean delta_w* [mm]")
    ax.set_title("sensitivity of the stability index (thesis 7.1.2)")
    return fig
