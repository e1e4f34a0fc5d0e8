"""The tables for people: every key of a comparison row is a column (or said where it is
shown instead), every heading has words and its unit, numbers are rounded to the column's
precision, the JSON rows carry radians. Exact (formatting)."""

from __future__ import annotations

import math
import re

import pytest

from naogait.pipeline import run
from naogait.report.columns import (
    COLUMNS,
    HIDDEN,
    columns_json,
    html_tables,
    json_row,
    shown,
    text_tables,
)
from naogait.report.compare import table


@pytest.fixture(scope="module")
def rows() -> list[dict[str, object]]:
    return table([run("aldebaran")])


def test_every_key_has_a_column_or_a_place(rows: list[dict[str, object]]) -> None:
    keys = {c.key for c in COLUMNS if not c.pair}
    keys |= {f"{c.key}_{s}_mm" for c in COLUMNS if c.pair for s in "RL"}
    missing = set(rows[0]) - keys - set(HIDDEN)
    assert not missing, missing
    robust = {"survival_rate", "survival_ci95", "robustness_trials"}
    assert robust <= keys | set(HIDDEN)


def test_headings_in_words_with_units() -> None:
    for c in COLUMNS:
        assert "_" not in c.label, c.label  # no raw keys
        if c.key.endswith(("_mm", "_m", "_s", "_j", "_Ns", "_deg", "_m_s")) or c.pair:
            assert c.unit, c.key
    head = [x for x in columns_json() if x["key"] == "heading_error_rad"]
    assert head and head[0]["unit"] == "rad"


def test_cells_rounded_and_sortable(rows: list[dict[str, object]]) -> None:
    page = html_tables(rows)
    assert page.count('<table class="naogait-table sortable">') == 4  # no trials: no robustness
    dist = next(c for c in COLUMNS if c.key == "distance_m")
    assert re.fullmatch(r"\d\.\d{3}", dist.text(rows[0]))
    assert f'data-v="{dist.value(rows[0]):.6g}"' in page
    assert "δw*" in page and "[mm]" in page and "_mm" not in page.replace("δw*", "")
    text = text_tables(rows)
    assert "contact ZMP (physical) [mm]" in text and "survival" not in text
    assert shown(rows, "Checks")[0].key == "gait"


def test_json_rows_carry_radians(rows: list[dict[str, object]]) -> None:
    j = json_row(rows[0])
    assert "heading_error_deg" not in j and "ik_error_max_rad" in j
    deg = float(rows[0]["heading_error_deg"])  # type: ignore[arg-type]
    assert j["heading_error_rad"] == pytest.approx(math.radians(deg))
