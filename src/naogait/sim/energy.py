"""Energy and estimated motor currents of a simulated walk, and charge per step and phase.

Per motor, from the actuator torque tau [N m] and the joint velocity w [rad/s] at every physics
step: mechanical power tau w [W], energy E = integral |tau w| dt [J], and integral tau^2 dt
[N^2 m^2 s]. Current: the motor model of :func:`naogait.model.actuation.motor_current`
(direction-dependent gearbox efficiency, torque constant, no-load current; estimates, no
torque constant is published for the Nao's motors). Charge = integral I dt [A s].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.model import constants as c
from naogait.model.actuation import MotorParams, motor_current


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

    @property
    def leg_motors(self) -> np.ndarray:
        """Indices of the leg motors in :attr:`motors`."""
        legs = set(c.ALL_LEG_JOINTS)
        return np.array([k for k, n in enumerate(self.motors) if n in legs])


def energy_from_steps(
    tau: np.ndarray, w: np.ndarray, dt: float, motors: MotorParams, sub: int
) -> Energy:
    """tau, w: (S, 23) at every physics step of ``dt`` [s]; current recorded every ``sub``."""
    current = motor_current(tau, w, motors)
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


def charge_between(
    t: np.ndarray, current: np.ndarray, t0: np.ndarray, t1: np.ndarray
) -> np.ndarray:
    """Charge [A s] of each column of ``current`` (M, J) sampled at times ``t`` (M,) over the
    intervals [t0_k, t1_k), (K, J) (rectangle rule on the sample spacing)."""
    dt = np.gradient(t) if len(t) > 1 else np.ones(1)
    csum = np.vstack([np.zeros(current.shape[1]), np.cumsum(current * dt[:, None], axis=0)])
    a = np.searchsorted(t, t0, side="left")
    b = np.searchsorted(t, t1, side="left")
    return csum[b] - csum[a]


@dataclass(frozen=True)
class PhaseCharge:
    """Charge per step [A s] (steps, motors), split into its double-support part and its
    single-support part, plus the phases before the first and after the last step."""

    step_total: np.ndarray
    step_double: np.ndarray
    step_single: np.ndarray
    before: np.ndarray
    after: np.ndarray


def charge_per_phase(
    t: np.ndarray,
    current: np.ndarray,
    t_start: np.ndarray,
    t_lift: np.ndarray,
    t_end: np.ndarray,
) -> PhaseCharge:
    """Split the charge of currents (M, J) at times t (M,) by the steps' phases: double
    support [t_start, t_lift), single support [t_lift, t_end), before and after the steps."""
    dbl = charge_between(t, current, t_start, t_lift)
    sgl = charge_between(t, current, t_lift, t_end)
    before = charge_between(t, current, np.array([-np.inf]), t_start[:1])[0]
    after = charge_between(t, current, t_end[-1:], np.array([np.inf]))[0]
    return PhaseCharge(dbl + sgl, dbl, sgl, before, after)
