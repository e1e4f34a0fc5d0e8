"""The push benchmark's figure: per phase, the measured limits per direction on a polar plot,
with the capturability bounds of the same instant (0 steps, 1 step, any number of steps)."""

from __future__ import annotations

import textwrap

import numpy as np
from matplotlib.figure import Figure

from naogait.pushes.benchmark import DIRECTIONS
from naogait.pushes.result import PushBenchmark
from naogait.report.figures import new_figure


def push_figure(b: PushBenchmark) -> Figure:
    """One polar plot per phase: the largest survived push [N s] per direction (0 deg =
    forward, 90 deg = left), and the LIPM bounds for 0, 1 and any number of steps."""
    phases = b.phases
    fig = new_figure(3.6 * len(phases), 4.2)
    dirs = [d for d in DIRECTIONS if d in b.limits]
    angles = np.array([*[DIRECTIONS[d] for d in dirs], DIRECTIONS[dirs[0]]])
    top = max(
        [b.limits[d][ph] for d in dirs for ph in phases]
        + [b.bounds_by_phase[ph][d]["N"] for d in dirs for ph in phases if b.bounds_by_phase]
    )
    for k, ph in enumerate(phases):
        ax = fig.add_subplot(1, len(phases), k + 1, projection="polar")
        v = [b.limits[d][ph] for d in dirs]
        ax.plot(angles, [*v, v[0]], "o-", color="C0", label="measured")
        if b.bounds_by_phase:
            for n, ls, color in (("0", ":", "C3"), ("1", "--", "C1"), ("N", "-.", "C2")):
                w = [b.bounds_by_phase[ph][d][n] for d in dirs]
                label = {"0": "0 steps", "1": "1 step", "N": "any steps"}[n]
                ax.plot(angles, [*w, w[0]], ls, color=color, label=f"LIPM, {label}")
        ax.set_theta_zero_location("N")  # type: ignore[attr-defined]
        ax.set_ylim(0, 1.05 * top)
        ax.set_title(ph.replace("_", " "), fontsize=9)
        if k == len(phases) - 1:
            ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(1.0, 0.0))
    title = f"{b.gait} ({b.run}): largest survived push [N s], {b.duration:g}-s pushes"
    width = 30 + 25 * (len(phases) - 1)  # characters that fit above the plots
    fig.suptitle(textwrap.fill(title, width), fontsize=10)
    return fig


__all__ = ["push_figure"]
