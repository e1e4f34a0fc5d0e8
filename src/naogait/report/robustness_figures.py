"""Robustness figures: survival with its confidence interval, and push limits per direction."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from naogait.report.figures import new_figure
from naogait.robustness.pushes import DIRECTIONS, PHASES
from naogait.robustness.report import RobustnessReport


def robustness_figure(reports: list[RobustnessReport]) -> Figure:
    """Survival rate (95 % Wilson interval) per gait, and — when the push limits were searched —
    the push limits on a polar plot with the LIPM's capturability bound at mid single support
    (dotted, naogait.pushes)."""
    pushes = any(r.pushes is not None for r in reports)
    fig = new_figure(12.0 if pushes else 2.5 + 1.2 * len(reports), 4.5 if pushes else 3.5)
    ax = fig.add_subplot(1, 2 if pushes else 1, 1)
    x = np.arange(len(reports))
    rates = np.array([r.survival_rate for r in reports])
    ci = np.array([r.survival_ci95 for r in reports]).reshape(-1, 2)
    ax.bar(x, rates * 100, color="C0")
    low, high = np.maximum(rates - ci[:, 0], 0.0), np.maximum(ci[:, 1] - rates, 0.0)
    ax.errorbar(x, rates * 100, yerr=[low * 100, high * 100],
                fmt="none", ecolor="k", capsize=4)  # fmt: skip
    ax.set_xticks(x, [r.name for r in reports], fontsize=8)
    ax.set_ylim(0, 105)
    ax.set_ylabel("survival [%] (95 % CI)")
    ax.set_title(f"perturbed trials ({reports[0].trials} per gait)" if reports else "", fontsize=9)
    if not pushes:  # no push search (--no-pushes): no empty polar plot
        return fig
    ax = fig.add_subplot(1, 2, 2, projection="polar")
    angles = np.array([*list(DIRECTIONS.values()), 0.0])
    for k, r in enumerate(reports):
        if r.pushes is None:
            continue
        for ph, ls in zip(PHASES, ("-", "--"), strict=True):
            v = [r.pushes.limits[ph][d] for d in DIRECTIONS]
            ax.plot(
                angles, [*v, v[0]], ls, color=f"C{k}", label=f"{r.name} ({ph.replace('_', ' ')})"
            )
        if r.pushes.bounds is not None:  # the LIPM's bound, any number of steps, mid single
            w = [r.pushes.bounds["single_support"][d] for d in DIRECTIONS]
            ax.plot(angles, [*w, w[0]], ":", color=f"C{k}", lw=1, label=f"{r.name} LIPM bound")
    ax.set_theta_zero_location("N")  # type: ignore[attr-defined]
    ax.set_title("largest survived push [N s] (0 deg = forward, left to the left)", fontsize=9)
    ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(1.0, 0.0))
    return fig
