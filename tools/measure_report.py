"""The report's size figures of docs/report.md: each page of the main job's report folder
(``naogait compare`` of the default gaits with the default trials and push limits, what
``make demo`` writes), its simulated walk-minutes and bytes per walk-minute; the shared 3D
script; and the replay's frames packed against float32.

Usage: .venv/bin/python tools/measure_report.py [OUT_DIR] (about 1 min on this project's
2-core machine; default OUT_DIR a temporary folder). Prints ``key = value`` lines.
"""

from __future__ import annotations

import base64
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from naogait.report.compare_html import gait_file
from naogait.report.defaults import DEFAULT_GAITS, DEFAULT_TRIALS
from naogait.report.main_job import compare, write_comparison
from naogait.report.packing import unpack_frames
from naogait.report.replay import replay_data
from naogait.report.replay_html import ASSET

PACKED = ("sim", "ghost", "zmp", "support", "fsr_pos", "fsr")


def main(out: Path) -> dict[str, float]:
    c = compare(DEFAULT_GAITS, trials=DEFAULT_TRIALS)
    write_comparison(c, out)
    minutes = {str(r["gait"]): float(r["duration_s"]) / 60 for r in c.rows}  # type: ignore[arg-type]
    size = (out / "index.html").stat().st_size
    res = {
        "report.summary_kb": size / 1e3,
        "report.walk_minutes": sum(minutes.values()),
        "report.summary_mb_per_min": size / 1e6 / sum(minutes.values()),
        "report.asset_kb": (out / ASSET).stat().st_size / 1e3,
    }
    for name, m in minutes.items():
        card = (out / "gaits" / gait_file(name)).stat().st_size
        res[f"report.card.{name}_kb"] = card / 1e3
        res[f"report.card.{name}_mb_per_min"] = card / 1e6 / m
    packed = raw = 0
    for g in c.runs:
        d = replay_data(g)
        for k in PACKED:
            if d.get(k):
                packed += len(json.dumps(d[k]))
                n = unpack_frames(d[k]).size
                raw += len(base64.b64encode(np.zeros(n, "<f4").tobytes()))
    res["report.frames_packed_kb"] = packed / 1e3
    res["report.frames_float32_kb"] = raw / 1e3
    return res


if __name__ == "__main__":
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp())
    for key, value in main(folder).items():
        print(f"{key} = {value:.3f}")
