"""Shared fixtures: the compiled MuJoCo model, built once per test session."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from naogait.model import constants as c
from naogait.sim.model import SimModel, sim_model


@pytest.fixture(scope="session")
def sim() -> SimModel:
    return sim_model()


def random_postures(n: int, seed: int) -> np.ndarray:
    """n NAOqi postures uniformly inside the joint limits [rad], shape (n, 24)."""
    return np.random.default_rng(seed).uniform(c.LOWER, c.UPPER, size=(n, c.N_JOINTS))


def mujoco_pose(sim: SimModel, data: mujoco.MjData, kind: str, name: str) -> np.ndarray:
    """World pose (4, 4) of a body or site after mj_kinematics."""
    T = np.eye(4)
    if kind == "site":
        i = sim.id(mujoco.mjtObj.mjOBJ_SITE, name)
        T[:3, :3], T[:3, 3] = data.site_xmat[i].reshape(3, 3), data.site_xpos[i]
    else:
        i = sim.id(mujoco.mjtObj.mjOBJ_BODY, name)
        T[:3, :3], T[:3, 3] = data.xmat[i].reshape(3, 3), data.xpos[i]
    return T
