"""The thesis's MDH forward model against MuJoCo's kinematics of the generated MJCF.

Tolerance everywhere: 1e-9 m on positions, 1e-9 on rotation-matrix entries (~1e-9 rad).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from naogait.model import constants as c
from naogait.model import fk, mapping, mdh
from naogait.model.inertial import load_printed
from naogait.sim.model import SimModel
from tests.conftest import mujoco_pose, random_postures

TOL = 1e-9
N_POSTURES = 250


def _mujoco_frames(sim: SimModel, q: np.ndarray) -> list[dict[str, np.ndarray]]:
    """World poses of every body and sole site at each posture, with a random torso pose."""
    data = mujoco.MjData(sim.mj)
    rng = np.random.default_rng(7)
    names = [sim.mj.body(i).name for i in range(1, sim.mj.nbody)]
    out = []
    for qk in q:
        quat = rng.normal(size=4)
        data.qpos[:3], data.qpos[3:7] = rng.normal(size=3), quat / np.linalg.norm(quat)
        data.qpos[sim.qpos_idx] = qk
        mujoco.mj_kinematics(sim.mj, data)
        frames = {n: mujoco_pose(sim, data, "body", n) for n in names}
        frames |= {s: mujoco_pose(sim, data, "site", s) for s in ("l_sole", "r_sole")}
        out.append(frames)
    return out


@pytest.fixture(scope="module")
def postures() -> np.ndarray:
    return random_postures(N_POSTURES, seed=42)


@pytest.fixture(scope="module")
def mj(sim: SimModel, postures: np.ndarray) -> list[dict[str, np.ndarray]]:
    return _mujoco_frames(sim, postures)


@pytest.mark.parametrize("support", ["right", "left"])
def test_legs_support_to_torso_and_swing_sole(
    support: str, postures: np.ndarray, mj: list[dict[str, np.ndarray]]
) -> None:
    pose = fk.leg_fk(postures, support)  # type: ignore[arg-type]
    sole, swing = ("r_sole", "l_sole") if support == "right" else ("l_sole", "r_sole")
    for k, frames in enumerate(mj):
        inv = np.linalg.inv(frames[sole])
        assert np.abs(inv @ frames["torso"] - pose.T_sole_torso[k]).max() < TOL
        assert np.abs(inv @ frames[swing] - pose.T_sole_swing[k]).max() < TOL


@pytest.mark.parametrize("side", ["right", "left"])
def test_arms_torso_to_wrist(side: str, postures: np.ndarray, mj: list) -> None:
    T = fk.arm_fk(postures, side, hand=False)  # type: ignore[arg-type]
    wrist = "r_wrist" if side == "right" else "l_wrist"
    for k, frames in enumerate(mj):
        assert np.abs(np.linalg.inv(frames["torso"]) @ frames[wrist] - T[k]).max() < TOL


def test_head_torso_to_head(postures: np.ndarray, mj: list) -> None:
    T = fk.head_fk(postures)
    for k, frames in enumerate(mj):
        assert np.abs(np.linalg.inv(frames["torso"]) @ frames["Head"] - T[k]).max() < TOL


# MDH frame i (1-based) of the right-support leg chain -> the NAOqi body it is fixed to.
# Support leg: the body ABOVE the joint (the chain runs foot -> torso); free leg: same name.
LEG_FRAME_BODY = {
    1: "RAnklePitch",
    2: "RTibia",
    3: "RThigh",
    4: "RHip",
    5: "RPelvis",
    6: "torso",
    7: "LPelvis",
    8: "LHip",
    9: "LThigh",
    10: "LTibia",
    11: "LAnklePitch",
    12: "l_ankle",
}
# Where the MDH origin is not the body's joint origin: its offset in the body frame [m].
# O2 is the ankle (bottom of the tibia), O3 the knee (bottom of the thigh), O6 = O_P the
# crossing of the HipYawPitch axes, 35 mm below the torso origin.
ORIGIN_OFFSET = {
    2: np.array([0.0, 0.0, -c.TIBIA_LENGTH]),
    3: np.array([0.0, 0.0, -c.THIGH_LENGTH]),
    6: np.array([0.0, 0.0, -mdh.P_BELOW_TORSO]),
}


def _snap(R: np.ndarray) -> np.ndarray:
    """links.json prints 1/sqrt(2) as 0.707107: restore the exact entries."""
    return np.sign(R) * np.where(np.abs(np.abs(R) - 0.707107) < 1e-6, 1 / np.sqrt(2), np.abs(R))


def test_every_leg_frame_matches_its_body_with_the_thesis_rotations(
    postures: np.ndarray, mj: list
) -> None:
    """Frame i = body b(i) rotated by the thesis's own appendix-B rotation R_i (links.json):
    checks the MDH table, the theta mapping and the appendix-B reference posture at once."""
    R_frame = {r["link"]: _snap(np.array(r["R_aldebaran_to_frame"])) for r in load_printed()}
    frames = mdh.leg_frames(mapping.leg_theta(postures))
    for k, mjf in enumerate(mj):
        T_w0 = mjf["r_sole"] @ fk.T_SOLE_0
        for i, body in LEG_FRAME_BODY.items():
            T_wi = T_w0 @ frames.T_0_i[k, i - 1]
            R_wb = mjf[body][:3, :3]
            assert np.abs(T_wi[:3, :3] - R_wb @ R_frame[str(i)].T).max() < TOL
            origin = mjf[body][:3, 3] + R_wb @ ORIGIN_OFFSET.get(i, np.zeros(3))
            assert np.abs(T_wi[:3, 3] - origin).max() < TOL


def test_reference_posture_matches_the_derived_geometry() -> None:
    """At NAOqi zero, O_P = (50, 0, 252.9) mm in frame 0 (kinematics.md section 6)."""
    frames = mdh.leg_frames(mapping.THETA_REF[None, :12])
    assert frames.T_0_P[0, :3, 3] == pytest.approx([0.05, 0.0, 0.2529], abs=1e-12)
    assert frames.T_0_P[0, :3, :3] == pytest.approx(fk.T_SOLE_0[:3, :3].T, abs=1e-12)


@settings(max_examples=200, deadline=None)
@given(st.floats(-1.14529, 0.740718))
def test_coupled_hipyawpitch_means_theta6_plus_theta7_is_180_degrees(hyp: float) -> None:
    q = np.zeros((1, c.N_JOINTS))
    q[0, c.joint_index("LHipYawPitch")] = q[0, c.joint_index("RHipYawPitch")] = hyp
    theta = mapping.leg_theta(q)[0]
    assert theta[5] + theta[6] == pytest.approx(math.pi, abs=1e-12)


_q = arrays(float, c.N_JOINTS, elements=st.floats(-1.0, 1.0))


@settings(max_examples=100, deadline=None)
@given(_q)
def test_mirror_is_an_involution_and_commutes_with_fk(q: np.ndarray) -> None:
    """mirror(mirror(q)) = q; FK of the mirrored posture = mirrored FK (1e-12)."""
    assert mapping.mirror_q(mapping.mirror_q(q)) == pytest.approx(q, abs=0)
    left = fk.leg_fk(q[None], "left").T_sole_swing[0]
    right = fk.leg_fk(mapping.mirror_q(q)[None], "right").T_sole_swing[0]
    assert left == pytest.approx(fk.mirror_transform(right), abs=1e-12)
    assert fk.arm_fk(q[None], "left")[0] == pytest.approx(
        fk.mirror_transform(fk.arm_fk(mapping.mirror_q(q)[None], "right")[0]), abs=1e-12
    )


def test_leg_q_inverts_leg_theta() -> None:
    q = random_postures(50, seed=3)
    back = mapping.leg_q(mapping.leg_theta(q))
    for name, values in back.items():
        assert values == pytest.approx(q[:, c.joint_index(name)], abs=1e-14)


def test_fk_rejects_wrong_shapes() -> None:
    with pytest.raises(ValueError, match="shape"):
        fk.leg_fk(np.zeros((3, 12)), "right")
