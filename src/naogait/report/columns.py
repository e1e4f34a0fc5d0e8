"""The comparison table for people: every column of a row with a heading in words, its unit,
its group and its precision; rendered as grouped, sortable HTML tables (one per group, so
each fits the page), as the text of ``naogait compare`` and as ``table.json``'s column list.

Rows are :func:`naogait.report.compare.table`'s (raw keys, SI or the key's unit suffix);
a column turns a row into what a person reads. Angles are degrees in the text and the HTML
(the keys' ``_deg``), radians in the JSON rows (``_rad``).
"""

from __future__ import annotations

import html
import math
from collections.abc import Callable
from dataclasses import dataclass

Row = dict[str, object]


@dataclass(frozen=True)
class Column:
    """One column: ``key`` of the row (``KEY_R_mm``/``KEY_L_mm`` for a ``pair``), heading
    ``label`` in words, ``unit`` ("" for none), ``group``, ``digits`` after the point and
    ``scale`` (the shown value = row value x scale: fractions as %)."""

    key: str
    label: str
    unit: str
    group: str
    digits: int = 1
    scale: float = 1.0
    pair: bool = False

    def heading(self) -> str:
        return f"{self.label} [{self.unit}]" if self.unit else self.label

    def value(self, r: Row) -> float | None:
        """The shown number (a pair's mean), or None (missing, or the walk fell)."""
        if self.pair:
            return pair_mean(r, self.key)
        v = r.get(self.key)
        if isinstance(v, bool) or not isinstance(v, int | float):
            return None
        return _f(v) * self.scale

    def text(self, r: Row) -> str:
        """The cell as text: numbers rounded to ``digits``, '-' when missing."""
        d = self.digits
        if self.pair:
            a, b = r.get(f"{self.key}_R_mm"), r.get(f"{self.key}_L_mm")
            return "-" if a is None or b is None else f"{_f(a):.{d}f} / {_f(b):.{d}f}"
        v = r.get(self.key)
        if self.key in _SPECIAL:
            return _SPECIAL[self.key](r)
        if isinstance(v, tuple):  # a printed pair (the thesis's figures)
            return " / ".join(f"{_f(x):.{d}f}" for x in v)
        if isinstance(v, list):
            return "; ".join(str(x) for x in v) if v else "none"
        if isinstance(v, bool):
            return "yes" if v else "no"
        if isinstance(v, int | float):
            return f"{_f(v) * self.scale:.{d}f}"
        return "-" if v is None else str(v)


def _f(v: object) -> float:
    return float(v)  # type: ignore[arg-type]


def pair_mean(r: Row, key: str) -> float | None:
    """The mean of a right/left pair ``KEY_R_mm``, ``KEY_L_mm`` [mm], None when one is
    missing (a walk that fell has no simulated δw*)."""
    a, b = r.get(f"{key}_R_mm"), r.get(f"{key}_L_mm")
    return None if a is None or b is None else 0.5 * (_f(a) + _f(b))


def _survival(r: Row) -> str:
    rate, ci = r.get("survival_rate"), r.get("survival_ci95")
    if rate is None or not isinstance(ci, tuple):
        return "-"
    return f"{100 * _f(rate):.0f} ({100 * _f(ci[0]):.0f}-{100 * _f(ci[1]):.0f})"


def _fell(r: Row) -> str:
    return f"at {_f(r['t_fall_s']):.2f} s" if r.get("fell") else "no"


_SPECIAL: dict[str, Callable[[Row], str]] = {"survival_rate": _survival, "fell": _fell}

STABILITY = "Stability: δw* right / left, smaller is more stable"
ROBUST = "Robustness (default perturbations)"
WALK = "The walk"
ENERGY = "Energy (estimated from the simulated torques)"
CHECKS = "Checks"

#: Every column, in order; the first (the gait) heads every group's table.
COLUMNS: tuple[Column, ...] = (
    Column("gait", "gait", "", ""),
    Column("run", "simulated as", "", WALK),
    Column("generator", "generator", "", WALK),
    Column("fell", "fell", "", WALK),
    Column("duration_s", "simulated", "s", WALK, 1),
    Column("distance_m", "distance", "m", WALK, 3),
    Column("speed_m_s", "speed", "m/s", WALK, 3),
    Column("lateral_deviation_mm", "lateral deviation", "mm", WALK, 1),
    Column("heading_error_deg", "heading error", "°", WALK, 1),
    Column("W1_dy_p_mm", "pelvis sway W1", "mm", WALK, 1),
    Column("W2_dz_f_mm", "foot lift W2", "mm", WALK, 1),
    Column("swing_time_s", "swing time", "s", WALK, 2),
    Column("steps", "steps taken", "", WALK, 0),
    Column("delta_w_model", "model ZMP", "mm", STABILITY, 1, pair=True),
    Column("delta_w_sim", "contact ZMP (physical)", "mm", STABILITY, 1, pair=True),
    Column("delta_w_fsr", "FSRs, rigid sole", "mm", STABILITY, 1, pair=True),
    Column("delta_w_naoqisim", "naoqisim FSRs (the thesis's way)", "mm", STABILITY, 1, pair=True),
    Column("thesis_F_eR_F_eL_mm", "thesis, Table 7.3", "mm", STABILITY, 1),
    Column("robustness_trials", "trials", "", ROBUST, 0),
    Column("survival_rate", "survival", "% (95 % CI)", ROBUST, 0, 100.0),
    Column("max_push_forward_Ns", "push forward", "N s", ROBUST, 2),
    Column("max_push_backward_Ns", "push backward", "N s", ROBUST, 2),
    Column("max_push_left_Ns", "push left", "N s", ROBUST, 2),
    Column("max_push_right_Ns", "push right", "N s", ROBUST, 2),
    Column("energy_j", "energy", "J", ENERGY, 1),
    Column("energy_per_m_j", "energy per metre", "J/m", ENERGY, 1),
    Column("leg_energy_j", "of it in the legs", "J", ENERGY, 1),
    Column("charge_a_s", "charge", "A s", ENERGY, 1),
    Column("double_support_charge_a_s", "charge in double support", "A s", ENERGY, 1),
    Column("zmp_sim_vs_model_rms_mm", "contact vs model ZMP, RMS", "mm", CHECKS, 1),
    Column("zmp_margin_model_min_mm", "model ZMP's margin in the support, min", "mm", CHECKS, 1),
    Column("fsr_clipped_fraction", "FSR samples clipped", "%", CHECKS, 1, 100.0),
    Column("ik_error_max_deg", "coupled-IK orientation error, max", "°", CHECKS, 2),
    Column("servo_torque_over_limit", "planned torque over the servo limit", "", CHECKS),
)
GROUPS: tuple[str, ...] = (WALK, STABILITY, ROBUST, ENERGY, CHECKS)
#: The row's keys no table shows, and where they are instead.
HIDDEN: dict[str, str] = {
    "delta_k_sim_mm": "per step: the stability-index figure",
    "sole": "the conditions line",
    "feedforward": "the conditions line",
    "thesis_gait": "the thesis column's figures",
    "survival_ci95": "the survival cell",
    "t_fall_s": "the fell cell (at ... s)",
}


