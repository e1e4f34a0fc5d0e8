"""The loaded identification excitation (docs/sysid.md, "The one-foot recording"): the robot
on the floor shifts its weight onto one foot, lifts the other :data:`LIFT_HEIGHT` off the
floor, moves its centre of mass slowly about over the support sole, lowers the foot and shifts
back; then the same on the other foot.

Every leg servo then carries a gravity load that changes slowly and widely: the support leg's
the whole body above each joint (at most 2.64 N m at its hip roll, 2.03 at its ankle pitch,
1.5 at its knee), the free leg's its own weight, so each servo's sag ``tau / kp`` sweeps
several encoder counts — where on a stand the hip rolls and ankles sag under a tenth of one
("Where a servo's kp shows"). The motion is quasi-static: the CoM's acceleration is at most
``(2 pi f)^2 a`` = 0.01 m/s^2 (0.1 % of g), its ZMP within 0.3 mm of its ground projection.

The postures: the torso upright :data:`RAISE` above the stand posture's height, the CoM
placed over its target by the torso's horizontal position (the inverse dynamics' CoM, four
fixed-point iterations, 0.1 mm), the torso rolled :data:`TORSO_ROLL` toward the support
(a hip hike), the free sole lifted straight up from its place (it stays in its lane: the
soles 2 cm apart as in the stand posture, never over each other), the legs from the
coupled 11-DOF inverse kinematics (:mod:`naogait.kinematics.coupled_ik`), the arms as in
:data:`STAND_POSTURE`. The world is the midpoint between the soles, x forward, z up.
"""

from __future__ import annotations

import math
from typing import Final

import numpy as np

from naogait.dynamics.newton_euler import inverse_dynamics
from naogait.errors import ParameterError
from naogait.kinematics.coupled_ik import legs_to_q, solve_coupled
from naogait.model import constants as c
from naogait.model import fk
from naogait.model.posture import posture
from naogait.sysid.excitation import TICK

#: The posture the robot starts and ends in, on both feet.
STAND_POSTURE: Final = "walk_init"
#: Phases [s]: the hold on both feet, the weight shift, the foot's lift (and lowering), the
#: CoM's excursions on one foot, their fade in and out.
HOLD: Final = 1.0
SHIFT: Final = 3.0
LIFT: Final = 1.5
EXCITE: Final = 20.0
FADE: Final = 2.0
#: How high the free sole rises [m].
LIFT_HEIGHT: Final = 0.02
#: The torso this much [m] above the stand posture's height: the knees straighter, the
#: support knee's load at most 1.5 N m (1.8 at the stand posture's height, 2.3 at 1.5 cm
#: below it: a worn knee's limit is 2.2), the legs still within reach.
RAISE: Final = 0.005
#: The torso rolls this much [rad] toward the support side with the weight shift (a hip
#: hike: the support leg's hip roll stays 0.18 rad inside its range, 0.03 upright).
TORSO_ROLL: Final = 0.1
#: The CoM's centre over the support sole's ankle (x forward, y outward) [m], its
#: excursions' half amplitudes [m] and frequencies [Hz] (x, y).
COM_CENTRE: Final = (0.015, -0.012)
COM_AMPLITUDE: Final = (0.025, 0.01)
COM_FREQUENCY: Final = (0.1, 0.15)
#: The order of the stances.
STANCES: Final = ("left", "right")
_ITERATIONS = 4


def _blend(u: np.ndarray) -> np.ndarray:
    """0 -> 1 with zero slope at both ends (u clipped to [0, 1])."""
    return 0.5 - 0.5 * np.cos(math.pi * np.clip(u, 0.0, 1.0))


