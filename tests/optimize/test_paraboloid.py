"""The thesis's paraboloid fit on its own Table 7.2."""

from __future__ import annotations

import numpy as np
import pytest

from naogait.optimize.paraboloid import TABLE_7_2, THESIS_B, f_eps, fit


def test_exact_paraboloid_data_recover_b() -> None:
    res = fit(TABLE_7_2[:, :2], TABLE_7_2[:, 2])
    assert res.b == pytest.approx(THESIS_B, abs=1e-6)
    assert res.optimum == pytest.approx((41.2097, 23.4897), abs=1e-4)  # Table 7.3


def test_fit_to_the_measured_columns_beats_the_thesis_b() -> None:
    W, F = TABLE_7_2[:, :2], TABLE_7_2[:, 3:5].mean(axis=1)
    res = fit(W, F)
    assert res.b == pytest.approx(THESIS_B, abs=0.1)
    thesis = f_eps(np.array(THESIS_B), W, F)
    assert thesis == pytest.approx(19.0367, abs=1e-4)
    assert res.f_eps <= thesis + 1e-9


def test_errors_column_of_table_7_2() -> None:
    """The printed eps_R = |F_t - F_eR| holds for the thesis's b."""
    eps = np.abs(TABLE_7_2[:, 2] - TABLE_7_2[:, 3])
    assert eps[0] == pytest.approx(19.36308, abs=1e-5)
