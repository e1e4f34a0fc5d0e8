"""A fake NAOqi (``naoqi`` and ``qi`` modules) backed by naogait's MuJoCo Nao, for running
the exported scripts in the tests.

The robot: the walk's MuJoCo model standing in the walk's first posture. ALMemory serves the
gyroscope, the inertial angles and the FSRs (in kg, as NAOqi does) of the simulated robot;
``ALMotion.setAngles`` sets the servo targets; time is virtual: ``time.sleep(dt)`` steps the
simulation by ``dt``, moving the targets linearly from the previous command to the new one
(with the target velocity that implies), as the DCM interpolates between commands.
"""

from __future__ import annotations

import types
from typing import Any

import mujoco
import numpy as np

from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.sim.config import SimConfig
from naogait.sim.controls import initial_state, playback_model


class FakeRobot:
    def __init__(self, jt: JointTrajectory, cfg: SimConfig | None = None) -> None:
        from naogait.sim.closed_loop import _Reader

        self.cfg = (cfg or SimConfig()).replace(feedforward=False)
        self.sim = playback_model(jt, self.cfg)
        self.data = mujoco.MjData(self.sim.mj)
        mujoco.mj_setState(
            self.sim.mj, self.data, initial_state(jt, self.sim), mujoco.mjtState.mjSTATE_FULLPHYSICS
        )
        mujoco.mj_forward(self.sim.mj, self.data)  # the sensors of the standing robot
        self.read = _Reader(self.sim, self.cfg.fsr_max)
        self.now = 0.0
        act = self.sim.ctrl_idx >= 0
        self.motor_joints = np.flatnonzero(act)
        self.target = jt.q[0].copy()
        self.previous = self.target.copy()
        m = self.sim.mj
        self.kp = m.actuator_gainprm[: self.sim.n_motors, 0]
        self.kd = -m.actuator_biasprm[: self.sim.n_motors, 2]
        self.rested = False
        self.commands = 0
        self.torso: list[np.ndarray] = []
        self.push: tuple[float, float] | None = None  # (time [s], force along x [N]) for 0.1 s

    # --- time ------------------------------------------------------------------------------
    def time(self) -> float:
        return self.now

    def sleep(self, dt: float) -> None:
        n = max(1, round(dt / self.cfg.timestep))
        rate = (self.target - self.previous) / max(dt, 1e-9)
        for k in range(n):
            q = self.previous + (self.target - self.previous) * (k + 1) / n
            qm, vm = q[self.motor_joints], rate[self.motor_joints]
            self.data.ctrl[: self.sim.n_motors] = qm + self.kd * vm / self.kp
            t = self.now + k * self.cfg.timestep
            pushing = self.push is not None and self.push[0] <= t < self.push[0] + 0.1
            force = self.push[1] if self.push is not None and pushing else 0.0
            self.data.xfrc_applied[self.sim.torso_body, 0] = force
            mujoco.mj_step(self.sim.mj, self.data)
        self.previous = self.target.copy()
        self.now += n * self.cfg.timestep
        self.torso.append(np.asarray(self.data.qpos[:3]).copy())

    # --- services --------------------------------------------------------------------------
    def getListData(self, keys: list[str]) -> list[float]:
        r = self.read(np.asarray(self.data.sensordata))
        values = dict(zip(_SENSOR_KEYS, [*r[:4], *(r[4:] / c.GRAVITY)], strict=True))
        return [float(values.get(k, 0.0)) for k in keys]

    def setAngles(self, names: list[str], angles: list[float], speed: float) -> None:
        for n, a in zip(names, angles, strict=True):
            self.target[c.JOINT_INDEX[n]] = a
        self.commands += 1

    def angleInterpolation(self, names: list[str], angles: Any, times: Any, absolute: bool) -> None:
        for n, a in zip(names, angles, strict=True):
            self.target[c.JOINT_INDEX[n]] = a[-1]
        self.previous = self.target.copy()

    def wakeUp(self) -> None:
        pass

    def rest(self) -> None:
        self.rested = True

    def goToPosture(self, name: str, speed: float) -> bool:
        return True

    def getPostureFamily(self) -> str:
        return "Standing"


def _sensor_keys() -> tuple[str, ...]:
    from naogait.export.closed_loop import SENSOR_KEYS

    return SENSOR_KEYS


_SENSOR_KEYS = _sensor_keys()


def modules(robot: FakeRobot) -> dict[str, types.ModuleType]:
    """``naoqi`` and ``qi`` modules whose services are ``robot``."""
    naoqi = types.ModuleType("naoqi")
    naoqi.ALProxy = lambda name, ip, port: robot  # type: ignore[attr-defined]
    qi = types.ModuleType("qi")

    class Session:
        def connect(self, url: str) -> None:
            pass

        def service(self, name: str) -> FakeRobot:
            return robot

    qi.Session = Session  # type: ignore[attr-defined]
    return {"naoqi": naoqi, "qi": qi}
