"""The robot's plain-Python leg kinematics (naogait.engine.legs) against naogait's vectorised
ones (an independent implementation in NumPy, and the thesis's MDH chain for the forward
model): forward kinematics to 1e-12 m, the closed-form IK to 1e-9 rad, the coupled 11-DOF IK
to 2e-6 rad (both take their Jacobian by a 1e-7-rad finite difference, whose rounding,
1e-16 / 1e-7, turns the minimum-norm correction by up to 1e-9 of itself: measured over 3000
engine-like poses, 99.9 % agree within 9e-9 rad; 3 in 3000, whose HipYawPitch mismatch starts
at 0.4-1.0 rad, converge (|mismatch| < 1e-12 in both) to points of the solution set up to
1.3e-6 rad apart, the rounding having parted the iterates along the way), and the same
refusals."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from naogait.engine import legs
from naogait.engine.motion import body_spec
from naogait.errors import UnreachableError
from naogait.kinematics import coupled_ik as cik
from naogait.kinematics.leg_ik import leg_fk, leg_ik
from naogait.model import constants as c
from naogait.model import fk
from naogait.model.posture import posture

BODY = body_spec(posture("walk_init"), posture("walk_init"))
SIDES = ("left", "right")


def _leg_q(rng: np.random.Generator, side: str) -> list[float]:
    lo = np.array([c.JOINTS[n].lower for n in c.LEG_JOINTS[side]])
    hi = np.array([c.JOINTS[n].upper for n in c.LEG_JOINTS[side]])
    return (lo + (hi - lo) * rng.uniform(0.1, 0.9, 6)).tolist()  # type: ignore[no-any-return]


def test_the_constants_are_the_vectorised_solvers() -> None:
    assert (legs.FD_STEP, legs.W_TORSO_YAW, legs.GROUNDED_GAIN, legs.GROUNDED_HEIGHT) == (
        cik._FD_STEP,
        cik.W_TORSO_YAW,
        cik.GROUNDED_GAIN,
        cik.GROUNDED_HEIGHT,
    )


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(SIDES))
def test_forward_kinematics_is_the_mdh_chain(seed: int, side: str) -> None:
    """The ankle in the torso from the plain chain = the MDH model's sole -> torso, inverted
    and raised by the foot height (1e-12 m, 1e-12 in the rotation)."""
    q6 = _leg_q(np.random.default_rng(seed), side)
    q = posture("walk_init").copy()
    for k, name in enumerate(c.LEG_JOINTS[side]):
        q[c.JOINT_INDEX[name]] = q6[k]
    T_st = fk.leg_fk(q[None], side).T_sole_torso[0]  # type: ignore[arg-type]
    T_ts = np.linalg.inv(T_st)
    R, p = legs.leg_fk(q6, side, BODY)
    assert np.abs(np.array(R) - T_ts[:3, :3]).max() < 1e-12
    assert np.abs(np.array(p) - (T_ts[:3, 3] + T_ts[:3, 2] * c.FOOT_HEIGHT)).max() < 1e-12


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(SIDES))
def test_inverse_kinematics_is_the_vectorised_one(seed: int, side: str) -> None:
    """Round trip and equality with naogait.kinematics.leg_ik (1e-9 rad)."""
    q6 = _leg_q(np.random.default_rng(seed), side)
    T = leg_fk(np.array([q6]), side)  # type: ignore[arg-type]
    R, p = T[0, :3, :3].tolist(), T[0, :3, 3].tolist()
    mine = np.array(legs.leg_ik(R, p, side, BODY))
    theirs = leg_ik(T, side).q[0]  # type: ignore[arg-type]
    assert np.abs(mine - theirs).max() < 1e-9
    assert np.abs(mine - np.array(q6)).max() < 1e-9  # inside the limits: the physical branch


def test_an_unreachable_ankle_is_refused_by_both() -> None:
    R, p = np.eye(3).tolist(), [0.0, 0.05, -0.085 - 0.21]  # 0.21 m below the hip: too far
    with pytest.raises(legs.Unreachable):
        legs.leg_ik(R, p, "left", BODY)
    T = np.eye(4)
    T[:3, 3] = p
    with pytest.raises(UnreachableError):
        leg_ik(T[None], "left")


def _pose(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = legs.rz(yaw)
    T[:3, 3] = (x, y, z)
    return T


@settings(max_examples=40, deadline=None)  # sampled: 3000 poses measured (module docstring)
@given(
    st.floats(-0.06, 0.06),
    st.floats(0.08, 0.14),
    st.floats(-0.4, 0.4),
    st.floats(0.0, 0.03),
    st.floats(-0.3, 0.3),
    st.booleans(),
    st.floats(0.28, 0.32),
)
def test_the_coupled_ik_is_the_vectorised_one(
    dx: float, sep: float, turn: float, lift: float, torso_yaw: float, left: bool, h: float
) -> None:
    """Engine-like poses (the swing sole dx ahead, sep aside, turned, lifted; the torso
    turned between them): the same legs as solve_coupled with the grounded relaxation and the
    coupling exact (2e-6 rad, module docstring: both converged, on points of the redundant
    solution set that the finite differences' rounding can part by up to 1.3e-6 rad)."""
    sign = -1.0 if left else 1.0  # the free foot is on the other side of the support one
    T_t = _pose(dx / 2, sign * sep / 2, h, torso_yaw)
    T_s = _pose(0.0, 0.0, c.FOOT_HEIGHT, 0.0)
    T_f = _pose(dx, sign * sep, lift + c.FOOT_HEIGHT, turn)
    grounded = float(np.exp(-lift / cik.GROUNDED_HEIGHT))
    T_l, T_r = (T_s, T_f) if left else (T_f, T_s)
    try:
        ref = cik.solve_coupled(
            T_t[None], T_l[None], T_r[None], np.array([left]), grounded=np.array([grounded]),
            neighbours=False,
        )  # fmt: skip
    except UnreachableError:
        with pytest.raises(legs.Unreachable):
            _plain(T_t, T_s, T_f, left, grounded)
        return
    q_l, q_r = _plain(T_t, T_s, T_f, left, grounded)
    assert q_l[0] == q_r[0]
    assert np.abs(np.array(q_l) - ref.q_left[0]).max() < 2e-6
    assert np.abs(np.array(q_r) - ref.q_right[0]).max() < 2e-6


def _plain(
    T_t: np.ndarray, T_s: np.ndarray, T_f: np.ndarray, left: bool, grounded: float
) -> tuple[list[float], list[float]]:
    def rp(T: np.ndarray) -> tuple[list[list[float]], list[float]]:
        return T[:3, :3].tolist(), T[:3, 3].tolist()

    side = "left" if left else "right"
    return legs.coupled_ik(rp(T_t), rp(T_s), rp(T_f), side, grounded, BODY)


@settings(max_examples=50, deadline=None)
@given(st.floats(-3.2, 3.2), st.floats(-1.6, 1.6), st.floats(-3.2, 3.2),
       st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3))  # fmt: skip
def test_rotate_zyx_is_the_matrix_product(
    yaw: float, pitch: float, roll: float, v: list[float]
) -> None:
    """Rz Ry Rx v one axis at a time = the product of the three matrices (1e-15)."""
    R = legs.mul(legs.mul(legs.rz(yaw), legs.ry(pitch)), legs.rx(roll))
    assert (
        np.abs(np.array(legs.rotate_zyx(yaw, pitch, roll, v)) - np.array(legs.apply(R, v))).max()
        < 1e-15
    )
