"""The one reader of recordings (CSV): joint angles, foot sensors and motor currents.

Accepted layout: a header row, then one row per sample, comma-separated numbers. Columns:

* ``time`` (or ``t``) [s], strictly increasing (shifted to start at 0);
* joint angles [rad]: a column named after the joint (``LKneePitch``) or its ALMemory key
  (``Device/SubDeviceList/LKneePitch/Position/Sensor/Value``);
* FSRs: the 8 ALMemory keys ``Device/SubDeviceList/LFoot/FSR/FrontLeft/Sensor/Value`` ...
  (NAOqi reports kilograms; the ZMP and the indices do not depend on the unit);
* motor currents [A]: ``<Joint>/ElectricCurrent`` or the ALMemory key
  ``Device/SubDeviceList/<Joint>/ElectricCurrent/Sensor/Value`` (a bare joint name is an
  angle, never a current).

Every recording naogait's exported scripts write is in this layout. Checks, with one line
naming the problem: a regular, readable, UTF-8 file; a header and at least one data row;
finite numbers; time in seconds (a step above 1 s, e.g. milliseconds, is refused); angles
within the joints' ranges (+-0.2 rad of sensor slack), currents within [-0.05, 10] A, FSR
values within [0, 200]; and, for each use, the columns that use needs.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path
from typing import Final, Literal

import numpy as np

from naogait.errors import GaitFileError, RecordingError
from naogait.files import MAX_RECORDING_BYTES, read_text
from naogait.model import constants as c

Need = Literal["joints", "fsr", "currents"]
#: Slack of recorded joint angles beyond the joint ranges [rad] (encoder noise, limits).
ANGLE_SLACK: Final = 0.2
CURRENT_RANGE: Final = (-0.05, 10.0)  # [A]
FSR_RANGE: Final = (0.0, 200.0)  # kg or N
MAX_TIME_STEP: Final = 1.0  # [s]


@dataclass(frozen=True)
class Recording:
    """A validated recording.

    Attributes:
        path: where it was read from.
        t: sample times [s] from 0, (N,).
        q: joint angles [rad] (N, 24), zero for the joints not recorded; joints: those recorded.
        fsr: the 8 FSR values (N, 8) in the order of ``FSR_KEYS``, or None.
        current: motor currents [A] by joint, (N,) each.
    """

    path: str
    t: np.ndarray
    q: np.ndarray
    joints: tuple[str, ...]
    fsr: np.ndarray | None
    current: dict[str, np.ndarray]

    def require(self, need: Need, joints: tuple[str, ...] = c.ALL_LEG_JOINTS) -> None:
        """Refuse a recording without what a use needs (naming what it does hold)."""
        holds = self.describe()
        if need == "joints":
            missing = [j for j in joints if j not in self.joints]
            if missing:
                raise RecordingError(
                    self.path,
                    f"misses the joint angles {', '.join(missing[:4])}"
                    + (" ..." if len(missing) > 4 else "")
                    + f" (it holds {holds})",
                )
        elif need == "fsr" and self.fsr is None:
            raise RecordingError(self.path, f"has no FSR columns (it holds {holds})")
        elif need == "currents" and not self.current:
            raise RecordingError(
                self.path,
                f"has no ElectricCurrent column (it holds {holds}); current columns are named "
                "<Joint>/ElectricCurrent or by their ALMemory key",
            )
        if need == "fsr" and self.fsr is not None and not np.any(self.fsr.sum(axis=1) > 0.0):
            raise RecordingError(self.path, "its FSRs read no load at any sample")

    def describe(self) -> str:
        parts = []
        if self.joints:
            parts.append(f"{len(self.joints)} joint angle(s)")
        if self.fsr is not None:
            parts.append("8 FSRs")
        if self.current:
            parts.append(f"{len(self.current)} current(s)")
        return ", ".join(parts) or "no column naogait reads"


def _columns(path: str) -> tuple[list[str], np.ndarray]:
    try:
        text = read_text(path, "recording", MAX_RECORDING_BYTES)
    except GaitFileError as exc:
        raise RecordingError(path, exc.reason.removeprefix("recording ")) from None
    rows = list(csv.reader(io.StringIO(text)))
    rows = [r for r in rows if r and any(x.strip() for x in r)]
    if not rows:
        raise RecordingError(path, "is empty")
    header = [h.strip() for h in rows[0]]
    if len(set(header)) != len(header):
        raise RecordingError(path, "has repeated column names")
    body = rows[1:]
    if not body:
        raise RecordingError(path, "has a header but no data rows")
    widths = np.array([len(r) for r in body])
    if np.any(widths != len(header)):
        i = int(np.argmax(widths != len(header)))
        raise RecordingError(path, f"row {i + 2} has {widths[i]} values for {len(header)} columns")
    try:
        data = np.array(body, dtype=float)
    except ValueError:  # find the cell that is not a number
        for i, row in enumerate(body):
            for j, x in enumerate(row):
                try:
                    float(x)
                except ValueError:
                    raise RecordingError(
                        path,
                        f"row {i + 2}, column {header[j]!r}: {x.strip()[:20]!r} is not a number",
                    ) from None
        raise
    bad = ~np.isfinite(data)
    if bad.any():
        i, j = np.argwhere(bad)[0]
        raise RecordingError(path, f"row {i + 2}, column {header[j]!r} is not finite")
    return header, data


def read_recording(path: str | Path) -> Recording:
    """Read and validate a recording (see the module docstring)."""
    where = str(path)
    header, data = _columns(where)
    col = {h: k for k, h in enumerate(header)}
    tname = "time" if "time" in col else "t" if "t" in col else None
    if tname is None:
        raise RecordingError(where, "needs a 'time' column in seconds")
    t = data[:, col[tname]]
    if len(t) > 1:
        dt = np.diff(t)
        if np.any(dt <= 0.0):
            k = int(np.argmax(dt <= 0.0))
            raise RecordingError(where, f"time does not increase at row {k + 3}")
        step = float(np.median(dt))
        if step > MAX_TIME_STEP:
            raise RecordingError(
                where,
                f"its time step is {step:.6g}: time must be in seconds (milliseconds?)",
            )
    n = len(t)
    q = np.zeros((n, c.N_JOINTS))
    joints = []
    current: dict[str, np.ndarray] = {}

    def column(keys: tuple[str, ...], lo: float, hi: float, what: str) -> np.ndarray | None:
        """The first of ``keys`` present, checked to lie in [lo, hi] (None if absent)."""
        for key in keys:
            if key in col:
                x = data[:, col[key]]
                bad = (x < lo) | (x > hi)
                if bad.any():
                    k = int(np.argmax(bad))
                    raise RecordingError(
                        where,
                        f"column {key!r} is not {what}: {x[k]:.6g} at t = {t[k] - t[0]:.3f} s "
                        f"is outside [{lo:.3g}, {hi:.3g}]",
                    )
                return x
        return None

    for j, name in enumerate(c.JOINT_NAMES):
        lo, hi = c.LOWER[j] - ANGLE_SLACK, c.UPPER[j] + ANGLE_SLACK
        angle = column((name, c.POSITION_KEYS[name]), lo, hi, f"{name}'s angle in rad")
        if angle is not None:
            q[:, j] = angle
            joints.append(name)
        amps = column(
            (f"{name}/ElectricCurrent", c.CURRENT_KEYS[name]), *CURRENT_RANGE, "a current in A"
        )
        if amps is not None:
            current[name] = amps
    fsr = None
    if any(k in col for k in c.FSR_KEYS):
        missing = [k for k in c.FSR_KEYS if k not in col]
        if missing:
            raise RecordingError(where, f"has only some FSR columns (misses {missing[0]})")
        fsr = np.stack([data[:, col[k]] for k in c.FSR_KEYS], axis=1)
        lo, hi = FSR_RANGE
        bad = (fsr < lo) | (fsr > hi)
        if bad.any():
            k, j = np.argwhere(bad)[0]
            raise RecordingError(
                where, f"FSR {c.FSR_KEYS[j]} reads {fsr[k, j]:.6g}, outside [{lo}, {hi}]"
            )
    return Recording(where, t - t[0], q, tuple(joints), fsr, current)
