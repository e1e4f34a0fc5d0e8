"""Walking with the engine in simulation: commands in, the walk's outcome out, in one or many
worlds (:func:`engine_walk`); command files (:func:`load_commands`)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from naogait.engine.core import WalkEngine
from naogait.engine.motion import Command, EngineMotion
from naogait.engine.params import EngineParams
from naogait.engine.response import CommandResponse, command_response, stride_velocity
from naogait.engine.steps import clip_command
from naogait.errors import ParameterError
from naogait.files import read_toml, strict_keys
from naogait.model import constants as c
from naogait.model.robot import robot as robot_of
from naogait.robustness.trials import fall_cause
from naogait.sim.config import SimConfig
from naogait.sim.falls import fallen
from naogait.sim.model import SimModel, sim_model
from naogait.sim.result import SimResult
from naogait.sim.simulator import Run, Simulator
from naogait.spatial import quat_to_matrix, yaw

#: The longest engine walk [s].
MAX_DURATION = 600.0


@dataclass(frozen=True)
class EngineWalk:
    """One world's walk: ``fell`` and when (``t_fall`` [s] after the settling, -1 if not),
    the torso's ``final_pose`` (x, y [m], yaw [rad]) relative to its start, the mean
    ``velocity`` (vx, vy [m/s], turn [rad/s]) of its last ``window`` seconds in its own heading
    frame, the ``footsteps`` it took (side, x, y, yaw), the engine's ``warnings`` and modes,
    the ticks whose poses the IK could not reach (``unreachable``: the last targets kept), and
    how it fell (``cause``, as the robustness trials say it; "" if it did not), and per
    command how many steps it took to walk at it (``response``,
    :mod:`naogait.engine.response`)."""

    fell: bool
    t_fall: float
    final_pose: tuple[float, float, float]
    velocity: tuple[float, float, float]
    footsteps: tuple[tuple[str, float, float, float], ...]
    warnings: tuple[str, ...]
    modes: tuple[str, ...]
    unreachable: int = 0
    cause: str = ""
    response: tuple[CommandResponse, ...] = ()

    def summary(self) -> dict[str, object]:
        x, y, th = self.final_pose
        vx, vy, w = self.velocity
        return {
            "fell": self.fell,
            "t_fall_s": self.t_fall if self.fell else None,
            "cause": self.cause or None,
            "final_pose": {"x_m": x, "y_m": y, "yaw_rad": th},
            "velocity_last_s": {"vx_m_s": vx, "vy_m_s": vy, "turn_rad_s": w},
            "steps": len(self.footsteps),
            "modes": list(self.modes),
            "unreachable_ticks": self.unreachable,
            "warnings": list(self.warnings),
            "commands": [r.summary() for r in self.response],
        }


def check_duration(duration: float) -> float:
    if isinstance(duration, bool) or not isinstance(duration, int | float):
        raise ParameterError("--duration", duration, "must be a number of seconds")
    if not (math.isfinite(duration) and 0.5 <= duration <= MAX_DURATION):
        raise ParameterError("--duration", duration, f"must be in [0.5, {MAX_DURATION:g}] s")
    return float(duration)


def engine_model(cfg: SimConfig) -> SimModel:
    return sim_model(cfg.servo, cfg.timestep, sole_name=cfg.sole, robot=cfg.robot)


@dataclass(frozen=True)
class EngineRun:
    """An engine walk as simulated: the :class:`~naogait.sim.simulator.Run`, the motion (its
    engines, logs), the model and the state at release."""

    run: Run
    motion: EngineMotion
    sim: SimModel
    state0: np.ndarray

    def walk(self, i: int, cfg: SimConfig, window: float = 2.0) -> EngineWalk:
        """World ``i``'s :class:`EngineWalk` (``cfg``: the run's settings)."""
        return _walk(self.run, i, self.sim, cfg, self.state0, self.motion, window)

    def result(self, cfg: SimConfig, i: int = 0) -> SimResult:
        """World ``i``'s walk as a :class:`~naogait.sim.result.SimResult` (its contact ZMP,
        FSRs, energy: what the replay shows), the engine's targets as its joint trajectory
        (the run must have been recorded: ``run_engine(..., record=True)``)."""
        from naogait.kinematics.joints import joints_from_angles
        from naogait.sim.result import build_result

        if not self.motion.log_q:
            raise ParameterError("result", "run", "needs a recorded run (record=True)")
        q = np.array([self.motion.q0, *(x[i] for x in self.motion.log_q)])
        jt = joints_from_angles(np.arange(len(q)) * self.motion.cycle, q)
        states, sensors = self.run.world(i)
        ff = np.zeros((len(states), len(c.MOTOR_NAMES)))
        return build_result(jt, self.sim, cfg, states, sensors, self.run.n_settle, self.state0, ff)


def engine_motion(
    commands: Sequence[Command],
    duration: float,
    params: EngineParams | None = None,
    cfg: SimConfig | None = None,
    goal: tuple[float, float, float] | None = None,
    robot_ik: bool = False,
    record: bool = False,
) -> EngineMotion:
    """The engine's motion for ``commands`` over ``duration`` [s] (checked), with ``goal``
    (x, y [m], yaw [rad]) walked to from the last command's time on."""
    duration = check_duration(duration)
    t_goal = max(cmd[0] for cmd in commands) if commands else 0.0
    cfg = cfg or SimConfig()
    return EngineMotion(
        commands, duration, params, sole_name=cfg.sole, goal=goal, goal_time=t_goal,
        robot_ik=robot_ik, record=record, cycle=robot_of(cfg.robot).cycle,
    )  # fmt: skip


