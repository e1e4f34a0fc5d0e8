"""``naogait compare [GAITS...]``: the main job (thesis chapter 7) with its HTML report."""

from __future__ import annotations

import argparse
from pathlib import Path

from naogait.cli.common import add_servo_args, sim_config, to_json
from naogait.files import write_atomic
from naogait.report.compare import explanation, run_gaits, table
from naogait.report.compare_html import html_report
from naogait.sim.config import SimConfig

DEFAULT_GAITS = ("aldebaran", "double-support", "optimized")


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("compare", help="simulate and compare gaits; write report/index.html")
    p.add_argument(
        "gaits",
        nargs="*",
        default=list(DEFAULT_GAITS),
        help="presets or .toml files (default: the three gaits of chapter 7)",
    )
    p.add_argument("--out", default="report", help="report directory (default report/)")
    p.add_argument("--threads", type=int, default=2, help="parallel simulations")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    add_servo_args(p)
    p.set_defaults(run=run)


def print_table(rows: list[dict[str, object]]) -> None:
    print(
        f"{'gait':16s} {'dw* model R/L':>15s} {'dw* sim R/L':>15s} {'fell':>5s} "
        f"{'dist m':>7s} {'speed':>6s} {'lat mm':>7s} {'E J':>6s} {'Q A s':>6s} thesis R/L"
    )
    for r in rows:
        v = {
            k: float(x)
            for k, x in r.items()
            if isinstance(x, int | float) and not isinstance(x, bool)
        }
        th = r["thesis_F_eR_F_eL_mm"]
        thesis = f"{th[0]:.1f}/{th[1]:.1f}" if isinstance(th, tuple) else "-"
        print(
            f"{r['gait']!s:16s} {v['delta_w_model_R_mm']:7.1f}/{v['delta_w_model_L_mm']:<7.1f}"
            f" {v['delta_w_sim_R_mm']:7.1f}/{v['delta_w_sim_L_mm']:<7.1f} {r['fell']!s:>5s}"
            f" {v['distance_m']:7.3f} {v['speed_m_s']:6.3f} {v['lateral_deviation_mm']:7.1f}"
            f" {v['energy_j']:6.1f} {v['charge_a_s']:6.1f} {thesis}"
        )


def compare(
    gaits: list[str], out: str, threads: int, cfg: SimConfig | None = None
) -> list[dict[str, object]]:
    runs = run_gaits(gaits, threads, cfg)
    rows = table(runs)
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    write_atomic(folder / "index.html", html_report(runs, rows))
    write_atomic(folder / "table.json", to_json({"rows": rows, "explanation": explanation(rows)}))
    return rows


def run(args: argparse.Namespace) -> int:
    rows = compare(args.gaits, args.out, args.threads, sim_config(args))
    if args.json:
        print(to_json({"rows": rows, "explanation": explanation(rows)}))
        return 0
    print_table(rows)
    print(explanation(rows))
    print(f"report: {Path(args.out) / 'index.html'}")
    return 0
