"""The one reader of recordings (CSV): joint angles, foot sensors and motor currents.

Accepted layout: a header row, then one row per sample, comma-separated numbers. Columns:

* ``time`` (or ``t``) [s], strictly increasing (shifted to start at 0);
* joint angles [rad]: a column named after the joint (``LKneePitch``) or its ALMemory key
  (``Device/SubDeviceList/LKneePitch/Position/Sensor/Value``);
* FSRs: the 8 ALMemory keys ``Device/SubDeviceList/LFoot/FSR/FrontLeft/Sensor/Value`` ...
  (NAOqi reports kilograms; the ZMP and the indices do not depend on the unit);
* motor currents [A]: ``<Joint>/ElectricCurrent`` or the ALMemory key
  ``Device/SubDeviceList/<Joint>/ElectricCurrent/Sensor/Value`` (a bare joint name is an
  angle, never a current);
* commanded angles [rad] (identification): ``<Joint>/Command`` or the ALMemory key
  ``Device/SubDeviceList/<Joint>/Position/Actuator/Value``;
* motor temperatures [deg C]: ``<Joint>/Temperature`` or the ALMemory key
  ``Device/SubDeviceList/<Joint>/Temperature/Sensor/Value``.

Every recording naogait's exported scripts write is in this layout. Checks, with one line
naming the problem: a regular, readable, UTF-8 file; a header and at least one data row;
finite numbers; time in seconds (a step above 1 s, e.g. milliseconds, is refused); angles
within the joints' ranges (+-0.2 rad of sensor slack), currents within [-0.05, 10] A, FSR
values within [0, 200], temperatures within [-20, 150] deg C; and, for each use, the columns
that use needs (identification also a regular sample time: no gap above
:data:`MAX_GAP` [s]).
"""

from __future__ import annotations

import csv
import io
import itertools
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Final, Literal

import numpy as np

from naogait.errors import GaitFileError, RecordingError
from naogait.files import MAX_RECORDING_BYTES, check_input
from naogait.model import constants as c

Need = Literal["joints", "fsr", "currents", "commands"]
#: Slack of recorded joint angles beyond the joint ranges [rad] (encoder noise, limits).
ANGLE_SLACK: Final = 0.2
CURRENT_RANGE: Final = (-0.05, 10.0)  # [A]
FSR_RANGE: Final = (0.0, 200.0)  # kg or N
MAX_TIME_STEP: Final = 1.0  # [s]
TEMPERATURE_RANGE: Final = (-20.0, 150.0)  # [deg C]
#: The longest gap between samples identification accepts [s] (five DCM cycles).
MAX_GAP: Final = 0.05


def command_key(joint: str) -> str:
    return f"Device/SubDeviceList/{joint}/Position/Actuator/Value"


def temperature_key(joint: str) -> str:
    return f"Device/SubDeviceList/{joint}/Temperature/Sensor/Value"


@dataclass(frozen=True)
class Recording:
    """A validated recording.

    Attributes:
        path: where it was read from.
        t: sample times [s] from 0, (N,).
        q: joint angles [rad] (N, 24), zero for the joints not recorded; joints: those recorded.
        fsr: the 8 FSR values (N, 8) in the order of ``FSR_KEYS``, or None.
        current: motor currents [A] by joint, (N,) each.
        command: commanded angles [rad] (N, 24), zero for the joints not recorded;
            commanded: the joints whose commands were recorded.
        temperature: motor temperatures [deg C] by joint, (N,) each.
    """

    path: str
    t: np.ndarray
    q: np.ndarray
    joints: tuple[str, ...]
    fsr: np.ndarray | None
    current: dict[str, np.ndarray]
    command: np.ndarray | None = None
    commanded: tuple[str, ...] = ()
    temperature: dict[str, np.ndarray] | None = None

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
        elif need == "commands":
            self._require_commands(joints, holds)
        elif need == "currents" and not self.current:
            raise RecordingError(
                self.path,
                f"has no ElectricCurrent column (it holds {holds}); current columns are named "
                "<Joint>/ElectricCurrent or by their ALMemory key",
            )
        if need == "fsr" and self.fsr is not None and not np.any(self.fsr.sum(axis=1) > 0.0):
            raise RecordingError(self.path, "its FSRs read no load at any sample")

    def _require_commands(self, joints: tuple[str, ...], holds: str) -> None:
        missing = [j for j in joints if j not in self.joints or j not in self.commanded]
        if missing:
            raise RecordingError(
                self.path,
                f"misses the commanded or measured angles of {', '.join(missing[:4])}"
                + (" ..." if len(missing) > 4 else "")
                + f" (it holds {holds}); commands are named <Joint>/Command or by their "
                "ALMemory key",
            )
        if len(self.t) > 1:
            gaps = np.diff(self.t)
            k = int(np.argmax(gaps))
            if gaps[k] > MAX_GAP:
                raise RecordingError(
                    self.path,
                    f"has a gap of {gaps[k]:.3f} s at t = {self.t[k]:.3f} s (at most "
                    f"{MAX_GAP:g} s between samples: the fit replays every command)",
                )

    def describe(self) -> str:
        parts = []
        if self.joints:
            parts.append(f"{len(self.joints)} joint angle(s)")
        if self.fsr is not None:
            parts.append("8 FSRs")
        if self.current:
            parts.append(f"{len(self.current)} current(s)")
        if self.commanded:
            parts.append(f"{len(self.commanded)} command(s)")
        if self.temperature:
            parts.append(f"{len(self.temperature)} temperature(s)")
        return ", ".join(parts) or "no column naogait reads"


