"""The Pareto page's front table in words and units: every searchable parameter and every
objective column has a heading with its unit (the thesis's units for parameters). Exact."""

from __future__ import annotations

from naogait.optimize.space import DEFAULT_BOUNDS
from naogait.report.pareto_figures import HEADINGS, heading


def test_every_column_has_words_and_a_unit() -> None:
    assert heading("T2") == "cruise step duration [s]"
    assert heading("dy_p") == "pelvis lateral sway (W1) [mm]"
    for key in [*DEFAULT_BOUNDS, *HEADINGS]:
        h = heading(key)
        assert h != key and "_" not in h, key
        assert key == "index" or h.endswith("]"), key
    assert heading("unknown_key") == "unknown_key"  # passed through, not invented
