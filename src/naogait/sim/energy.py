"""Energy and estimated motor currents of a simulated walk, and real-robot current logs.

Per motor, from the actuator torque tau [N m] and the joint velocity w [rad/s] at every physics
step: mechanical power tau w [W], energy E = integral |tau w| dt [J], and integral tau^2 dt
[N^2 m^2 s]. Current: I = |tau| / (N k_t eta) + I0 with the gear ratio N, an estimated torque
constant k_t and efficiency eta, and the no-load current I0 (:data:`config.MOTOR_CONSTANTS`,
overridable: no torque constant is published for the Nao's motors).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.errors import ParameterError
from naogait.model import constants as c
from naogait.model.actuation import _group
from naogait.sim.config import SimConfig


@dataclass(frozen=True)
class Energy:
    """Per motor (23, NAOqi order without RHipYawPitch) and over time.

    Attributes:
        motors: motor names. energy: integral |tau w| dt [J]. torque_sq: integral tau^2 dt.
        charge: integral I dt [A s]. current: estimated current at the record rate [A], (M, 23).
        total_energy [J], total_charge [A s].
    """

    motors: tuple[str, ...]
    energy: np.ndarray
    torque_sq: np.ndarray
    charge: np.ndarray
    current: np.ndarray
    total_energy: float
    total_charge: float


def motor_current(tau: np.ndarray, cfg: SimConfig) -> np.ndarray:
    """Estimated current [A] of each motor from its joint torque [N m], (..., 23)."""
    k = np.array([cfg.motor_constants[_group(n)] for n in c.MOTOR_NAMES])
    ratio = np.array([c.JOINTS[n].gear_ratio for n in c.MOTOR_NAMES])
    return np.abs(tau) / (ratio * k[:, 0] * k[:, 1]) + k[:, 2]


def energy_from_steps(tau: np.ndarray, w: np.ndarray, cfg: SimConfig, sub: int) -> Energy:
    """tau, w: (S, 23) at every physics step; current recorded every ``sub`` steps."""
    dt = cfg.timestep
    current = motor_current(tau, cfg)
    e = np.abs(tau * w).sum(axis=0) * dt
    charge = current.sum(axis=0) * dt
    return Energy(
        tuple(c.MOTOR_NAMES),
        e,
        (tau**2).sum(axis=0) * dt,
        charge,
        current[::sub],
        float(e.sum()),
        float(charge.sum()),
    )


def read_current_log(path: str) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """A real-robot log of joint currents: a ``time`` column [s] and, per joint, a column named
    after the joint or after its ALMemory key
    ``Device/SubDeviceList/<Joint>/ElectricCurrent/Sensor/Value`` [A]."""
    try:
        data = np.genfromtxt(
            path, delimiter=",", names=True, dtype=float, encoding="utf-8", deletechars=""
        )
    except (OSError, ValueError) as exc:
        raise ParameterError("current log", path, f"cannot be read as CSV ({exc})") from None
    names = data.dtype.names or ()
    if "time" not in names:
        raise ParameterError("current log", path, "needs a 'time' column in seconds")
    out = {}
    for joint in c.JOINT_NAMES:
        for col in (
            joint,
            f"Device/SubDeviceList/{joint}/ElectricCurrent/Sensor/Value",
            f"{joint}/ElectricCurrent",
        ):
            if col in names:
                out[joint] = np.atleast_1d(data[col]).astype(float)
    if not out:
        raise ParameterError("current log", path, "has no ElectricCurrent column of any joint")
    t = np.atleast_1d(data["time"]).astype(float)
    return t - t[0], out