def shown(rows: list[Row], group: str) -> list[Column]:
    """The columns of ``group`` that some row fills (the gait first)."""
    cols = [c for c in COLUMNS if c.group == group]
    return [COLUMNS[0]] + [c for c in cols if any(c.text(r) != "-" for r in rows)]


def tables(rows: list[Row]) -> list[tuple[str, list[Column]]]:
    """The groups some row fills, each with its columns (the gait first)."""
    return [(g, cols) for g in GROUPS if len(cols := shown(rows, g)) > 1]


def html_tables(rows: list[Row]) -> str:
    """One sortable table per group (click a heading to sort; numbers sort as numbers)."""
    out = []
    for group, cols in tables(rows):
        head = "".join(f"<th>{html.escape(c.heading())}</th>" for c in cols)
        body = "".join("<tr>" + "".join(_td(c, r) for c in cols) + "</tr>" for r in rows)
        out.append(
            f'<h3>{html.escape(group)}</h3><table class="naogait-table sortable">'
            f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
        )
    return "\n".join(out)


def _td(c: Column, r: Row) -> str:
    v = c.value(r)
    sort = "" if v is None or not math.isfinite(v) else f' data-v="{v:.6g}"'
    return f"<td{sort}>{html.escape(c.text(r))}</td>"


#: Click-to-sort for the tables (inline, no library).
SORT_SCRIPT = """<script>
for (const t of document.querySelectorAll("table.sortable")) {
  t.querySelectorAll("th").forEach((th, i) => {
    th.style.cursor = "pointer";
    th.title = "sort";
    th.addEventListener("click", () => {
      const rows = [...t.tBodies[0].rows];
      const up = th.dataset.dir !== "up";
      const key = (r) => {
        const c = r.cells[i];
        return c.dataset.v !== undefined ? Number(c.dataset.v) : c.textContent;
      };
      rows.sort((a, b) => {
        const x = key(a), y = key(b);
        return (x < y ? -1 : x > y ? 1 : 0) * (up ? 1 : -1);
      });
      th.dataset.dir = up ? "up" : "down";
      rows.forEach((r) => t.tBodies[0].appendChild(r));
    });
  });
}
</script>"""


def text_tables(rows: list[Row]) -> str:
    """The same tables as plain text (what ``naogait compare`` prints)."""
    out = []
    for group, cols in tables(rows):
        cells = [[c.heading() for c in cols]] + [[c.text(r) for c in cols] for r in rows]
        widths = [max(len(row[k]) for row in cells) for k in range(len(cols))]
        out.append(group)
        for row in cells:
            pairs = enumerate(zip(row, widths, strict=True))
            out.append("  ".join(s.ljust(w) if k == 0 else s.rjust(w) for k, (s, w) in pairs))
        out.append("")
    return "\n".join(out).rstrip()


def json_row(r: Row) -> Row:
    """A row for ``table.json``: angles in radians (``KEY_deg`` -> ``KEY_rad``)."""
    return {
        (k[:-4] + "_rad" if k.endswith("_deg") else k): (
            math.radians(_f(v)) if k.endswith("_deg") and isinstance(v, int | float) else v
        )
        for k, v in r.items()
    }


def columns_json() -> list[dict[str, object]]:
    """The column list of ``table.json``: key, heading, unit, group (a pair's keys are
    ``KEY_R_mm`` and ``KEY_L_mm``; angles there are in radians: ``_deg`` -> ``_rad``)."""
    return [
        {
            "key": c.key.replace("_deg", "_rad"),
            "label": c.label,
            "unit": "rad" if c.unit == "°" else c.unit,
            "group": c.group,
            "pair": c.pair,
        }
        for c in COLUMNS
    ]


__all__ = [
    "COLUMNS",
    "GROUPS",
    "HIDDEN",
    "SORT_SCRIPT",
    "Column",
    "columns_json",
    "html_tables",
    "json_row",
    "pair_mean",
    "shown",
    "tables",
    "text_tables",
]
