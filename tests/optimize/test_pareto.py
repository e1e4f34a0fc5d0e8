"""The multi-objective search: front extraction, seeding, resume, constraints, bad input.

Most tests use a synthetic executor (metrics a smooth function of the parameters) so the
sampler logic is tested in milliseconds; the real simulations are in the slow tests and in
tests/cli/test_pareto_cli.py. Tolerances: exact equality (deterministic samplers).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest

from naogait.errors import NaogaitError, ParameterError
from naogait.gait.params import GaitParams
from naogait.optimize.measure import Metrics, TrialSet
from naogait.optimize.objectives import objectives, parse_constraint
from naogait.optimize.pareto import Point, front_indices, pareto_search
from naogait.optimize.space import DEFAULT_BOUNDS, bounds_for
from naogait.pipeline import resolve
from naogait.sim.config import SimConfig

BASE = resolve("aldebaran").params
NAMES = ("T2", "dx_p")


class Synthetic:
    """Speed grows with step length / step time, delta_w* is smallest at dx_p = 40 mm."""

    name = "synthetic"

    def __init__(self) -> None:
        self.calls = 0

    def measure(
        self, params: Sequence[GaitParams], cfg: SimConfig | None, trials: TrialSet | None
    ) -> list[Metrics]:
        out = []
        for p in params:
            self.calls += 1
            speed = p.dx_p / (2 * p.T2)
            dw = 40.0 + 0.002 * (p.dx_p * 1e3 - 40.0) ** 2
            out.append(Metrics(dw, dw, speed, 1.0 / max(speed, 1e-3), 1.0, False, 0.0, 0.0, True))
        return out

    def close(self) -> None:
        pass


def _objs(text: str = "speed,delta_w") -> list:  # type: ignore[type-arg]
    return objectives(text.split(","))


def test_front_indices_matches_brute_force() -> None:
    rng = np.random.default_rng(3)
    m = Metrics(40, 40, 0.1, 1.0, 1.0, False, 0, 0, True)
    L = rng.random((60, 2))
    viol = rng.random(60) < 0.2
    points = [Point((float(k),), m, tuple(L[k]), 1.0 if viol[k] else 0.0) for k in range(len(L))]
    front = set(front_indices(points))
    again = [*points, points[min(front)]]  # a point asked twice is on the front once
    assert set(front_indices(again)) == front
    for k in range(len(L)):
        if viol[k]:
            assert k not in front
            continue
        dominated = any(
            not viol[j] and np.all(L[j] <= L[k]) and np.any(L[j] < L[k]) for j in range(len(L))
        )
        assert (k in front) == (not dominated)


@pytest.mark.parametrize("method", ["nsga2", "tpe"])
def test_same_seed_same_points(method: str) -> None:
    runs = [
        pareto_search(
            BASE, NAMES, _objs(), 24, method=method, batch=8, seed=5, executor=Synthetic()
        )
        for _ in range(2)
    ]
    assert [p.x for p in runs[0].points] == [p.x for p in runs[1].points]
    other = pareto_search(
        BASE, NAMES, _objs(), 24, method=method, batch=8, seed=6, executor=Synthetic()
    )
    assert [p.x for p in other.points] != [p.x for p in runs[0].points]


def test_points_inside_bounds_and_front_nondominated() -> None:
    run = Synthetic()
    res = pareto_search(BASE, NAMES, _objs(), 48, batch=8, seed=1, executor=run)
    lo, hi = np.array(bounds_for(NAMES)).T
    X = np.array([p.x for p in res.points])
    assert np.all(X >= lo) and np.all(X <= hi)
    # repeated points (NSGA-II may ask twice) are read back, not simulated again
    assert res.front and len(res.points) == 48 and res.simulated == run.calls <= 48
    assert len({p.x for p in res.points}) == run.calls
    best = res.best(res.objectives[0])
    assert best is not None
    assert best.metrics.speed_m_s == max(p.metrics.speed_m_s for p in res.points)


def test_search_improves_on_random_start() -> None:
    """Single objective delta_w with CMA-ES: finds the synthetic optimum dx_p = 40 mm."""
    res = pareto_search(
        BASE, NAMES, _objs("delta_w"), 64, method="cmaes", batch=8, seed=0, executor=Synthetic()
    )
    first = min(p.losses[0] for p in res.points[:8])
    best = min(p.losses[0] for p in res.points)
    assert best < first
    assert abs(res.points[int(np.argmin([p.losses[0] for p in res.points]))].x[1] - 40.0) < 3.0


def test_constraint_excludes_points_from_front() -> None:
    c = parse_constraint("speed>=0.1")
    res = pareto_search(
        BASE,
        NAMES,
        _objs("delta_w,cost_of_transport"),
        32,
        constraints=[c],
        batch=8,
        executor=Synthetic(),
    )
    assert all(res.points[k].metrics.speed_m_s >= 0.1 for k in res.front)
    assert any(not p.feasible for p in res.points)


def test_resume_reads_back_and_simulates_nothing(tmp_path: Path) -> None:
    f = tmp_path / "results.jsonl"
    first = Synthetic()
    a = pareto_search(BASE, NAMES, _objs(), 24, batch=8, seed=2, results=f, executor=first)
    second = Synthetic()
    b = pareto_search(BASE, NAMES, _objs(), 24, batch=8, seed=2, results=f, executor=second)
    assert first.calls == a.simulated > 0 and second.calls == 0 and b.simulated == 0
    assert [p.x for p in a.points] == [p.x for p in b.points]
    assert [p.losses for p in a.points] == [p.losses for p in b.points]
    # a longer budget continues from where the file stops
    third = Synthetic()
    c = pareto_search(BASE, NAMES, _objs(), 40, batch=8, seed=2, results=f, executor=third)
    assert 0 < third.calls <= 16 and [p.x for p in c.points[:24]] == [p.x for p in a.points]


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"budget": 8}, "at least two batches"),
        ({"budget": 10**7}, "at most"),
        ({"batch": 0}, "--batch"),
        ({"method": "ga"}, "valid methods: nsga2, tpe, cmaes"),
        ({"method": "cmaes"}, "one objective"),
        ({"method": "cmaes", "objs": "delta_w", "names": ("dx_p",)}, "two or more"),
        ({"bounds": [(0.3, 0.2), (20, 60)]}, "empty or inverted"),
        ({"bounds": [(0.2, float("nan")), (20, 60)]}, "finite"),
        ({"bounds": [(0.2, 0.3)]}, "one \\(low, high\\) per parameter"),
    ],
)
def test_bad_input_names_the_problem(kwargs: dict[str, object], match: str) -> None:
    args: dict[str, object] = {"budget": 32, "batch": 8, "executor": Synthetic()}
    args.update(kwargs)
    names = args.pop("names", NAMES)
    objs = _objs(str(args.pop("objs", "speed,delta_w")))
    with pytest.raises(ParameterError, match=match):
        pareto_search(BASE, names, objs, **args)  # type: ignore[arg-type]


def test_unknown_names() -> None:
    with pytest.raises(NaogaitError, match="dx_p"):
        pareto_search(BASE, ("stride",), _objs(), 32, executor=Synthetic())
    with pytest.raises(NaogaitError, match="speed"):
        objectives(["fastness"])
    with pytest.raises(NaogaitError, match="default bounds"):
        bounds_for(("x_pini",))
    assert set(DEFAULT_BOUNDS) >= set(NAMES)
