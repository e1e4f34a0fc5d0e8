"""The walk engine as a :class:`~naogait.sim.motion.Motion`: many robots at once.

Every 10-ms tick, for W worlds: the state estimate from what each robot reads
(:func:`estimate`: the support leg's kinematics from the joint encoders, the torso's roll and
pitch from the inertial angles, the feet's loads from the FSRs; delayed by the engine's
latency), one :class:`~naogait.engine.core.WalkEngine` tick per world (the robot's plain-Python
code), then the coupled 11-DOF IK of all worlds' poses in one vectorised call
(:func:`naogait.kinematics.coupled_ik.solve_coupled`, the torso's yaw relaxed near the floor as
for every planned walk), clipped to the joint ranges. A robot that has fallen gets the crouch.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict

import numpy as np

from naogait.engine.core import WalkEngine
from naogait.engine.params import EngineParams
from naogait.errors import NaogaitError
from naogait.gait.plan_check import DEFAULT_LIMITS, StepLimits
from naogait.kinematics.coupled_ik import GROUNDED_HEIGHT, WEIGHTS_5_5, legs_to_q, solve_coupled
from naogait.model import constants as c
from naogait.model import fk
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


def _rz(yaw: np.ndarray) -> np.ndarray:
    cy, sy = np.cos(yaw), np.sin(yaw)
    R = np.zeros((len(yaw), 3, 3))
    R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1], R[:, 2, 2] = cy, -sy, sy, cy, 1.0
    return R


def _pose(x: np.ndarray, y: np.ndarray, z: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    T = np.tile(np.eye(4), (len(x), 1, 1))
    T[:, :3, :3] = _rz(yaw)
    T[:, 0, 3], T[:, 1, 3], T[:, 2, 3] = x, y, z
    return T


class EngineMotion(Motion):
    """The engine (module docstring) in ``worlds`` worlds, following ``commands`` (time-sorted
    (t, vx, vy, turn); the same for every world) for ``duration`` [s]; with ``goal`` (x, y
    [m], yaw [rad] in the start's frame), walking to that pose from ``goal_time`` [s] on
    (:meth:`~naogait.engine.core.WalkEngine.walk_to`)."""

    def __init__(
        self,
        commands: Sequence[Command],
        duration: float,
        params: EngineParams | None = None,
        limits: StepLimits = DEFAULT_LIMITS,
        sole_name: str = DEFAULT_SOLE,
        goal: tuple[float, float, float] | None = None,
        goal_time: float = 0.5,
    ) -> None:
        self.params = params or EngineParams()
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
        self.crouch = self.base.copy()
        self.warnings: list[str] = []
        self._last: np.ndarray | None = None
        self.reset(1, 0.002, 5)
        self.q0 = self._ik([e._out("double") for e in self.engines])[0]

    @property
    def duration(self) -> float:
        return self._duration

    def _engine(self) -> WalkEngine:
        p = asdict(self.params)
        return WalkEngine(p, self.limits, self.centroid, tuple(self.offset))  # type: ignore[arg-type]

    def reset(self, worlds: int, dt: float, per_tick: int) -> None:
        self.engines = [self._engine() for _ in range(worlds)]
        self.k_cmd = 0
        self.goal_sent = False
        self.delay: list[np.ndarray] = []
        self.prev_com = np.full((worlds, 2), np.nan)
        self.prev_stance = ["" for _ in range(worlds)]
        self.vel = np.zeros((worlds, 2))
        self.gyro = np.zeros((worlds, 2))
        #: Per world, the ticks whose poses the IK could not reach (the last targets kept).
        self.unreachable = np.zeros(worlds, dtype=int)
        self.log_support: list[list[str]] = []
        self.log_mode: list[list[str]] = []

    def first(self) -> Targets:
        return Targets(self.q0[None, None, :])

    def _command(self, t: float) -> None:
        if self.goal is not None and not self.goal_sent and t >= self.goal_time - 1e-9:
            for e in self.engines:
                e.walk_to(*self.goal)
            self.goal_sent = True
        while self.k_cmd < len(self.commands) and self.commands[self.k_cmd][0] <= t + 1e-9:
            _, vx, vy, w = self.commands[self.k_cmd]
            for e in self.engines:
                warn = e.command(vx, vy, w)
            self.warnings += [f"t = {t:.2f} s: {m}" for m in warn]
            self.k_cmd += 1

    def estimate(self, sensors: Sensors) -> np.ndarray:
        """Per world: the CoM (x, y) [m] and its velocity [m/s] in the odometry frame, the
        feet's loads [N], the torso's tilt [rad] and the gyro's x, y [rad/s] (W, 9) (module
        docstring)."""
        w = sensors.worlds
        stance = [e.stance for e in self.engines]
        pose = np.array([e.feet[s] for e, s in zip(self.engines, stance, strict=True)])
        left = np.array([s == "left" for s in stance])
        T_l = fk.leg_fk(sensors.q, "left").T_sole_torso
        T_r = fk.leg_fk(sensors.q, "right").T_sole_torso
        T_st = np.where(left[:, None, None], T_l, T_r)
        roll, pitch = sensors.angles[:, 0], sensors.angles[:, 1]
        yaw_in_sole = np.arctan2(T_st[:, 1, 0], T_st[:, 0, 0])
        yaw = pose[:, 2] + yaw_in_sole
        cr, sr, cp, sp = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch)
        Rx = np.zeros((w, 3, 3))
        Rx[:, 0, 0], Rx[:, 1, 1], Rx[:, 1, 2], Rx[:, 2, 1], Rx[:, 2, 2] = 1.0, cr, -sr, sr, cr
        Ry = np.zeros((w, 3, 3))
        Ry[:, 0, 0], Ry[:, 0, 2], Ry[:, 1, 1], Ry[:, 2, 0], Ry[:, 2, 2] = cp, sp, 1.0, -sp, cp
        R_wt = _rz(yaw) @ Ry @ Rx
        R_ws = R_wt @ np.transpose(T_st[:, :3, :3], (0, 2, 1))
        torso = np.c_[pose[:, :2], np.zeros(w)] + np.einsum("nij,nj->ni", R_ws, T_st[:, :3, 3])
        com = (torso + R_wt @ self.offset)[:, :2]
        fresh = ~np.isnan(self.prev_com[:, 0]) & np.array(
            [s == p for s, p in zip(stance, self.prev_stance, strict=True)]
        )
        raw = np.where(fresh[:, None], (com - self.prev_com) / 0.01, self.vel)
        self.vel = self.vel + 0.5 * (raw - self.vel)  # first-order filter, 10-ms cycle
        self.prev_com, self.prev_stance = com, stance
        loads = np.c_[sensors.fsr[:, :4].sum(axis=1), sensors.fsr[:, 4:].sum(axis=1)]
        tilt = np.arccos(np.clip(cr * cp, -1.0, 1.0))
        return np.c_[com, self.vel, loads, tilt, sensors.gyro[:, :2]]

    def tick(self, sensors: Sensors, t: np.ndarray) -> Targets:
        now = float(np.min(t))
        self._command(now)
        self.delay.append(self.estimate(sensors))
        n_late = round(self.params.latency / 0.01)
        meas = self.delay.pop(0) if len(self.delay) > n_late else None
        # a world whose readings are not finite (a robot tumbling out of the model's range)
        # measured nothing this tick
        ok = np.zeros(len(self.engines), bool) if meas is None else np.isfinite(meas).all(axis=1)
        outs = [
            e.tick(meas[i].tolist() if meas is not None and ok[i] else None)
            for i, e in enumerate(self.engines)
        ]
        self.log_support.append([str(o["support"]) for o in outs])
        self.log_mode.append([str(o["mode"]) for o in outs])
        q = self._ik(outs)
        if meas is not None:
            self._damp(q, outs, np.where(ok[:, None], meas[:, 7:9], 0.0))
        fallen = np.array([o["mode"] == "fallen" for o in outs])
        q[fallen] = self.crouch
        return Targets(q[:, None, :])

    def _damp(self, q: np.ndarray, outs: list[dict[str, object]], gyro: np.ndarray) -> None:
        """Gyro damping on the support legs (as rUNSWift's and naogait's balance controller):
        the filtered torso rate turns the support ankle (pitch, roll) and hip (roll) against
        the body's rotation; half on each leg in double support [rad, in place]."""
        p = self.params
        a = 0.5  # the gyro's low-pass per tick (a 10-ms time constant)
        self.gyro = self.gyro + a * (gyro - self.gyro)
        gx, gy = self.gyro[:, 0], self.gyro[:, 1]
        for side in ("left", "right"):
            w = np.array(
                [
                    1.0 if o["support"] == side else 0.5 if o["support"] == "double" else 0.0
                    for o in outs
                ]
            )
            names = c.LEG_JOINTS[side]
            q[:, c.JOINT_INDEX[names[4]]] += w * p.gyro_pitch * gy
            q[:, c.JOINT_INDEX[names[5]]] += w * p.gyro_roll * gx
            q[:, c.JOINT_INDEX[names[1]]] += w * p.gyro_hip_roll * gx
        np.clip(q, c.LOWER, c.UPPER, out=q)

    def _ik(self, outs: list[dict[str, object]]) -> np.ndarray:
        """Joint targets (W, 24) of the engines' poses: the coupled IK, clipped to the ranges."""
        arr = {k: np.array([o[k] for o in outs], dtype=float) for k in ("torso", "left", "right")}
        tor, lf, rf = arr["torso"], arr["left"], arr["right"]
        T_t = _pose(tor[:, 0], tor[:, 1], tor[:, 2], tor[:, 3])
        up = np.array([0.0, 0.0, c.FOOT_HEIGHT])
        T_l = _pose(lf[:, 0], lf[:, 1], lf[:, 2] + up[2], lf[:, 3])
        T_r = _pose(rf[:, 0], rf[:, 1], rf[:, 2] + up[2], rf[:, 3])
        support_left = np.array([o["support"] != "right" for o in outs])
        free_z = np.where(support_left, rf[:, 2], lf[:, 2])
        grounded = np.exp(-np.maximum(free_z, 0.0) / GROUNDED_HEIGHT)
        last = self._last if self._last is not None and len(self._last) == len(outs) else None

        def solve(k: np.ndarray) -> np.ndarray:
            ik = solve_coupled(
                T_t[k], T_l[k], T_r[k], support_left[k], WEIGHTS_5_5, grounded=grounded[k],
                neighbours=False,
            )  # fmt: skip
            return legs_to_q(ik.q_left, ik.q_right, self.base)

        try:
            q = solve(np.arange(len(outs)))
        except NaogaitError:  # a world's pose is unreachable: it keeps its last targets
            q = np.tile(self.base, (len(outs), 1)) if last is None else last.copy()
            for i in range(len(outs)):
                try:
                    q[i] = solve(np.array([i]))[0]
                except NaogaitError:
                    self.unreachable[i] += outs[i]["mode"] != "fallen"
        q = np.clip(q, c.LOWER, c.UPPER)
        self._last = q
        return q


def straight(vx: float, vy: float = 0.0, turn: float = 0.0, start: float = 0.5) -> list[Command]:
    """Stand still for ``start`` [s], then walk at (vx, vy, turn)."""
    return [(0.0, 0.0, 0.0, 0.0), (start, vx, vy, turn)]


__all__ = ["Command", "EngineMotion", "com_offset", "straight"]
