"""The robot's engine tick (naogait.engine.robot): the state estimate against the MDH model,
refused readings, the command schedule, and the simulation's vectorised IK giving the robot
code's targets for the same sensor stream. Tolerances: 1e-12 m (estimate), 1e-8 rad
(targets: the coupled IK's finite-difference Jacobian, tests/engine/test_legs.py), exact
(schedule)."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from naogait.engine.motion import EngineMotion, straight
from naogait.engine.robot import READING, Commands, Estimator, support_leg
from naogait.engine.run import engine_model
from naogait.model import constants as c
from naogait.model import fk
from naogait.sim.config import SimConfig
from naogait.sim.motion import Sensors, Targets
from naogait.sim.simulator import Simulator
from naogait.spatial import rot_z


def _reading(rng: np.random.Generator) -> tuple[np.ndarray, list[float]]:
    q = EngineMotion(straight(0.0), 1.0).base.copy()
    legs = [c.JOINT_INDEX[j] for s in ("left", "right") for j in c.LEG_JOINTS[s]]
    q[legs] += rng.uniform(-0.1, 0.1, 12)
    tail = [*rng.uniform(-0.1, 0.1, 4), *rng.uniform(0.0, 20.0, 8)]
    return q, [*q[legs], *tail]


def test_the_estimate_is_the_mdh_models() -> None:
    """CoM from the support sole's pose, the encoders (MDH chain, independent of the robot
    code's) and the inertial angles; loads, tilt and gyro passed through."""
    rng = np.random.default_rng(4)
    offset = (0.01, -0.002, 0.05)
    est = Estimator(EngineMotion(straight(0.0), 1.0).body, offset)
    for stance in ("left", "right"):
        q, r = _reading(rng)
        pose = [0.3, -0.1, 0.4]
        m = est(r, stance, pose)
        assert m is not None and len(m) == 9
        T_st = fk.leg_fk(q[None], stance).T_sole_torso[0]  # type: ignore[arg-type]
        roll, pitch = r[12], r[13]
        yaw = pose[2] + math.atan2(T_st[1, 0], T_st[0, 0])
        cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
        Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
        Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
        R_wt = rot_z(yaw) @ Ry @ Rx
        torso = np.r_[pose[:2], 0.0] + R_wt @ T_st[:3, :3].T @ T_st[:3, 3]
        com = (torso + R_wt @ np.array(offset))[:2]
        assert np.abs(np.array(m[:2]) - com).max() < 1e-12
        assert m[4:6] == [sum(r[16:20]), sum(r[20:24])]
        assert m[6] == math.acos(cr * cp) and m[7:] == r[14:16]


def test_a_reading_that_is_not_finite_measures_nothing() -> None:
    est = Estimator(EngineMotion(straight(0.0), 1.0).body, (0.0, 0.0, 0.05))
    _, r = _reading(np.random.default_rng(1))
    assert est(r, "left", [0.0, 0.05, 0.0]) is not None and est.prev is not None
    for bad in (float("nan"), float("inf")):
        assert est([*r[:13], bad, *r[14:]], "left", [0.0, 0.05, 0.0]) is None
        assert est.prev is None  # the next velocity is not taken across the gap
    assert est(r[:-1], "left", [0.0, 0.05, 0.0]) is None and len(r) == READING


class _Engine:
    def __init__(self) -> None:
        self.said: list[tuple[str, tuple[float, ...]]] = []

    def command(self, vx: float, vy: float, w: float) -> list[str]:
        self.said.append(("command", (vx, vy, w)))
        return ["clipped"] if vx > 1 else []

    def walk_to(self, x: float, y: float, yaw: float) -> None:
        self.said.append(("goal", (x, y, yaw)))


def test_the_schedule_tells_each_command_once_at_its_time() -> None:
    sched = Commands([(0.5, 2.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0)], goal=[1, 0, 0], goal_time=0.7)
    e = _Engine()
    said = [sched.apply([e], k * 0.01) for k in range(100)]
    assert e.said == [
        ("command", (0.0, 0.0, 0.0)),
        ("command", (2.0, 0.0, 0.0)),
        ("goal", (1.0, 0.0, 0.0)),
    ]
    assert said[50] == ["t = 0.50 s: clipped"] and sum(map(len, said)) == 1


class _Recorded(EngineMotion):
    """The engine, recording each tick's sensors and targets."""

    def reset(self, worlds: int, dt: float, per_tick: int) -> None:
        super().reset(worlds, dt, per_tick)
        self.stream: list[tuple[Sensors, np.ndarray, np.ndarray]] = []

    def tick(self, sensors: Sensors, t: np.ndarray) -> Targets:
        out = super().tick(sensors, t)
        self.stream.append((sensors, t.copy(), out.q.copy()))
        return out


def test_the_vectorised_ik_gives_the_robot_codes_targets() -> None:
    """A simulated engine walk with the robot's own IK, its sensor stream replayed through the
    simulation's batch IK: the same 24 targets every tick (1e-8 rad)."""
    cfg = SimConfig()
    sim = engine_model(cfg)
    cmds = straight(0.15, 0.0, 0.3)
    motion = _Recorded(cmds, 3.0, robot_ik=True)
    data = mujoco.MjData(sim.mj)
    sim.set_posture(data, motion.q0)
    run = Simulator(sim, cfg).run(motion, sim.state(data), 1, 3.0, stop_on_fall=True)
    assert run.n_steps[0] == run.states.shape[1]  # it did not fall
    batch = EngineMotion(cmds, 3.0)
    batch.reset(1, cfg.timestep, 5)
    assert np.abs(batch.q0 - motion.q0).max() < 1e-8
    worst = max(
        float(np.abs(batch.tick(sensors, t).q - q).max()) for sensors, t, q in motion.stream
    )
    assert len(motion.stream) >= 290 and worst < 1e-8  # measured 4.7e-11
    assert sum(len(e.steps) for e in motion.engines) >= 6


def test_the_estimate_stands_on_the_foot_the_fsrs_say_carries_the_robot() -> None:
    """Walking, a swing foot that carries more than SUPPORT_MARGIN beyond the engine's
    support foot is the estimate's support leg, at the pose the engine is putting it; both
    feet down (standing) the engine's leg. Exact (the poses are the engine's)."""
    m = EngineMotion(straight(0.1), 1.0)
    e = m.robots[0].engine
    _, r = _reading(np.random.default_rng(2))
    e.command(0.1, 0.0, 0.0)
    for _ in range(60):  # into the first step
        e.tick(None)
    assert e.mode == "walk"
    swing = "left" if e.stance == "right" else "right"
    loads = {"left": slice(16, 20), "right": slice(20, 24)}
    r[loads[e.stance]], r[loads[swing]] = [5.0] * 4, [7.0] * 4  # 28 N against 20 N
    assert support_leg(e, r) == (swing, e.swing_pos[:3])
    r[loads[swing]] = [6.0] * 4  # 24 N: within the margin
    assert support_leg(e, r) == (e.stance, e.feet[e.stance])
    e.mode = "stand"
    r[loads[swing]] = [20.0] * 4
    assert support_leg(e, r) == (e.stance, e.feet[e.stance])
    r[16] = float("nan")
    e.mode = "walk"
    assert support_leg(e, r) == (e.stance, e.feet[e.stance])  # no FSRs: the engine's leg
