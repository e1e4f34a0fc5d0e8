"""Objectives as data: every entry's loss ranks falls last, constraints parse and measure
their shortfall, metrics survive the results file, the robust objective is deterministic."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from naogait.errors import ParameterError
from naogait.gait.presets import load
from naogait.optimize.measure import Metrics, TrialSet, failed, metrics_from_dict
from naogait.optimize.objective import score
from naogait.optimize.objectives import OBJECTIVES, parse_constraint, violation
from naogait.optimize.search import ResultsFile


def _m(**kw: object) -> Metrics:
    base: dict[str, object] = dict(
        delta_w_right_mm=40.0,
        delta_w_left_mm=42.0,
        speed_m_s=0.07,
        cost_of_transport=2.0,
        energy_j=100.0,
        fell=False,
        t_fall_s=-1.0,
        lost_s=0.0,
        within_limits=True,
        survival=0.75,
        robust_delta_w_mm=60.0,
    )
    base.update(kw)
    return Metrics(**base)  # type: ignore[arg-type]


@pytest.mark.parametrize("name", list(OBJECTIVES))
def test_every_objective_ranks_falls_and_failures_last(name: str) -> None:
    o = OBJECTIVES[name]
    good = _m()
    fallen = _m(fell=True, t_fall_s=3.0, lost_s=5.0)
    assert o.value(good) is not None and math.isfinite(o.loss(good))
    assert o.loss(good) < o.loss(fallen) < o.loss(failed("cannot be generated"))
    better = {
        "delta_w": _m(delta_w_right_mm=30.0),
        "robust": _m(robust_delta_w_mm=50.0),
        "speed": _m(speed_m_s=0.2),
        "cost_of_transport": _m(cost_of_transport=1.0),
        "survival": _m(survival=0.9),
    }[name]
    assert o.loss(better) < o.loss(good)  # the sense is right


def test_constraints_parse_and_measure_the_shortfall() -> None:
    c = parse_constraint("survival>=0.9")
    assert str(c) == "survival>=0.9"
    assert c.violation(_m(survival=0.75)) == pytest.approx(0.15)
    assert c.violation(_m(survival=0.95)) == 0.0
    assert violation(_m(), [c]) == pytest.approx(0.15)
    assert violation(_m(within_limits=False)) == 1.0
    assert violation(_m(fell=True, lost_s=2.0)) == 3.0
    for bad, needle in (("survival>0.9", "NAME>=VALUE"), ("grace>=1", "valid objectives")):
        with pytest.raises(ParameterError, match=needle):
            parse_constraint(bad)


def test_metrics_round_trip_through_the_results_file(tmp_path: Path) -> None:
    m = _m(cost_of_transport=None, survival=None, robust_delta_w_mm=None)
    assert metrics_from_dict(m.as_dict()) == m
    with pytest.raises(KeyError):
        metrics_from_dict({**m.as_dict(), "extra": 1.0})
    f = tmp_path / "r.jsonl"
    from naogait.optimize.objective import evaluation

    ResultsFile(f, ("dy_p",), "c").add([41.0], evaluation(m, OBJECTIVES["delta_w"]))
    again = ResultsFile(f, ("dy_p",), "c")
    assert again.cache[(41.0,)].metrics == m and again.cache[(41.0,)].objective == 41.0


def test_the_robust_objective_is_deterministic_for_a_seed() -> None:
    """Two trials of the same draws: the same loss for the same gait (common random numbers);
    it measures survival and the trials' delta_w*."""
    p = load("aldebaran").params.replace(ns=6)
    trials = TrialSet(2, seed=3)
    a = score([p], objective="robust", trials=trials)[0]
    b = score([p], objective="robust", trials=trials)[0]
    assert a.objective == b.objective
    assert a.metrics.survival is not None and 0.0 <= a.metrics.survival <= 1.0
    assert a.metrics.robust_delta_w_mm is not None and a.metrics.robust_delta_w_mm > 0.0
    with pytest.raises(ParameterError, match="between 1 and"):
        TrialSet(0)
