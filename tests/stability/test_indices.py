"""delta_k*, delta_w* on synthetic ZMP samples with known answers; order invariance."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from naogait.dynamics.margin import sole_centroid
from naogait.gait.params import GaitParams
from naogait.gait.schedule import build_schedule
from naogait.stability.indices import mean_plus_std, step_indices


def test_mean_plus_std_known_values() -> None:
    assert mean_plus_std(np.array([1.0, 3.0])) == pytest.approx((3.0, 2.0, 1.0))
    assert mean_plus_std(np.array([2.0, 2.0, 2.0])) == pytest.approx((2.0, 2.0, 0.0))


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(0, 1), min_size=2, max_size=40), st.randoms())
def test_order_invariance(xs: list[float], rnd) -> None:
    a = mean_plus_std(np.array(xs))
    ys = list(xs)
    rnd.shuffle(ys)
    assert mean_plus_std(np.array(ys)) == pytest.approx(a, abs=1e-12)


def test_step_indices_on_synthetic_zmp() -> None:
    """ZMP samples at a known distance d from the support sole's centroid: delta_k* = d for
    a constant distance; with distances alternating d1, d2: mean + std = (d1+d2)/2 + |d1-d2|/2."""
    p = GaitParams(ns=4, T1=0.5, T2=0.5, T3=0.5, dx_p=0.0)
    s = build_schedule(p)
    t = np.linspace(0, p.duration, 2001)
    soles = {side: np.tile(np.eye(4), (len(t), 1, 1)) for side in ("left", "right")}
    soles["left"][:, 1, 3], soles["right"][:, 1, 3] = 0.05, -0.05
    centre = {side: sole_centroid(soles[side][:1], side)[0] for side in soles}
    zmp = np.zeros((len(t), 2))
    d1, d2 = 0.01, 0.03
    for k, swing in enumerate(s.swing):
        sup = "right" if swing == "left" else "left"
        m = np.flatnonzero((t >= s.t_lift[k]) & (t < s.t_end[k]))
        dist = np.where(np.arange(len(m)) % 2 == 0, d1, d2) if k % 2 else np.full(len(m), d1)
        zmp[m] = centre[sup] + np.c_[dist, np.zeros(len(m))]
    rep = step_indices(t, zmp, soles, s)
    assert len(rep.steps) == 4
    for k, step in enumerate(rep.steps):
        expected = d1 if k % 2 == 0 else (d1 + d2) / 2 + abs(d2 - d1) / 2
        assert step.delta_k == pytest.approx(expected, abs=2e-4)  # odd sample counts
    dks = {side: [x.delta_k for x in rep.steps if x.support == side] for side in ("left", "right")}
    for side in ("left", "right"):
        assert rep.delta_w[side] == pytest.approx(mean_plus_std(np.array(dks[side]))[0])
    assert all(x.margin_min > 0 for x in rep.steps)
