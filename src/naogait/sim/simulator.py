"""The one simulator loop: a :class:`~naogait.sim.motion.Motion` in many worlds at once.

:meth:`Simulator.run` settles every world in the motion's first posture, then, every 10-ms
cycle, reads each world's sensors (:mod:`naogait.sim.sensing`), asks the motion for the
cycle's joint targets, turns them into servo controls (:func:`naogait.sim.controls.servo_ctrl`:
clipped to the joint ranges, plus each world's calibration ``offsets``, plus the additive
``extra`` controls that carry the pushes), and steps all worlds through the cycle with
``mujoco.batch.Batch`` (each world on its own model when ``models`` are given: the perturbed
trials), recording the state and the sensors of every physics step. A world that has fallen
(the one fall test, :mod:`naogait.sim.falls`) stops when ``stop_on_fall``.

A motion known ahead (:meth:`Motion.ahead`: a planned walk played open loop) is stepped in one
``mujoco.rollout`` call per world instead (in segments when ``stop_on_fall``), which gives
exactly the states of ticking it (tested).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import mujoco.batch
import numpy as np
from mujoco import rollout

from naogait.model.robot import robot as robot_of
from naogait.sim.config import SimConfig
from naogait.sim.controls import ServoMap, rest_ctrl, servo_ctrl
from naogait.sim.falls import fallen
from naogait.sim.model import SimModel
from naogait.sim.motion import Motion, Targets
from naogait.sim.sensing import SensorReader

FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS
_INTEGRATION = mujoco.mjtState.mjSTATE_INTEGRATION
#: A world that stops on a fall is checked every this many seconds on the fast path.
SEGMENT = 1.0


@dataclass(frozen=True)
class Run:
    """What :meth:`Simulator.run` recorded, per world, for every physics step from the start
    of the settling: ``states`` (W, S, nstate) (full physics state after the step), ``sensors``
    (W, S, nsensordata); ``n_steps`` (W,) how many steps each world ran (a world stopped on a
    fall has fewer: its later rows repeat its last), ``n_settle`` steps of settling first."""

    states: np.ndarray
    sensors: np.ndarray
    n_steps: np.ndarray
    n_settle: int

    def world(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """States and sensors of world ``i``, up to where it stopped."""
        n = int(self.n_steps[i])
        return self.states[i, :n], self.sensors[i, :n]


class Simulator:
    """Steps motions in ``worlds`` worlds of one model layout (``sim``), on ``threads``
    threads; world i on ``models[i]`` if given (the same layout), else on ``sim.mj``."""

    def __init__(
        self,
        sim: SimModel,
        cfg: SimConfig,
        models: Sequence[mujoco.MjModel] | None = None,
        threads: int = 1,
    ) -> None:
        self.sim, self.cfg, self.threads = sim, cfg, max(1, int(threads))
        self.models = list(models) if models is not None else None
        self.dt = cfg.timestep
        #: physics steps per motion tick: the robot's cycle (10 ms DCM, 12 ms LoLA)
        self.per_tick = max(1, round(robot_of(cfg.robot).cycle / cfg.timestep))
        #: physics steps a command takes to reach the motors (the robot's latency)
        self.delay = round(cfg.command_delay / cfg.timestep)
        self.reader = SensorReader(sim, cfg.fsr_max)
        self.servo = ServoMap.of(sim)
        self._out: dict[object, np.ndarray] = {}

    def _models(self, worlds: int) -> list[mujoco.MjModel]:
        return self.models if self.models is not None else [self.sim.mj] * worlds

    def run(
        self,
        motion: Motion,
        state0: np.ndarray,
        worlds: int = 1,
        duration: float | None = None,
        offsets: np.ndarray | None = None,
        extra: np.ndarray | None = None,
        stop_on_fall: bool = False,
        Rf: np.ndarray | None = None,
    ) -> Run:
        """Settle, then run ``motion`` for ``duration`` [s] (default: the motion's own).

        Args:
            motion: what moves the robot.
            state0: the full physics state at release (nstate,), or one per world (W, nstate).
            worlds: W (the number of ``models`` when they are given).
            duration: the run after the settling [s].
            offsets: calibration offsets of the motors' targets [rad] (W, 23), or None.
            extra: controls added to every step's, settling included (W, S, nu), or None.
            stop_on_fall: stop stepping a world once it has fallen.
            Rf: the floor frame (3, 3) the fall test measures heights in (default flat).
        """
        w = len(self.models) if self.models is not None else int(worlds)
        s0 = np.broadcast_to(np.asarray(state0, dtype=float), (w, len(np.asarray(state0).T)))
        floor = np.eye(3) if Rf is None else Rf
        ctrl = self.controls_ahead(motion, duration, offsets, w)
        n_settle = round(self.cfg.settle / self.dt)
        if ctrl is not None:
            if extra is not None:
                ctrl = ctrl + extra[:, : ctrl.shape[1]]
            return self.replay(ctrl, s0, stop_on_fall, floor, n_settle)
        span = motion.duration if duration is None else duration
        n_walk = round(span / self.dt) + 1
        settle = rest_ctrl(self.sim, self._ctrl(motion.first(), offsets, w), motion.first().qd)
        return self._tick(motion, s0, settle, n_settle, n_walk, offsets, extra, stop_on_fall, floor)

    def controls_ahead(
        self,
        motion: Motion,
        duration: float | None = None,
        offsets: np.ndarray | None = None,
        worlds: int = 1,
    ) -> np.ndarray | None:
        """The controls (W, S, nu) of every step, settling included, of a motion known ahead
        (:meth:`Motion.ahead`) run for ``duration`` [s]; None for a motion that is not."""
        n_settle = round(self.cfg.settle / self.dt)
        span = motion.duration if duration is None else duration
        n_walk = round(span / self.dt) + 1
        motion.reset(worlds, self.dt, self.per_tick)
        known = motion.ahead(np.arange(n_walk) * self.dt)
        if known is None:
            return None
        settle = rest_ctrl(self.sim, self._ctrl(motion.first(), offsets, worlds), motion.first().qd)
        ctrl = np.zeros((worlds, n_settle + n_walk, self.sim.mj.nu))
        ctrl[:, :n_settle, : self.sim.n_motors] = settle[:, :1]
        ctrl[:, n_settle:, : self.sim.n_motors] = self._ctrl(known, offsets, worlds)
        return self._delayed(ctrl)

    def _delayed(self, ctrl: np.ndarray) -> np.ndarray:
        """The motor controls :attr:`delay` steps late: each step applies the one of
        ``delay`` steps before, the first steps the first (the push controls are not the
        robot's: they are not delayed)."""
        d, nm = self.delay, self.sim.n_motors
        if d == 0:
            return ctrl
        out = ctrl.copy()
        out[:, d:, :nm] = ctrl[:, :-d, :nm]
        out[:, :d, :nm] = ctrl[:, :1, :nm]
        return out

    def _ctrl(self, tg: Targets, offsets: np.ndarray | None, w: int) -> np.ndarray:
        """Servo controls (W, K, n_motors) of targets (W or 1, K, 24)."""
        off = None if offsets is None else np.asarray(offsets)[:, None, :]
        u = servo_ctrl(self.servo, tg.q, tg.qd, tg.tau, off)
        return np.broadcast_to(u, (w, *u.shape[1:])) if len(u) != w else u

    def replay(
        self,
        ctrl: np.ndarray,
        s0: np.ndarray,
        stop: bool = False,
        Rf: np.ndarray | None = None,
        n_settle: int = 0,
    ) -> Run:
        """Step worlds from states ``s0`` (W, nstate) through controls known ahead ``ctrl``
        (W, S, nu) (the fast path of :meth:`run`, also for resuming a walk from a saved
        state): ``mujoco.rollout``, in segments of :data:`SEGMENT` when ``stop`` (on a fall,
        measured in the floor frame ``Rf``)."""
        Rf = np.eye(3) if Rf is None else Rf
        w, n = ctrl.shape[:2]
        models = self._models(w)
        datas = [mujoco.MjData(models[0]) for _ in range(max(1, min(self.threads, w)))]
        if not stop:
            states, sensors = rollout.rollout(models, datas, s0, ctrl)
            return Run(states, sensors, np.full(w, n), n_settle)
        seg = max(1, round(SEGMENT / self.dt))
        states = np.empty((w, n, len(s0[0])))
        sensors = np.empty((w, n, models[0].nsensordata))
        state, alive, done = s0.copy(), np.arange(w), np.full(w, n)
        for a in range(0, n, seg):
            if not len(alive):
                break
            b = min(a + seg, n)
            st, se = rollout.rollout(
                [models[i] for i in alive], datas, state[alive], ctrl[alive, a:b]
            )
            states[alive, a:b], sensors[alive, a:b] = st, se
            state[alive] = st[:, -1]
            down = self._fallen(se[:, -1], s0[alive], Rf)
            done[alive[down]] = b
            alive = alive[~down]
        _hold(states, sensors, done)
        return Run(states, sensors, done, n_settle)

    def _fallen(self, sensors: np.ndarray, s0: np.ndarray, Rf: np.ndarray) -> np.ndarray:
        pos = self.sim.sensor(sensors, "torso_pos")
        quat = self.sim.sensor(sensors, "torso_quat")
        return np.asarray(fallen(pos, quat, s0[:, 1:4], self.cfg, Rf), dtype=bool)

    def _batch(self, s0: np.ndarray) -> mujoco.batch.Batch:
        m = self.sim.mj
        batch = mujoco.batch.Batch(m, len(s0), nthread=self.threads)
        if self.models is not None:
            batch.set_models(self.models)
        data = mujoco.MjData(m)
        row = np.empty(mujoco.mj_stateSize(m, _INTEGRATION))
        for i, s in enumerate(s0):
            mujoco.mj_setState(m, data, s, FULL)
            mujoco.mj_getState(m, data, row, _INTEGRATION)
            batch.state[i] = row
        return batch

    def _tick(
        self,
        motion: Motion,
        s0: np.ndarray,
        settle: np.ndarray,
        n_settle: int,
        n_walk: int,
        offsets: np.ndarray | None,
        extra: np.ndarray | None,
        stop: bool,
        Rf: np.ndarray,
    ) -> Run:
        """Tick by tick on ``mujoco.batch`` (module docstring)."""
        w, nu, nm = len(s0), self.sim.mj.nu, self.sim.n_motors
        n = n_settle + n_walk
        states = np.empty((w, n, len(s0[0])))
        sensors = np.empty((w, n, self.sim.mj.nsensordata))
        batch = self._batch(s0)
        alive, done = np.arange(w), np.full(w, n)
        ctrl = np.zeros((w, n_settle, nu))
        ctrl[:, :, :nm] = settle[:, :1]
        if extra is not None:
            ctrl += extra[:, :n_settle]
        self._step(batch, ctrl, states, sensors, 0, alive)
        prev = settle[:, 0]
        # with a command delay: every step's motor controls as the motion sent them
        sent = np.empty((w, n, nm)) if self.delay else None
        if sent is not None:
            sent[:, :n_settle] = settle[:, :1]
        for k in range(math.ceil(n_walk / self.per_tick)):
            if not len(alive):
                break
            a = n_settle + k * self.per_tick
            b = min(a + self.per_tick, n)
            y = sensors[:, a - 1]
            now = self.reader(y, states[:, a - 1, 1 : 1 + self.sim.mj.nq])
            tg = motion.tick(now, np.full(w, k * self.per_tick * self.dt))
            u = self._ctrl(tg, offsets, w)
            if u.shape[1] == 1:  # one target for the cycle's end: ramped to, as the DCM does
                frac = np.arange(1, self.per_tick + 1)[None, :, None] / self.per_tick
                end = u[:, 0][:, None]
                u, prev = prev[:, None] + (end - prev[:, None]) * frac, u[:, 0]
            else:
                prev = u[:, -1]
            ctrl = np.zeros((w, b - a, nu))
            if sent is None:
                ctrl[:, :, :nm] = u[:, : b - a]
            else:
                sent[:, a:b] = u[:, : b - a]
                ctrl[:, :, :nm] = sent[:, np.maximum(np.arange(a, b) - self.delay, 0)]
            if extra is not None:
                ctrl += extra[:, a:b]
            self._step(batch, ctrl, states, sensors, a, alive)
            if stop:
                down = self._fallen(sensors[alive, b - 1], s0[alive], Rf)
                done[alive[down]] = b
                alive = alive[~down]
        _hold(states, sensors, done)
        return Run(states, sensors, done, n_settle)

    def _step(
        self,
        batch: mujoco.batch.Batch,
        ctrl: np.ndarray,
        states: np.ndarray,
        sensors: np.ndarray,
        a: int,
        alive: np.ndarray,
    ) -> None:
        n, w = ctrl.shape[1], len(alive)
        if self._out.get("shape") != (w, n):  # the record buffers, reused while they fit
            self._out = {
                "shape": (w, n),  # type: ignore[dict-item]
                FULL: np.empty((w, n, states.shape[2])),
                "sensordata": np.empty((w, n, sensors.shape[2])),
            }
        bufs = {k: v for k, v in self._out.items() if k != "shape"}
        everyone = w == len(states)
        out = batch.rollout(
            n,
            control=ctrl if everyone else ctrl[alive],
            record=(FULL, "sensordata"),
            ids=None if everyone else alive,
            out=bufs,
        )
        if everyone:
            states[:, a : a + n] = out[FULL]
            sensors[:, a : a + n] = out["sensordata"]
        else:
            states[alive, a : a + n] = out[FULL]
            sensors[alive, a : a + n] = out["sensordata"]


def _hold(states: np.ndarray, sensors: np.ndarray, done: np.ndarray) -> None:
    """A stopped world's later rows repeat its last."""
    n = states.shape[1]
    for i in np.flatnonzero(done < n):
        states[i, done[i] :] = states[i, done[i] - 1]
        sensors[i, done[i] :] = sensors[i, done[i] - 1]


__all__ = ["FULL", "Run", "Simulator"]
