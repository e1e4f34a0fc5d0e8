"""The verdict a report opens with: per criterion which gait wins, by how much, and whether
the lead is beyond the trials' confidence intervals.

Criteria (the issue's: stability by the physical ZMP, survival, the weakest push, energy,
speed), each from the comparison's rows (:func:`naogait.report.compare.table`). Walks that fell
are not ranked on their simulated figures. Survival carries its 95 % Wilson interval: a lead
whose intervals overlap is said to be within the trials' uncertainty. The other figures come
from one deterministic simulation (no interval; the push limits' bisection resolves 0.05 N s).
"""

from __future__ import annotations

import html
from dataclasses import dataclass

from naogait.report.columns import Row, pair_mean

#: key of the rows (R/L pairs by their stem), label, better, unit, digits.
CRITERIA: tuple[tuple[str, str, str, str, int], ...] = (
    ("delta_w_sim", "stability: δw* of the contact ZMP (physical)", "min", "mm", 1),
    ("survival_rate", "survival under perturbations", "max", "%", 0),
    ("weakest_push", "weakest of the four push limits", "max", "N s", 2),
    ("energy_per_m_j", "energy per metre walked", "min", "J/m", 0),
    ("speed_m_s", "speed", "max", "m/s", 3),
)


@dataclass(frozen=True)
class Pick:
    """The winner of one criterion: ``best`` with ``value``, ``runner_up`` with ``next_value``
    (same ``unit``), the lead in percent of the runner-up's value (0 when that is 0), and for
    survival its 95 % interval and whether it overlaps the runner-up's (None: no interval)."""

    label: str
    unit: str
    digits: int
    best: str
    value: float
    runner_up: str
    next_value: float
    lead_percent: float
    overlap: bool | None
    ci: tuple[float, float] | None

    def lead(self) -> str:
        """The lead in the criterion's unit (survival: percentage points), and relative to
        the runner-up's figure where that means something."""
        d, diff = self.digits, abs(self.value - self.next_value)
        if self.unit == "%":
            return f"{diff:.{d}f} points"
        rel = f" ({abs(self.lead_percent):.0f} %)" if self.next_value else ""
        return f"{diff:.{d}f} {self.unit}{rel}"

    def sentence(self) -> str:
        d = self.digits
        ci = f" (95 % CI {self.ci[0]:.{d}f}-{self.ci[1]:.{d}f})" if self.ci else ""
        sure = ", within the trials' uncertainty" if self.overlap else ""
        return (
            f"{self.label}: {self.best}, {self.value:.{d}f} {self.unit}{ci}; "
            f"{self.lead()} ahead of {self.runner_up} ({self.next_value:.{d}f}){sure}"
        )


def value(r: Row, key: str) -> float | None:
    """A row's figure for a criterion (None when it has none or fell)."""
    if r.get("fell"):
        return None
    if f"{key}_R_mm" in r:
        return pair_mean(r, key)
    if key == "weakest_push":
        pushes = [r.get(f"max_push_{d}_Ns") for d in ("forward", "backward", "left", "right")]
        return None if None in pushes else min(float(p) for p in pushes)  # type: ignore[arg-type]
    v = r.get(key)
    if v is None:
        return None
    return 100.0 * float(v) if key == "survival_rate" else float(v)  # type: ignore[arg-type]


def picks(rows: list[Row]) -> list[Pick]:
    """The winner of every criterion that two gaits or more have a figure for."""
    out = []
    by_name = {str(r["gait"]): r for r in rows}
    for key, label, better, unit, digits in CRITERIA:
        vals = {n: v for n, r in by_name.items() if (v := value(r, key)) is not None}
        if len(vals) < 2:
            continue
        order = sorted(vals, key=lambda n: vals[n], reverse=better == "max")
        best, second = order[0], order[1]
        lead = 100.0 * (vals[best] - vals[second]) / abs(vals[second]) if vals[second] else 0.0
        ci = overlap = None
        if key == "survival_rate":
            lo_b, hi_b = (100 * float(x) for x in by_name[best]["survival_ci95"])  # type: ignore[attr-defined]
            _, hi_s = (100 * float(x) for x in by_name[second]["survival_ci95"])  # type: ignore[attr-defined]
            ci, overlap = (lo_b, hi_b), lo_b <= hi_s
        out.append(
            Pick(label, unit, digits, best, vals[best], second, vals[second], lead, overlap, ci)
        )
    return out


def verdict(rows: list[Row]) -> str:
    """The verdict as one paragraph of text (also in ``compare``'s output and table.json)."""
    p = picks(rows)
    return ("Verdict — " + "; ".join(x.sentence() for x in p) + ".") if p else ""


def verdict_html(rows: list[Row]) -> str:
    """The verdict as the report's first table: criterion, winner, figure, lead."""
    p = picks(rows)
    if not p:
        return ""
    wins: dict[str, int] = {}
    for x in p:
        wins[x.best] = wins.get(x.best, 0) + 1
    top = max(wins, key=lambda n: wins[n])
    head = (
        f"<p><strong>{html.escape(top)}</strong> wins {wins[top]} of {len(p)} criteria.</p>"
        if len(rows) > 1
        else ""
    )
    body = "".join(
        f"<tr><td>{html.escape(x.label)}</td><td><strong>{html.escape(x.best)}</strong></td>"
        f"<td>{x.value:.{x.digits}f} {html.escape(x.unit)}"
        + (f" (95 % CI {x.ci[0]:.0f}-{x.ci[1]:.0f})" if x.ci else "")
        + f"</td><td>{html.escape(x.runner_up)}, {x.next_value:.{x.digits}f}</td>"
        f"<td>{html.escape(x.lead())}" + (", intervals overlap" if x.overlap else "") + "</td></tr>"
        for x in p
    )
    return (
        head + '<table class="naogait-table verdict"><thead><tr><th>criterion</th><th>best</th>'
        "<th>its figure</th><th>next best</th><th>lead</th></tr></thead>"
        f"<tbody>{body}</tbody></table>"
    )


__all__ = ["CRITERIA", "Pick", "picks", "value", "verdict", "verdict_html"]