def run_engine(
    commands: Sequence[Command],
    duration: float,
    params: EngineParams | None = None,
    cfg: SimConfig | None = None,
    worlds: int = 1,
    models: Sequence[mujoco.MjModel] | None = None,
    extra: np.ndarray | None = None,
    offsets: np.ndarray | None = None,
    threads: int = 1,
    sim: SimModel | None = None,
    goal: tuple[float, float, float] | None = None,
    robot_ik: bool = False,
    record: bool = False,
) -> EngineRun:
    """Simulate the engine (:func:`engine_walk`'s arguments; ``record``: keep the targets)."""
    cfg = cfg or SimConfig()
    sim = sim or engine_model(cfg)
    motion = engine_motion(commands, duration, params, cfg, goal, robot_ik, record)
    data = mujoco.MjData(sim.mj)
    sim.set_posture(data, motion.q0)
    state0 = sim.state(data)
    n = len(models) if models is not None else worlds
    run = Simulator(sim, cfg, models, threads).run(
        motion, state0, n, duration, offsets=offsets, extra=extra, stop_on_fall=True
    )
    return EngineRun(run, motion, sim, state0)


def engine_walk(
    commands: Sequence[Command],
    duration: float,
    params: EngineParams | None = None,
    cfg: SimConfig | None = None,
    worlds: int = 1,
    models: Sequence[mujoco.MjModel] | None = None,
    extra: np.ndarray | None = None,
    offsets: np.ndarray | None = None,
    threads: int = 1,
    window: float = 2.0,
    sim: SimModel | None = None,
    goal: tuple[float, float, float] | None = None,
    robot_ik: bool = False,
) -> list[EngineWalk]:
    """Walk with the engine for ``duration`` [s] following ``commands`` ((t, vx, vy, turn)),
    in ``worlds`` worlds (on ``models`` if given), with per-world extra controls (pushes) and
    calibration offsets; with ``goal`` (x, y [m], yaw [rad]) walking to that pose from the
    last command's time on; ``robot_ik``: the IK by the robot's code per world
    (:class:`~naogait.engine.motion.EngineMotion`); one :class:`EngineWalk` per world."""
    cfg = cfg or SimConfig()
    r = run_engine(
        commands, duration, params, cfg, worlds, models, extra, offsets, threads, sim, goal,
        robot_ik,
    )  # fmt: skip
    return [r.walk(i, cfg, window) for i in range(len(r.run.n_steps))]