#: Rows parsed per block (a progress report after each block of a long read).
BLOCK_ROWS: Final = 20_000


def _open(path: str) -> tuple[list[str], int, io.TextIOWrapper]:
    """The header, the number of data lines, and the file positioned after the header."""
    try:
        p = check_input(path, "recording", MAX_RECORDING_BYTES)
        with p.open("rb") as raw:
            lines = sum(block.count(b"\n") for block in iter(lambda: raw.read(1 << 20), b""))
        fh = p.open(encoding="utf-8-sig", newline="")
    except GaitFileError as exc:
        raise RecordingError(path, exc.reason.removeprefix("recording ")) from None
    try:
        header_line = fh.readline()
    except UnicodeDecodeError as exc:
        fh.close()
        raise RecordingError(path, f"is not UTF-8 text ({exc.reason})") from None
    header = [h.strip() for h in next(csv.reader([header_line]), [])]
    if not header or not any(header):
        fh.close()
        raise RecordingError(path, "is empty")
    return header, lines, fh


def _bad_cell(path: str, header: list[str], first_row: int, lines: list[str]) -> RecordingError:
    """Which cell of a block of lines is not a finite number (or which row is short)."""
    for i, row in enumerate(csv.reader(lines)):
        if not row or not any(x.strip() for x in row):
            continue
        if len(row) != len(header):
            return RecordingError(
                path, f"row {first_row + i} has {len(row)} values for {len(header)} columns"
            )
        for j, x in enumerate(row):
            try:
                v = float(x)
            except ValueError:
                cell = x.strip()[:20]
                where = f"row {first_row + i}, column {header[j]!r}"
                return RecordingError(path, f"{where}: {cell!r} is not a number")
            if not np.isfinite(v):
                return RecordingError(
                    path, f"row {first_row + i}, column {header[j]!r} is not finite"
                )
    return RecordingError(path, f"rows {first_row}-{first_row + len(lines) - 1} cannot be read")


def _columns(
    path: str, progress: Callable[[int, int], None] | None = None
) -> tuple[list[str], np.ndarray]:
    """Header and data (rows, columns) of a recording, read block by block into one array
    (memory: about the file's size; ``progress(rows_read, rows)`` after each block)."""
    header, n_lines, fh = _open(path)
    if len(set(header)) != len(header):
        fh.close()
        raise RecordingError(path, "has repeated column names")
    data = np.empty((max(n_lines, 1), len(header)))
    rows = 0
    line_no = 2
    with fh:
        while True:
            try:
                block = list(itertools.islice(fh, BLOCK_ROWS))
            except UnicodeDecodeError as exc:
                raise RecordingError(path, f"is not UTF-8 text ({exc.reason})") from None
            if not block:
                break
            kept = [ln for ln in block if ln.strip(" ,\r\n")]
            if kept:
                try:
                    part = np.loadtxt(kept, delimiter=",", ndmin=2, dtype=float)
                except ValueError:
                    raise _bad_cell(path, header, line_no, block) from None
                if part.shape[1] != len(header) or not np.isfinite(part).all():
                    raise _bad_cell(path, header, line_no, block)
                data[rows : rows + len(part)] = part
                rows += len(part)
            line_no += len(block)
            if progress is not None:
                progress(rows, n_lines)
    if rows == 0:
        raise RecordingError(path, "has a header but no data rows")
    return header, data[:rows]


def read_recording(
    path: str | Path, progress: Callable[[int, int], None] | None = None
) -> Recording:
    """Read and validate a recording (see the module docstring); ``progress(rows_read,
    rows)`` after each block of :data:`BLOCK_ROWS` rows."""
    where = str(path)
    header, data = _columns(where, progress)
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
    command = np.zeros((n, c.N_JOINTS))
    commanded: list[str] = []
    temperature: dict[str, np.ndarray] = {}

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
            current[name] = amps.copy()  # not a view: the table's block is freed after reading
        cmd = column((f"{name}/Command", command_key(name)), lo, hi, f"{name}'s command in rad")
        if cmd is not None:
            command[:, j] = cmd
            commanded.append(name)
        deg = column((f"{name}/Temperature", temperature_key(name)), *TEMPERATURE_RANGE,
                     "a temperature in deg C")  # fmt: skip
        if deg is not None:
            temperature[name] = deg.copy()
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
    return Recording(
        where, t - t[0], q, tuple(joints), fsr, current,
        command if commanded else None, tuple(commanded), temperature or None,
    )  # fmt: skip
