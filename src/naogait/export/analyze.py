"""Analyse a real-robot recording (``naogait analyze RECORDING.csv``).

Input: the CSV written by the exported script (or any CSV with those ALMemory keys): a
``time`` column [s], the 8 FSR values [N], and per leg joint its Position [rad] and
ElectricCurrent [A]. The joint positions give the feet's poses (forward model and support
chaining, as the identification does), the FSR values at the FSR positions give the ZMP, the
swing phases give the steps; then delta_k*, delta_w* and the currents per step and in total.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.errors import ParameterError
from naogait.export.naoqi import CURRENT_KEYS, FSR_KEYS, LEG_JOINTS, POSITION_KEYS
from naogait.gait.observe import LIFT_THRESHOLD, ObservedPoses, find_swings, poses_from_joints
from naogait.gait.schedule import Schedule
from naogait.gait.trajectory import rotation
from naogait.model import constants as c
from naogait.stability.indices import StabilityReport, indices_for_swings

_FSR_ORDER = tuple(c.FSR_NAMES["left"]) + tuple(c.FSR_NAMES["right"])


@dataclass(frozen=True)
class Analysis:
    """t [s]; fsr [N] (N, 8); zmp [m] (N, 2); q [rad] (N, 24); current [A] (N, 12) for
    LEG_JOINTS; swings (side, lift-off, landing); stability; charge per step [A s] (steps, 12)
    and per joint in total [A s] (12,)."""

    t: np.ndarray
    fsr: np.ndarray
    zmp: np.ndarray
    q: np.ndarray
    current: np.ndarray
    swings: tuple[tuple[str, float, float], ...]
    stability: StabilityReport
    charge_per_step: np.ndarray
    charge: np.ndarray


def read_recording(path: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(t, fsr (N, 8), q (N, 24), current (N, 12)) from a recording CSV."""
    try:
        data = np.genfromtxt(
            path, delimiter=",", names=True, dtype=float, encoding="utf-8", deletechars=""
        )
    except (OSError, ValueError) as exc:
        raise ParameterError("recording", path, f"cannot be read as CSV ({exc})") from None
    names = data.dtype.names or ()
    missing = [k for k in ("time", *FSR_KEYS, *POSITION_KEYS) if k not in names]
    if missing:
        raise ParameterError(
            "recording",
            path,
            f"misses the columns {', '.join(missing[:3])}" + (" ..." if len(missing) > 3 else ""),
        )
    t = np.atleast_1d(data["time"]).astype(float)
    fsr = np.stack([np.atleast_1d(data[k]) for k in FSR_KEYS], axis=1)
    q = np.zeros((len(t), c.N_JOINTS))
    for j, k in zip(LEG_JOINTS, POSITION_KEYS, strict=True):
        q[:, c.JOINT_INDEX[j]] = np.atleast_1d(data[k])
    current = np.stack(
        [np.atleast_1d(data[k]) if k in names else np.zeros(len(t)) for k in CURRENT_KEYS], axis=1
    )
    if not (np.all(np.isfinite(fsr)) and np.all(np.isfinite(q)) and np.all(np.diff(t) > 0)):
        raise ParameterError("recording", path, "has missing values or non-increasing times")
    return t - t[0], fsr, q, current


def _sole_poses(obs: ObservedPoses) -> dict[str, np.ndarray]:
    out = {}
    for side, pos, ang in (
        ("left", obs.lfoot_pos, obs.lfoot_ang),
        ("right", obs.rfoot_pos, obs.rfoot_ang),
    ):
        T = np.tile(np.eye(4), (len(pos), 1, 1))
        T[:, :3, :3] = rotation(ang)
        T[:, :3, 3] = pos - T[:, :3, 2] * c.FOOT_HEIGHT
        out[side] = T
    return out


def fsr_zmp(fsr: np.ndarray, soles: dict[str, np.ndarray]) -> np.ndarray:
    """ZMP [m] from FSR forces at the FSR positions on the soles (the thesis's way)."""
    pts = []
    for side in ("left", "right"):
        local = np.array([[*c.FSR_POSITIONS[n], 0.0, 1.0] for n in c.FSR_NAMES[side]])
        pts.append(np.einsum("nij,kj->nki", soles[side], local)[:, :, :2])
    p = np.concatenate(pts, axis=1)
    total = fsr.sum(axis=1, keepdims=True)
    return np.einsum("nk,nki->ni", fsr, p) / np.maximum(total, 1e-9)


def analyze(
    t: np.ndarray,
    fsr: np.ndarray,
    q: np.ndarray,
    current: np.ndarray,
    lift_threshold: float = LIFT_THRESHOLD,
    schedule: Schedule | None = None,
) -> Analysis:
    """Analyse a recording; with the ``schedule`` of the gait that was played (the recording
    starts with the walk), the steps are the planned ones, otherwise they are found in the
    recorded joint angles."""
    obs = poses_from_joints(t, q, lift_threshold)
    soles = _sole_poses(obs)
    zmp = fsr_zmp(fsr, soles)
    if schedule is not None:
        swings = tuple(
            (sw, float(a), float(b))
            for sw, a, b in zip(schedule.swing, schedule.t_lift, schedule.t_end, strict=True)
        )
    else:
        swings = tuple(find_swings(obs, lift_threshold))
    if not swings:
        raise ParameterError("recording", "joints", "contains no step (no foot leaves the floor)")
    # a step's single support is its swing; the support foot is the other one
    rep = indices_for_swings(
        t,
        zmp,
        soles,
        [s[0] for s in swings],
        np.array([s[1] for s in swings]),
        np.array([s[2] for s in swings]),
    )
    dt = np.gradient(t)
    per_step = np.array(
        [
            (current[(t >= a) & (t < b)] * dt[(t >= a) & (t < b), None]).sum(axis=0)
            for _, a, b in swings
        ]
    )
    return Analysis(
        t, fsr, zmp, q, current, swings, rep, per_step, (current * dt[:, None]).sum(axis=0)
    )