def _walk(
    run: Run,
    i: int,
    sim: SimModel,
    cfg: SimConfig,
    state0: np.ndarray,
    motion: EngineMotion,
    window: float,
) -> EngineWalk:
    s = run.sensors[i, run.n_settle :]
    pos, quat = sim.sensor(s, "torso_pos"), sim.sensor(s, "torso_quat")
    down = fallen(pos, quat, state0[1:4], cfg, np.eye(3))
    fell = bool(down.any())
    k = int(np.argmax(down)) if fell else len(s) - 1
    heading = yaw(quat_to_matrix(quat))
    x0, y0 = state0[1], state0[2]
    start_yaw = float(yaw(quat_to_matrix(np.asarray(state0[4:8]))))
    final = (float(pos[k, 0] - x0), float(pos[k, 1] - y0), float(heading[k] - start_yaw))
    m = max(1, round(window / cfg.timestep))
    a = max(0, k - m)
    velocity = stride_velocity(a, k, pos[:, :2], heading, cfg.timestep) if k > a else (0.0,) * 3
    e = motion.engines[i]
    modes = tuple(dict.fromkeys(row[i] for row in motion.log_mode))
    return EngineWalk(
        fell,
        k * cfg.timestep if fell else -1.0,
        final,
        velocity,
        tuple(e.steps),
        tuple(dict.fromkeys(motion.warnings)),
        modes,
        int(motion.unreachable[i]),
        fall_cause(quat_to_matrix(quat[k]), cfg) if fell else "",
        _response(motion, e, pos[: k + 1, :2], heading[: k + 1], cfg.timestep),
    )


def _response(
    motion: EngineMotion, e: WalkEngine, pos_xy: np.ndarray, heading: np.ndarray, dt: float
) -> tuple[CommandResponse, ...]:
    """The walk's :func:`~naogait.engine.response.command_response`: the commands as the
    engine clips them (those a goal replaces left out), its exchanges at the ticks' starts."""
    end = motion.goal_time if motion.goal is not None else math.inf
    cmds = []
    for t, vx, vy, w in motion.commands:
        if t < end:
            cx, cy, cw = clip_command([vx, vy, w], e.p, e.lim)[0]
            cmds.append((t, cx, cy, cw))
    exchanges = [x - e.dt for x in e.exchanges]
    return command_response(cmds, exchanges, pos_xy, heading, dt)


def load_commands(path: str | Path) -> list[Command]:
    """A command file: ``[[command]]`` tables with ``t`` [s] and any of ``vx``, ``vy`` [m/s],
    ``turn_deg`` [deg/s] (missing ones 0), sorted by ``t``."""
    data = read_toml(path, "command file")
    strict_keys(data, ("command",), str(path))
    rows = data.get("command")
    if not isinstance(rows, list) or not rows or not all(isinstance(r, dict) for r in rows):
        raise ParameterError("command", rows, f"{path} needs [[command]] tables")
    out = []
    for k, r in enumerate(rows, 1):
        strict_keys(
            r, ("t", "vx", "vy", "turn_deg"), f"[[command]] {k} of {path}", f"command[{k}]."
        )
        vals = [r.get("t", 0.0), r.get("vx", 0.0), r.get("vy", 0.0), r.get("turn_deg", 0.0)]
        for name, v in zip(("t", "vx", "vy", "turn_deg"), vals, strict=True):
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ParameterError(f"command[{k}].{name}", v, "must be a finite number")
        if not 0.0 <= vals[0] <= MAX_DURATION:
            raise ParameterError(f"command[{k}].t", vals[0], f"must be in [0, {MAX_DURATION:g}] s")
        out.append((float(vals[0]), float(vals[1]), float(vals[2]), math.radians(vals[3])))
    return sorted(out)


__all__ = [
    "MAX_DURATION",
    "EngineRun",
    "EngineWalk",
    "engine_motion",
    "engine_walk",
    "load_commands",
    "run_engine",
]
