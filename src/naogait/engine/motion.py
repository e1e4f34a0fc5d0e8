"""The walk engine as a :class:`~naogait.sim.motion.Motion`: many robots at once.

Every 10-ms tick, for W worlds, each world's robot code
(:class:`~naogait.engine.robot.EngineRobot`, the code the robot runs): the state estimate
from what the robot reads (the support leg's kinematics from the joint encoders, the torso's
roll and pitch from the inertial angles, the feet's loads from the FSRs; delayed by the
engine's latency) and the :class:`~naogait.engine.core.WalkEngine` tick; then the coupled
11-DOF IK of all worlds' poses in one vectorised call
(:func:`naogait.kinematics.coupled_ik.solve_coupled`, the torso's yaw relaxed near the floor as
for every planned walk; on the robot :func:`naogait.engine.legs.coupled_ik`, the same
algorithm for one robot, tested equal), clipped to the joint ranges; then each robot's gyro
damping (a fallen robot gets the crouch).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict

import numpy as np

from naogait.engine.core import CYCLE, WalkEngine
from naogait.engine.legs_kernel import LegsKernel
from naogait.engine.params import GYRO_GAINS, EngineParams
from naogait.engine.robot import Commands, EngineRobot
from naogait.gait.plan_check import DEFAULT_LIMITS, StepLimits
from naogait.model import constants as c
from naogait.model.posture import posture
from naogait.model.sole import DEFAULT_SOLE, sole
from naogait.sim.motion import Motion, Sensors, Targets

#: A command: from time t [s] on, walk at (vx [m/s], vy [m/s], turn [rad/s]).
Command = tuple[float, float, float, float]
_LEGS = [c.JOINT_INDEX[j] for side in ("left", "right") for j in c.LEG_JOINTS[side]]


def com_offset(q: np.ndarray) -> np.ndarray:
    """The CoM (3,) [m] in the torso frame of posture ``q`` (the model's links, in MuJoCo)."""
    import mujoco

    from naogait.sim.model import sim_model

    sim = sim_model()
    data = mujoco.MjData(sim.mj)
    sim.set_posture(data, q)
    b = sim.torso_body
    R = data.xmat[b].reshape(3, 3)
    return np.asarray(R.T @ (data.subtree_com[b] - data.xpos[b]))


class EngineMotion(Motion):
    """The engine (module docstring) in ``worlds`` worlds, following ``commands`` (time-sorted
    (t, vx, vy, turn); the same for every world) for ``duration`` [s]; with ``goal`` (x, y
    [m], yaw [rad] in the start's frame), walking to that pose from ``goal_time`` [s] on
    (:meth:`~naogait.engine.core.WalkEngine.walk_to`). ``robot_ik``: each world's IK by the
    robot's own code (:meth:`~naogait.engine.robot.EngineRobot.ik`, what an export runs,
    faster for one world) instead of one vectorised call (faster for many; the two agree to
    1e-8 rad, tests/engine/test_legs.py). ``record``: keep every tick's targets
    (:attr:`log_q`, (W, 24) [rad] each). ``cycle``: the robot's tick [s] (10 ms on the V5,
    12 ms on the V6); the simulator must tick it so (the simulation's robot)."""

    def __init__(
        self,
        commands: Sequence[Command],
        duration: float,
        params: EngineParams | None = None,
        limits: StepLimits = DEFAULT_LIMITS,
        sole_name: str = DEFAULT_SOLE,
        goal: tuple[float, float, float] | None = None,
        goal_time: float = 0.5,
        robot_ik: bool = False,
        record: bool = False,
        cycle: float = CYCLE,
    ) -> None:
        self.params = params or EngineParams()
        self.cycle = float(cycle)
        self.robot_ik, self.record = bool(robot_ik), bool(record)
        self.goal, self.goal_time = goal, float(goal_time)
        self.commands = sorted((float(t), float(a), float(b), float(w)) for t, a, b, w in commands)
        self._duration = float(duration)
        self.limits = {
            "forward": limits.forward,
            "backward": limits.backward,
            "separation": limits.separation,
            "turn": limits.turn,
        }
        self.base = posture("walk_init").copy()
        self.offset = com_offset(self.base)
        self.centroid = tuple(float(v) for v in sole(sole_name).centroid("left"))
        self.body = body_spec(self.base, self.base)
        self.kernel = LegsKernel(self.body)
        self.warnings: list[str] = []
        self.reset(1, 0.002, 5)
        first = [e._out("double") for e in self.engines]
        self.q0 = np.array(self.robots[0].first()) if robot_ik else self._ik(first)[0]
        self.reset(1, 0.002, 5)

    @property
    def duration(self) -> float:
        return self._duration

    def _robot(self) -> EngineRobot:
        p = asdict(self.params)
        engine = WalkEngine(p, self.limits, self.centroid, tuple(self.offset), self.cycle)  # type: ignore[arg-type]
        gains = {k: p[k] for k in GYRO_GAINS}
        return EngineRobot(engine, self.body, gains, round(self.params.latency / self.cycle))

    @property
    def engines(self) -> list[WalkEngine]:
        """Per world, its :class:`~naogait.engine.core.WalkEngine`."""
        return [r.engine for r in self.robots]

    @property
    def unreachable(self) -> np.ndarray:
        """Per world, the ticks whose poses the IK could not reach (the last targets kept)."""
        return np.array([r.unreachable for r in self.robots], dtype=int)

    def reset(self, worlds: int, dt: float, per_tick: int) -> None:
        self.robots = [self._robot() for _ in range(worlds)]
        if hasattr(self, "q0"):  # each robot starts from the standing targets
            for r in self.robots:
                r.sent = self.q0.tolist()
        self.schedule = Commands(self.commands, self.goal, self.goal_time)
        self.log_support: list[list[str]] = []
        self.log_mode: list[list[str]] = []
        self.log_q: list[np.ndarray] = []

    def first(self) -> Targets:
        return Targets(self.q0[None, None, :])

    def _command(self, t: float) -> None:
        self.warnings += self.schedule.apply(self.engines, t)

    def readings(self, sensors: Sensors) -> list[list[float]]:
        """Per world, the robot's reading (:mod:`naogait.engine.robot`: the 12 leg encoders,
        the inertial angles, the gyro x, y, the 8 FSRs)."""
        r = np.c_[sensors.q[:, _LEGS], sensors.angles[:, :2], sensors.gyro[:, :2], sensors.fsr]
        return r.tolist()

    def tick(self, sensors: Sensors, t: np.ndarray) -> Targets:
        now = float(np.min(t))
        self._command(now)
        meas = [r.sense(x) for r, x in zip(self.robots, self.readings(sensors), strict=True)]
        outs = [r.plan(m) for r, m in zip(self.robots, meas, strict=True)]
        self.log_support.append([str(o["support"]) for o in outs])
        self.log_mode.append([str(o["mode"]) for o in outs])
        if self.robot_ik:
            q = np.array([r.ik(o) for r, o in zip(self.robots, outs, strict=True)])
        else:
            q = self._ik(outs)
        before = np.array([r.sent if r.sent is not None else self.q0 for r in self.robots])
        for i, r in enumerate(self.robots):
            q[i] = r.finish(outs[i], q[i].tolist(), meas[i])
        if self.record:
            self.log_q.append(q.copy())
        # the DCM moves each target linearly over the cycle: the servos see that velocity
        return Targets(q[:, None, :], ((q - before) / self.cycle)[:, None, :])

    def _ik(self, outs: list[dict[str, object]]) -> np.ndarray:
        """Joint targets (W, 24) of the engines' poses: the robot's coupled IK compiled for all
        worlds (:class:`naogait.engine.legs_kernel.LegsKernel`), clipped to the ranges; a
        world whose pose a leg cannot reach keeps its last targets (and counts the tick)."""
        poses = np.array([[o["torso"], o["left"], o["right"]] for o in outs], dtype=float)
        legs, ok = self.kernel(poses, np.array([o["support"] != "right" for o in outs]))
        q = np.tile(self.base, (len(outs), 1))
        q[:, _LEGS] = legs
        for i in np.flatnonzero(~ok):  # out of reach: the last targets
            r = self.robots[i]
            q[i] = self.base if r.last is None else r.last
            r.unreachable += outs[i]["mode"] != "fallen"
        return np.clip(q, c.LOWER, c.UPPER)


def body_spec(base: np.ndarray, crouch: np.ndarray) -> dict[str, object]:
    """The Nao's numbers for the robot code (:mod:`naogait.engine.legs`,
    :class:`~naogait.engine.robot.EngineRobot`), plain floats and lists: the leg geometry [m],
    the 24 joints' ranges [rad] and maximum velocities [rad/s], the legs' joint indices, the
    posture ``base`` (24) [rad] of the joints the engine does not move and the ``crouch`` (24)
    [rad] of a fallen robot."""
    return {
        "hip_y": c.HIP_OFFSET_Y,
        "hip_z": c.HIP_OFFSET_Z,
        "thigh": c.THIGH_LENGTH,
        "tibia": c.TIBIA_LENGTH,
        "foot_height": c.FOOT_HEIGHT,
        "lower": c.LOWER.tolist(),
        "upper": c.UPPER.tolist(),
        "max_velocity": c.MAX_VELOCITY.tolist(),
        "legs": {s: [c.JOINT_INDEX[j] for j in c.LEG_JOINTS[s]] for s in ("left", "right")},
        "base": np.asarray(base, dtype=float).tolist(),
        "crouch": np.asarray(crouch, dtype=float).tolist(),
    }


def straight(vx: float, vy: float = 0.0, turn: float = 0.0, start: float = 0.5) -> list[Command]:
    """Stand still for ``start`` [s], then walk at (vx, vy, turn)."""
    return [(0.0, 0.0, 0.0, 0.0), (start, vx, vy, turn)]


__all__ = ["Command", "EngineMotion", "body_spec", "com_offset", "straight"]
