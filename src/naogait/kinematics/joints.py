"""Joint trajectories of a whole gait: legs from the coupled IK, arms, head; limit checks.

Support foot per sample: the standing foot in single support; in a double-support phase the
foot that will stand in the coming single support (it takes the weight); before the first
step the first support foot, after the last step the last one.

Derivatives: ``qd`` and ``qdd`` by second-order central differences on the sample times
(``numpy.gradient``, one-sided at the ends).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.gait.trajectory import PHASES, GaitTrajectory, poses
from naogait.kinematics.coupled_ik import (
    WEIGHTS_5_5,
    WEIGHTS_FREE_YAW,
    CoupledIK,
    legs_to_q,
    solve_coupled,
)
from naogait.model import constants as c
from naogait.model.posture import posture


@dataclass(frozen=True)
class LimitViolation:
    """One joint outside a limit: ``kind`` is "position" [rad] or "velocity" [rad/s]; the
    first sample of the violating run (``time`` [s]), the worst ``value`` and the ``limit``."""

    joint: str
    kind: str
    time: float
    value: float
    limit: float

    def __str__(self) -> str:
        unit = "rad" if self.kind == "position" else "rad/s"
        return (
            f"{self.joint} {self.kind} {self.value:.4g} {unit} at t = {self.time:.2f} s "
            f"(limit {self.limit:.4g} {unit})"
        )


@dataclass(frozen=True)
class JointTrajectory:
    """Joint angles of a walk, NAOqi order (N, 24) [rad], with derivatives.

    Attributes:
        t: times [s], (N,).
        q, qd, qdd: angles [rad], velocities [rad/s], accelerations [rad/s^2], (N, 24).
        support_left: (N,) bool, True where the left foot supports.
        ik: the coupled-IK result (residual (5.5), HipYawPitch mismatch (5.2)).
        violations: position and velocity limit violations.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    support_left: np.ndarray
    ik: CoupledIK
    violations: tuple[LimitViolation, ...]


def support_is_left(traj: GaitTrajectory) -> np.ndarray:
    """Support foot per sample (True = left), see the module docstring."""
    s = traj.schedule
    t = traj.t
    k = np.clip(np.searchsorted(s.t_end, t, side="right"), 0, traj.params.ns - 1)
    swing_left = np.array([sw == "left" for sw in s.swing])[k]
    left = ~swing_left
    left[traj.phase == PHASES.index("left")] = True
    left[traj.phase == PHASES.index("right")] = False
    return left


def arm_swing(traj: GaitTrajectory, amplitude: float, base: np.ndarray) -> np.ndarray:
    """Shoulder pitches [rad], (N, 2) (left, right), swinging opposite to the legs: an arm goes
    back (pitch up) as its own foot goes forward, by ``amplitude`` [rad] per stride S."""
    stride = max(traj.params.dx_p, 1e-9)
    lead = (traj.lfoot.pos[:, 0] - traj.rfoot.pos[:, 0]) / stride
    if traj.params.dx_p == 0.0:
        lead = np.zeros_like(lead)
    left = base[c.JOINT_INDEX["LShoulderPitch"]] + amplitude * lead
    right = base[c.JOINT_INDEX["RShoulderPitch"]] - amplitude * lead
    return np.stack([left, right], axis=1)


def check_trajectory(t: np.ndarray, q: np.ndarray, qd: np.ndarray) -> tuple[LimitViolation, ...]:
    """Every run of samples outside a position or velocity limit, one entry per run."""
    found: list[LimitViolation] = []
    checks = (
        ("position", q, c.LOWER, c.UPPER),
        ("velocity", qd, -c.MAX_VELOCITY, c.MAX_VELOCITY),
    )
    for kind, x, lo, hi in checks:
        for j, name in enumerate(c.JOINT_NAMES):
            for bound, bad in ((lo[j], x[:, j] < lo[j]), (hi[j], x[:, j] > hi[j])):
                if not bad.any():
                    continue
                edges = np.flatnonzero(np.diff(np.r_[0, bad.astype(int), 0]))
                for a, b in zip(edges[::2], edges[1::2], strict=True):
                    seg = x[a:b, j]
                    worst = seg.min() if bound == lo[j] else seg.max()
                    found.append(
                        LimitViolation(name, kind, float(t[a]), float(worst), float(bound))
                    )
    return tuple(sorted(found, key=lambda v: (v.time, v.joint)))


def gait_joints(
    traj: GaitTrajectory,
    arm_amplitude: float = 0.0,
    arms_posture: str = "walk_init",
) -> JointTrajectory:
    """Joint trajectory of a gait (see the module docstring).

    Args:
        traj: a sampled gait.
        arm_amplitude: shoulder-pitch swing per stride [rad] (0: arms fixed).
        arms_posture: posture whose arm and head angles are used.
    """
    left = support_is_left(traj)
    weights = WEIGHTS_FREE_YAW if traj.params.free_foot_yaw else WEIGHTS_5_5
    ik = solve_coupled(
        traj.T_world_torso, poses(traj.lfoot), poses(traj.rfoot), left, weights, traj.t
    )
    base = posture(arms_posture).copy()
    for side in ("left", "right"):
        for name in c.LEG_JOINTS[side]:
            base[c.JOINT_INDEX[name]] = 0.0
    q = legs_to_q(ik.q_left, ik.q_right, base)
    if arm_amplitude:
        sw = arm_swing(traj, arm_amplitude, base)
        q[:, c.JOINT_INDEX["LShoulderPitch"]] = sw[:, 0]
        q[:, c.JOINT_INDEX["RShoulderPitch"]] = sw[:, 1]
    t = traj.t
    qd = np.gradient(q, t, axis=0, edge_order=2)
    qdd = np.gradient(qd, t, axis=0, edge_order=2)
    return JointTrajectory(t, q, qd, qdd, left, ik, check_trajectory(t, q, qd))
