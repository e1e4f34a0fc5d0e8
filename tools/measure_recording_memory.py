"""The memory ``naogait analyze`` takes on a large recording (docs/export.md, "Recordings").

Usage: .venv/bin/python tools/measure_recording_memory.py [MB]   (default 60; the reader
accepts up to 64 MB). Writes a recording of about MB megabytes — the aldebaran walk's simulated
recording (the exported script's columns) repeated end to end in time — runs
``naogait analyze`` on it in a child process, and prints ``key = value`` lines: the file's
size, the child's peak resident memory, and that of ``naogait analyze`` on a 0.5-MB file (the
process's own imports).
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.export.recording import recorded_columns  # the exported script's layout

from naogait.gait.presets import load
from naogait.gait.trajectory import generate
from naogait.kinematics.joints import gait_joints
from naogait.sim.config import SimConfig
from naogait.sim.playback import simulate


def write(path: Path, megabytes: float) -> None:
    r = simulate(gait_joints(generate(load("aldebaran").params)), SimConfig())
    cols = recorded_columns(r)
    data = np.stack(list(cols.values()), axis=1)
    span = data[-1, 0] - data[0, 0] + 0.01
    with path.open("w") as fh:
        fh.write(",".join(cols) + "\n")
        t0 = 0.0
        while path.stat().st_size < megabytes * 1e6:
            d = data.copy()
            d[:, 0] += t0
            t0 += span
            np.savetxt(fh, d, delimiter=",", fmt="%.6f")
            fh.flush()


def peak_mb(path: Path) -> float:
    """Peak resident memory [MB] of ``naogait analyze path`` in a fresh child process."""
    exe = Path(sys.executable).with_name("naogait")
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    subprocess.run([str(exe), "analyze", str(path)], check=True, capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(after, before) / 1e3  # Linux: kB


def main() -> None:
    mb = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
    with tempfile.TemporaryDirectory() as d:
        small, big = Path(d) / "small.csv", Path(d) / "big.csv"
        write(small, 0.5)
        base = peak_mb(small)
        write(big, mb)
        peak = peak_mb(big)
        print(f"recording.file_mb = {big.stat().st_size / 1e6:.1f}")
        print(f"recording.analyze_peak_mb = {peak:.0f}")
        print(f"recording.analyze_small_peak_mb = {base:.0f}")


if __name__ == "__main__":
    main()
