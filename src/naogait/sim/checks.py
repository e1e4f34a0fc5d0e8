"""Checks of the compiled robot model: its mass properties at a posture, and the thesis's MDH
forward kinematics against MuJoCo's (``naogait model``, ``naogait demo``)."""

from __future__ import annotations

import mujoco
import numpy as np

from naogait.model import constants as c
from naogait.model import fk
from naogait.model.inertial import CORRECTIONS, TOTAL_MASS
from naogait.sim.model import sim_model


def model_summary(q: np.ndarray) -> dict[str, object]:
    """Mass, COM above the sole midpoint [m] and counts, at NAOqi posture q [rad]."""
    sim = sim_model()
    data = mujoco.MjData(sim.mj)
    sim.set_posture(data, q)
    return {
        "robot": "Nao V5",
        "joints": c.N_JOINTS,
        "motors": len(c.MOTOR_NAMES),
        "bodies": sim.mj.nbody - 1,
        "total_mass_kg": TOTAL_MASS,
        "com_m": data.subtree_com[sim.torso_body].copy(),
        "torso_height_m": float(data.xpos[sim.torso_body, 2]),
        "inertial_corrections": len(CORRECTIONS),
    }


def mdh_vs_mujoco(n: int = 200, seed: int = 0) -> float:
    """Max |MDH - MuJoCo| over n random postures of the torso in the right sole frame [m or -]."""
    sim = sim_model()
    data = mujoco.MjData(sim.mj)
    rng = np.random.default_rng(seed)
    q = rng.uniform(c.LOWER, c.UPPER, size=(n, c.N_JOINTS))
    mdh = fk.leg_fk(q, "right").T_sole_torso
    sole = sim.id(mujoco.mjtObj.mjOBJ_SITE, "r_sole")
    err = 0.0
    for k in range(n):
        data.qpos[sim.qpos_idx] = q[k]
        mujoco.mj_kinematics(sim.mj, data)
        T_ws, T_wt = np.eye(4), np.eye(4)
        T_ws[:3, :3], T_ws[:3, 3] = data.site_xmat[sole].reshape(3, 3), data.site_xpos[sole]
        T_wt[:3, :3] = data.xmat[sim.torso_body].reshape(3, 3)
        T_wt[:3, 3] = data.xpos[sim.torso_body]
        err = max(err, float(np.abs(np.linalg.solve(T_ws, T_wt) - mdh[k]).max()))
    return err
