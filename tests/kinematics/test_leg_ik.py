"""Closed-form leg IK: FK∘IK and IK∘FK round trips, all branches, reach errors.

Tolerances: 1e-9 m / 1e-9 (rotation entries) for FK∘IK, 1e-9 rad for IK∘FK.
"""

from __future__ import annotations

import numpy as np
import pytest

from naogait.kinematics.leg_ik import (
    UnreachableError,
    leg_fk,
    leg_ik,
    leg_ik_branches,
    limit_excess,
)
from naogait.model import constants as c
from naogait.model import fk

SIDES = ("left", "right")


def _random_leg(side: str, n: int, seed: int) -> np.ndarray:
    names = c.LEG_JOINTS[side]
    lo = np.array([c.JOINTS[j].lower for j in names])
    hi = np.array([c.JOINTS[j].upper for j in names])
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, 6))


@pytest.mark.parametrize("side", SIDES)
def test_leg_fk_matches_the_thesis_mdh_model(side: str) -> None:
    """The IK's own forward chain equals the MDH FK (torso -> swing ankle), 1e-12."""
    q = _random_leg(side, 300, 1)
    Q = np.zeros((300, c.N_JOINTS))
    for k, name in enumerate(c.LEG_JOINTS[side]):
        Q[:, c.JOINT_INDEX[name]] = q[:, k]
    pose = fk.leg_fk(Q, "right" if side == "left" else "left")
    T = np.linalg.solve(pose.T_sole_torso, pose.T_sole_swing)
    T[:, :3, 3] += T[:, :3, 2] * c.FOOT_HEIGHT
    assert np.abs(leg_fk(q, side) - T).max() < 1e-12


@pytest.mark.parametrize("side", SIDES)
def test_fk_of_ik_is_identity_on_1000_random_reachable_poses(side: str) -> None:
    T = leg_fk(_random_leg(side, 1000, 2), side)
    assert np.abs(leg_fk(leg_ik(T, side).q, side) - T).max() < 1e-9


@pytest.mark.parametrize("side", SIDES)
def test_every_branch_is_a_solution(side: str) -> None:
    T = leg_fk(_random_leg(side, 1000, 3), side)
    branches = leg_ik_branches(T, side)
    assert branches.shape == (1000, 8, 6)
    for k in range(8):
        assert np.abs(leg_fk(branches[:, k], side) - T).max() < 1e-9
    assert np.all(branches[:, :4, 3] >= 0) and np.all(branches[:, 4:, 3] <= 0)  # knee sign


@pytest.mark.parametrize("side", SIDES)
def test_ik_of_fk_recovers_the_angles_on_the_chosen_branch(side: str) -> None:
    """Knee forward and within limits: the solution is unique and recovered (1e-9 rad)."""
    q = _random_leg(side, 3000, 4)
    q = q[q[:, 3] > 1e-3]
    sol = leg_ik(leg_fk(q, side), side)
    assert np.abs(sol.q - q).max() < 1e-9
    assert np.all(limit_excess(sol.q, side) == 0)


def test_unreachable_target_names_time_and_distance() -> None:
    T = leg_fk(np.zeros((5, 6)), "left")
    T[3, 2, 3] -= 0.01  # 10 mm below the stretched leg
    with pytest.raises(UnreachableError) as err:
        leg_ik(T, "left", t=np.array([0.0, 0.01, 0.02, 0.03, 0.04]))
    assert err.value.time == pytest.approx(0.03)
    assert err.value.excess == pytest.approx(0.01, abs=1e-4)
    assert "left leg target at t = 0.030 s is 10.0" in str(err.value)


def test_targets_outside_the_limits_are_reported_per_joint() -> None:
    q = np.zeros((1, 6))
    q[0, 1] = 1.0  # LHipRoll beyond its 0.79 rad upper limit
    sol = leg_ik(leg_fk(q, "left"), "left")
    excess = limit_excess(sol.q, "left")[0]
    assert excess[1] == pytest.approx(1.0 - c.JOINTS["LHipRoll"].upper, abs=1e-9)
    assert np.all(np.delete(excess, 1) == 0)
