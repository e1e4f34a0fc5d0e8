"""The verdict: the winner per criterion with its lead, survival's intervals compared, walks
that fell not ranked, one criterion skipped when fewer than two gaits have it. Exact."""

from __future__ import annotations

import pytest

from naogait.report.verdict import picks, verdict, verdict_html


def _row(name: str, dw: float, survival: float, ci: tuple[float, float], **kw: object) -> dict:  # type: ignore[type-arg]
    r = {"gait": name, "fell": False, "delta_w_sim_R_mm": dw, "delta_w_sim_L_mm": dw + 2,
         "survival_rate": survival, "survival_ci95": ci, "energy_per_m_j": 100.0,
         "speed_m_s": 0.1}  # fmt: skip
    return r | kw


def test_winners_leads_and_intervals() -> None:
    rows = [
        _row("a", 40.0, 0.9, (0.8, 0.95), speed_m_s=0.2),
        _row("b", 50.0, 0.6, (0.5, 0.7), energy_per_m_j=80.0),
        _row("c", 45.0, 0.85, (0.75, 0.92)),
    ]
    p = {x.label.split(":")[0]: x for x in picks(rows)}
    assert p["stability"].best == "a" and p["stability"].value == 41.0
    assert p["stability"].runner_up == "c" and p["stability"].lead_percent == pytest.approx(
        100 * (41 - 46) / 46
    )
    s = p["survival under perturbations"]
    assert (s.best, s.value, s.ci, s.overlap) == ("a", 90.0, (80.0, 95.0), True)  # 80 <= 92
    assert p["energy per metre walked"].best == "b" and p["speed"].best == "a"
    assert "weakest of the four push limits" not in p  # no push limits in these rows
    text = verdict(rows)
    assert text.startswith("Verdict — stability") and "within the trials' uncertainty" in text
    page = verdict_html(rows)
    assert "<strong>a</strong> wins 3 of 4 criteria" in page and "intervals overlap" in page
    assert s.lead() == "5 points" and p["stability"].lead() == "5.0 mm (11 %)"


def test_a_walk_that_fell_is_not_ranked() -> None:
    rows = [_row("a", 40.0, 0.2, (0.1, 0.3), fell=True), _row("b", 50.0, 0.6, (0.5, 0.7))]
    assert picks(rows) == []  # one gait left on every criterion: nothing to rank
    rows.append(_row("c", 55.0, 0.9, (0.85, 0.95)))
    s = next(x for x in picks(rows) if x.label.startswith("survival"))
    assert s.best == "c" and s.runner_up == "b" and s.overlap is False
