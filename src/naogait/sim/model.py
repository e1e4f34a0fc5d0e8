"""A compiled MuJoCo Nao with the index maps the simulation needs (built once, reused).

A model may weld still arm and head joints (``frozen``): the playback does so for every such
joint whose target never moves (``SimConfig.freeze_still_joints``), which removes up to 12 of
the 30 degrees of freedom and about a quarter of each physics step's cost
(docs/simulation.md, "Still joints").
"""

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
    """MuJoCo model plus index arrays (index -1: the joint is frozen, or has no motor).

    Attributes:
        model: the compiled ``mujoco.MjModel``.
        qpos_idx: qpos address of each NAOqi joint, shape (24,).
        qvel_idx: qvel address of each NAOqi joint, shape (24,).
        ctrl_idx: for each NAOqi joint, its actuator index, or -1 for RHipYawPitch (driven
            through the coupling) and frozen joints, (24,).
        torso_body: body id of the torso.
        frozen: the welded joints and their angles [rad], as (name, angle) pairs.
        armature: reflected rotor inertia of each NAOqi joint [kg m^2], (24,).
        damping: passive damping of each NAOqi joint [N m s/rad], (24,).
    """

    model: mujoco.MjModel
    qpos_idx: np.ndarray
    qvel_idx: np.ndarray
    ctrl_idx: np.ndarray
    torso_body: int
    frozen: tuple[tuple[str, float], ...]
    armature: np.ndarray
    damping: np.ndarray

    @property
    def moving(self) -> np.ndarray:
        """(24,) bool: the joint has a degree of freedom in this model."""
        return self.qpos_idx >= 0

    @property
    def actuated(self) -> np.ndarray:
        """(23,) bool over :data:`~naogait.model.constants.MOTOR_NAMES`: the motor has an
        actuator in this model (not frozen)."""
        names = dict(self.frozen)
        return np.array([n not in names for n in c.MOTOR_NAMES])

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
        Frozen joints keep their model angle.
        """
        q = np.asarray(q, dtype=float).copy()
        for name, angle in self.frozen:
            q[c.JOINT_INDEX[name]] = angle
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
        data.qpos[self.qpos_idx[self.moving]] = q[self.moving]
        data.ctrl[:] = q[self.ctrl_idx >= 0]
        mujoco.mj_forward(self.model, data)


@lru_cache(maxsize=16)
def sim_model(
    servo: ServoParams | None = None,
    timestep: float = TIMESTEP,
    frozen: tuple[tuple[str, float], ...] = (),
) -> SimModel:
    """Build (once per argument set) the simulation model, with ``frozen`` arm/head joints
    welded at the given angles [rad]."""
    servo = servo or ServoParams()
    model = mujoco.MjModel.from_xml_string(build_mjcf(servo, timestep, dict(frozen)))

    def index(kind: mujoco.mjtObj, name: str) -> int:
        return int(mujoco.mj_name2id(model, kind, name))

    jid = [index(mujoco.mjtObj.mjOBJ_JOINT, n) for n in c.JOINT_NAMES]
    ctrl = np.array([index(mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in c.JOINT_NAMES])
    order = np.argsort(ctrl[ctrl >= 0])
    if not np.array_equal(order, np.arange(len(order))):
        raise AssertionError("actuators must follow NAOqi joint order")
    return SimModel(
        model=model,
        qpos_idx=np.array([model.jnt_qposadr[j] if j >= 0 else -1 for j in jid]),
        qvel_idx=np.array([model.jnt_dofadr[j] if j >= 0 else -1 for j in jid]),
        ctrl_idx=ctrl,
        torso_body=index(mujoco.mjtObj.mjOBJ_BODY, "torso"),
        frozen=tuple(frozen),
        armature=np.array([servo.joint_armature(n) for n in c.JOINT_NAMES]),
        damping=np.array([servo.joint_damping(n) for n in c.JOINT_NAMES]),
    )
