"""The robot on a stand, as identification simulates it: naogait's MuJoCo Nao with the torso
held in the air (no free joint; the legs hang free of the floor) and the encoder of one joint
as the only sensor, for :mod:`mujoco.sysid`'s model specs (``MjSpec``).

The servo law is the simulation's (:mod:`naogait.sim.controls`): ``kp (q* - q) + kd (dq* - dq)``
capped at the torque limit, with the targets q* [rad] on the 10-ms DCM grid linearly
interpolated between samples (dq* their slope); MuJoCo's position actuators take it as
``ctrl = q* + kd dq* / kp`` (:func:`stand_controls`, per candidate model: its own kp, kd).
"""

from __future__ import annotations

from typing import Final

import mujoco
import numpy as np

from naogait.model import constants as c
from naogait.model.actuation import ServoParams
from naogait.model.mjcf import build_mjcf

#: The torso's height on the stand [m] (the soles hang 0.27 m above the floor).
STAND_HEIGHT: Final = 0.6
#: The leg motors identification fits (the right HipYawPitch has no motor of its own).
LEG_MOTORS: Final = tuple(j for j in c.ALL_LEG_JOINTS if j != "RHipYawPitch")


def sensor_name(joint: str) -> str:
    return f"{joint}_encoder"


def stand_spec(
    servo: ServoParams | None = None, joints: str | tuple[str, ...] = "LKneePitch"
) -> mujoco.MjSpec:
    """The stand model's spec with ``servo``'s numbers, the encoders of ``joints`` (one name
    or several) its only sensors."""
    spec = mujoco.MjSpec.from_string(build_mjcf(servo))
    spec.delete(spec.joint("root"))
    spec.body("torso").pos = [0.0, 0.0, STAND_HEIGHT]
    for s in list(spec.sensors):
        spec.delete(s)
    for joint in (joints,) if isinstance(joints, str) else joints:
        spec.add_sensor(
            name=sensor_name(joint),
            type=mujoco.mjtSensor.mjSENS_JOINTPOS,
            objtype=mujoco.mjtObj.mjOBJ_JOINT,
            objname=joint,
        )
    return spec


def actuator_columns(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """Per motor of ``model`` (in actuator order, the pushes excluded): its index among the
    24 NAOqi joints, and its actuator index."""
    joints, acts = [], []
    for i in range(model.nu):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, i)
        if name in c.JOINT_INDEX:
            joints.append(c.JOINT_INDEX[name])
            acts.append(i)
    return np.array(joints), np.array(acts)


def stand_controls(model: mujoco.MjModel, t: np.ndarray, q_cmd: np.ndarray) -> np.ndarray:
    """The controls (len(t), nu) that realise the servo law (module docstring) for the
    targets ``q_cmd`` (N, 24) [rad] (NAOqi order), sampled at the model's step times ``t``
    [s]."""
    joints, acts = actuator_columns(model)
    targets = np.zeros((len(t), model.nu))
    targets[:, acts] = q_cmd[:, joints]
    return servo_controls(model, t, targets)


def servo_controls(model: mujoco.MjModel, t: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """The controls (len(t), nu) for per-actuator ``targets`` (len(t), nu) [rad] (the pushes'
    columns ignored: 0)."""
    _, acts = actuator_columns(model)
    kp = model.actuator_gainprm[acts, 0]
    kd = -model.actuator_biasprm[acts, 2]
    qd = np.gradient(targets[:, acts], t, axis=0)
    ctrl = np.zeros((len(t), model.nu))
    ctrl[:, acts] = targets[:, acts] + kd * qd / kp
    return ctrl


def initial_qpos(model: mujoco.MjModel, q: np.ndarray) -> np.ndarray:
    """The stand model's qpos for the 24 NAOqi angles ``q`` [rad] (at rest)."""
    qpos = np.zeros(model.nq)
    for name, k in c.JOINT_INDEX.items():
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid >= 0:
            qpos[model.jnt_qposadr[jid]] = q[k]
    return qpos


def delayed(q: np.ndarray, ticks: int) -> np.ndarray:
    """Samples ``q`` (N, ...) acting ``ticks`` samples late (the first held meanwhile)."""
    return np.concatenate([np.repeat(q[:1], ticks, axis=0), q])[: len(q)]


def resample(t: np.ndarray, values: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray]:
    """``values`` (N, ...) sampled at ``t`` [s] linearly interpolated at ``step`` [s] from
    t[0] to t[-1]: the times and the values."""
    n = int(np.floor((t[-1] - t[0]) / step + 1e-9)) + 1
    grid = t[0] + np.arange(n) * step
    flat = values.reshape(len(t), -1)
    out = np.stack([np.interp(grid, t, flat[:, k]) for k in range(flat.shape[1])], axis=1)
    return grid, out.reshape((n, *values.shape[1:]))


__all__ = [
    "LEG_MOTORS",
    "STAND_HEIGHT",
    "actuator_columns",
    "delayed",
    "initial_qpos",
    "resample",
    "sensor_name",
    "servo_controls",
    "stand_controls",
    "stand_spec",
]
