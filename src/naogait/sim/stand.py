"""Stand test: release the robot on the floor with its servos holding a posture."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from naogait.errors import ParameterError
from naogait.sim.model import SimModel, sim_model

#: The robot counts as fallen when the torso z axis tilts more than this from vertical [rad].
FALL_TILT = 0.5


@dataclass(frozen=True)
class StandResult:
    """Outcome of :func:`stand`.

    Attributes:
        t: sample times [s], shape (M,).
        torso_height: torso origin height above the floor [m], shape (M,).
        torso_tilt: angle between the torso z axis and the vertical [rad], shape (M,).
        height_drift: max |height - initial height| over the run [m].
        max_tilt: max tilt over the run [rad].
    """

    @property
    def fell(self) -> bool:
        """True if the torso tilted past :data:`FALL_TILT` at any time."""
        return self.max_tilt > FALL_TILT

    t: np.ndarray
    torso_height: np.ndarray
    torso_tilt: np.ndarray
    height_drift: float
    max_tilt: float

    @property
    def t_fall(self) -> float:
        """When the torso first tilted past :data:`FALL_TILT` [s] (-1 if it did not)."""
        over = self.torso_tilt > FALL_TILT
        return float(self.t[np.argmax(over)]) if over.any() else -1.0

    def summary(self) -> dict[str, object]:
        """JSON-ready summary (SI units)."""
        return {
            "duration_s": float(self.t[-1]),
            "torso_height_start_m": float(self.torso_height[0]),
            "torso_height_end_m": float(self.torso_height[-1]),
            "height_drift_m": self.height_drift,
            "max_tilt_rad": self.max_tilt,
            "fall_tilt_rad": FALL_TILT,
            "fell": self.fell,
            "fall_time_s": self.t_fall if self.fell else None,
        }


def stand(q: np.ndarray, duration: float = 5.0, sim: SimModel | None = None) -> StandResult:
    """Simulate the robot standing at NAOqi posture ``q`` [rad] for ``duration`` [s].

    The robot starts with both soles flat on the floor, at rest, and servo targets equal to q.
    """
    if not (0.0 < duration <= 600.0):
        raise ParameterError("duration", duration, "must be a number of seconds in (0, 600]")
    sim = sim or sim_model()
    data = mujoco.MjData(sim.mj)
    sim.set_posture(data, q)
    n = round(duration / sim.mj.opt.timestep)
    height, tilt = np.empty(n + 1), np.empty(n + 1)
    b = sim.torso_body
    for k in range(n + 1):
        if k:
            mujoco.mj_step(sim.mj, data)
        height[k] = data.xpos[b, 2]
        tilt[k] = np.arccos(np.clip(data.xmat[b, 8], -1.0, 1.0))
    t = np.arange(n + 1) * sim.mj.opt.timestep
    return StandResult(
        t, height, tilt, float(np.max(np.abs(height - height[0]))), float(np.max(tilt))
    )
