"""A compiled MuJoCo Nao with the index maps the simulation needs (built once, reused)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mujoco
import numpy as np

from naogait.model import constants as c
from naogait.model import fk
from naogait.model.actuation import ServoParams
from naogait.model.mjcf import TIMESTEP, build_mjcf


@dataclass(frozen=True)
class SimModel:
    """MuJoCo model plus index arrays.

    Attributes:
        model: the compiled ``mujoco.MjModel``.
        qpos_idx: qpos address of each NAOqi joint, shape (24,).
        qvel_idx: qvel address of each NAOqi joint, shape (24,).
        ctrl_idx: for each NAOqi joint, its actuator index, or -1 for RHipYawPitch, (24,).
        torso_body: body id of the torso.
    """

    model: mujoco.MjModel
    qpos_idx: np.ndarray
    qvel_idx: np.ndarray
    ctrl_idx: np.ndarray
    torso_body: int

    def id(self, kind: mujoco.mjtObj, name: str) -> int:
        """Id of a named MuJoCo object; KeyError if absent."""
        i = int(mujoco.mj_name2id(self.model, kind, name))
        if i < 0:
            raise KeyError(name)
        return i

    def set_posture(self, data: mujoco.MjData, q: np.ndarray) -> None:
        """Put the robot at NAOqi posture q [rad] with both soles flat on the floor.

        The torso is placed so that the lower sole touches z = 0 with the feet flat; the
        targets of the servos are set to q (LHipYawPitch drives both HipYawPitch joints).
        """
        q = np.asarray(q, dtype=float)
        mujoco.mj_resetData(self.model, data)
        pose = fk.leg_fk(q[None], "right")
        T_sole_torso = pose.T_sole_torso[0]
        # Mid-point of the feet under the origin, right sole flat: world = right sole frame.
        swing = pose.T_sole_swing[0, :3, 3]
        offset = np.array([swing[0] / 2, swing[1] / 2, 0.0])
        data.qpos[:3] = T_sole_torso[:3, 3] - offset
        quat = np.empty(4)
        mujoco.mju_mat2Quat(quat, T_sole_torso[:3, :3].ravel())
        data.qpos[3:7] = quat
        data.qpos[self.qpos_idx] = q
        data.ctrl[:] = q[self.ctrl_idx >= 0]
        mujoco.mj_forward(self.model, data)


@lru_cache(maxsize=8)
def sim_model(servo: ServoParams | None = None, timestep: float = TIMESTEP) -> SimModel:
    """Build (once per argument set) the simulation model."""
    model = mujoco.MjModel.from_xml_string(build_mjcf(servo, timestep))
    jid = [int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n)) for n in c.JOINT_NAMES]
    ctrl = np.array(
        [int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, n)) for n in c.JOINT_NAMES]
    )
    order = np.argsort(ctrl[ctrl >= 0])
    if not np.array_equal(order, np.arange(len(order))):
        raise AssertionError("actuators must follow NAOqi joint order")
    return SimModel(
        model=model,
        qpos_idx=np.array([model.jnt_qposadr[j] for j in jid]),
        qvel_idx=np.array([model.jnt_dofadr[j] for j in jid]),
        ctrl_idx=ctrl,
        torso_body=int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")),
    )