def _sole_poses(q0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The left and right soles' world poses (4, 4) of the stand posture (the world at their
    midpoint)."""
    T_l_r = fk.leg_fk(q0[None], "left").T_sole_swing[0]
    mid = 0.5 * T_l_r[:3, 3]
    T_l, T_r = np.eye(4), T_l_r.copy()
    T_l[:3, 3] -= mid
    T_r[:3, 3] -= mid
    return T_l, T_r


def _stance_path(side: str, com0: np.ndarray, sole: np.ndarray) -> tuple[np.ndarray, ...]:
    """One stance's CoM targets (N, 2) [m], free-sole heights (N,) [m] and how far (N,) in
    [0, 1] the weight has shifted (the torso's roll)."""
    sign = 1.0 if side == "left" else -1.0
    centre = sole[:2, 3] + np.array([COM_CENTRE[0], sign * COM_CENTRE[1]])
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []

    def steps(duration: float) -> np.ndarray:
        return np.arange(1, round(duration / TICK) + 1) * TICK

    n = round(HOLD / TICK)
    parts.append((np.tile(com0, (n, 1)), np.zeros(n), np.zeros(n)))
    s = _blend(steps(SHIFT) / SHIFT)
    parts.append((com0 + s[:, None] * (centre - com0), np.zeros(len(s)), s))
    u = steps(LIFT) / LIFT
    up, ones = LIFT_HEIGHT * _blend(u), np.ones(len(u))
    parts.append((np.tile(centre, (len(u), 1)), up, ones))
    t = steps(EXCITE)
    fade = _blend(np.minimum(t, EXCITE - t) / FADE)
    ax, ay = COM_AMPLITUDE
    fx, fy = COM_FREQUENCY
    wob = np.c_[ax * np.sin(2 * math.pi * fx * t), sign * ay * np.sin(2 * math.pi * fy * t)]
    parts.append((centre + fade[:, None] * wob, np.full(len(t), LIFT_HEIGHT), np.ones(len(t))))
    parts.append((np.tile(centre, (len(u), 1)), up[::-1].copy(), ones))
    parts.append((centre + s[:, None] * (com0 - centre), np.zeros(len(s)), 1.0 - s))
    return tuple(np.concatenate([p[k] for p in parts]) for k in range(3))


def _rolled(roll: np.ndarray) -> np.ndarray:
    """Rotations (N, 3, 3) about x by ``roll`` (N,) [rad]."""
    R = np.zeros((len(roll), 3, 3))
    R[:, 0, 0] = 1.0
    R[:, 1, 1], R[:, 1, 2] = np.cos(roll), -np.sin(roll)
    R[:, 2, 1], R[:, 2, 2] = np.sin(roll), np.cos(roll)
    return R


def postures(
    com_xy: np.ndarray,
    heights: np.ndarray,
    lean: np.ndarray,
    support_left: np.ndarray,
    q0: np.ndarray,
) -> np.ndarray:
    """The 24 angles (N, 24) [rad] that put the CoM over ``com_xy`` (N, 2) [m] with the free
    sole ``heights`` (N,) [m] above its place on the floor (``support_left`` (N,): which foot
    stands), the torso :data:`RAISE` above ``q0``'s height and rolled ``lean`` (N,) of
    :data:`TORSO_ROLL` toward the support side (module docstring)."""
    n = len(com_xy)
    T_l, T_r = _sole_poses(q0)
    z = float(fk.leg_fk(q0[None], "left").T_sole_torso[0, 2, 3]) + RAISE
    lift = np.zeros((n, 4, 4))
    lift[:, 2, 3] = heights
    T_wl = T_l + np.where(support_left[:, None, None], 0.0, lift)
    T_wr = T_r + np.where(support_left[:, None, None], lift, 0.0)
    T_wt = np.tile(np.eye(4), (n, 1, 1))
    T_wt[:, :3, :3] = _rolled(np.where(support_left, -1.0, 1.0) * TORSO_ROLL * lean)
    T_wt[:, :2, 3], T_wt[:, 2, 3] = com_xy, z
    T_sup = np.where(support_left[:, None, None], T_wl, T_wr)
    zero = np.zeros((n, c.N_JOINTS))
    for _ in range(_ITERATIONS):
        ik = solve_coupled(T_wt, T_wl @ fk.T_SOLE_ANKLE, T_wr @ fk.T_SOLE_ANKLE, support_left,
                           neighbours=False)  # fmt: skip
        if not ik.converged.all():
            raise ParameterError("one-foot excitation", "posture", "is out of the legs' reach")
        q = legs_to_q(ik.q_left, ik.q_right, q0)
        com = inverse_dynamics(q, zero, zero, support_left, T_sup).com
        T_wt[:, :2, 3] += com_xy - com[:, :2]
    return q


def one_foot_excitation(
    stances: tuple[str, ...] = STANCES, q_stand: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The times (N,) [s], the 24 joints' targets (N, 24) [rad] and which foot is the support
    (N,) (True: the left) of the one-foot excitation (module docstring) on each of
    ``stances`` in turn, from and back to ``q_stand`` (default :data:`STAND_POSTURE`)."""
    q0 = posture(STAND_POSTURE).copy() if q_stand is None else np.asarray(q_stand, float).copy()
    for s in stances:
        if s not in ("left", "right"):
            raise ParameterError("stance", s, "must be left or right")
    T_l, T_r = _sole_poses(q0)
    zero = np.zeros((1, c.N_JOINTS))
    com0 = inverse_dynamics(q0[None], zero, zero, np.array([True]), T_l[None]).com[0, :2]
    coms, heights, leans = [com0[None]], [np.zeros(1)], [np.zeros(1)]
    sides = [np.ones(1, bool)]
    for s in stances:
        com, h, f = _stance_path(s, com0, T_l if s == "left" else T_r)
        coms.append(com)
        heights.append(h)
        leans.append(f)
        sides.append(np.full(len(h), s == "left"))
    n = round(HOLD / TICK)  # the last hold on both feet
    com_xy = np.concatenate([*coms, np.tile(com0, (n, 1))])
    support = np.concatenate([*sides, np.ones(n, bool)])
    rest = np.zeros(n)
    q = postures(com_xy, np.concatenate([*heights, rest]), np.concatenate([*leans, rest]),
                 support, q0)  # fmt: skip
    return np.arange(len(q)) * TICK, q, support


def free_sole_height(q: np.ndarray, support_left: np.ndarray) -> np.ndarray:
    """How high [m] (N,) the free sole of postures ``q`` (N, 24) stands above the support
    sole's plane (``support_left`` (N,): which foot supports)."""
    left = fk.leg_fk(q, "left").T_sole_swing[:, 2, 3]
    right = fk.leg_fk(q, "right").T_sole_swing[:, 2, 3]
    return np.where(support_left, left, right)


__all__ = [
    "COM_AMPLITUDE",
    "COM_CENTRE",
    "COM_FREQUENCY",
    "LIFT_HEIGHT",
    "STANCES",
    "TORSO_ROLL",
    "free_sole_height",
    "one_foot_excitation",
    "postures",
]
