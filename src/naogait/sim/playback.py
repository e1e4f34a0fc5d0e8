"""Play joint trajectories on the MuJoCo Nao: settle, walk, record.

1. The robot is put on the floor in the trajectory's first posture, soles flat, at rest, and
   held there for ``settle`` seconds by its servos (settled, not dropped).
2. The walk: position targets for the 23 motors (LHipYawPitch drives both HipYawPitch joints
   through the model's equality constraint), linearly interpolated at every physics step
   between the trajectory's samples (:mod:`naogait.sim.controls`), stepped in C by
   ``mujoco.rollout``, one thread per walk of a batch.
3. Recording: every physics step, the sensors (8 FSR touch sensors, frame poses, actuator
   torques, IMU) and the state; at ``record_rate`` the contact CoP and ZMP. The per-walk
   post-processing of a batch runs on the same threads (numpy releases the GIL).
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor

import mujoco
import numpy as np
from mujoco import rollout

from naogait.errors import ParameterError
from naogait.kinematics.joints import JointTrajectory
from naogait.sim.config import SimConfig
from naogait.sim.controls import Controls, controls, floor_quat, frozen_joints, initial_state
from naogait.sim.model import SimModel, sim_model
from naogait.sim.result import SimResult, build_result

#: Largest number of threads a batch uses.
MAX_THREADS = 256


def check_threads(threads: int) -> int:
    """Validate a thread count (1 ... MAX_THREADS)."""
    if isinstance(threads, bool) or not isinstance(threads, int) or not 1 <= threads <= MAX_THREADS:
        raise ParameterError("threads", threads, f"must be an integer in [1, {MAX_THREADS}]")
    return threads


def pad_controls(ctrls: Sequence[np.ndarray]) -> np.ndarray:
    """Stack per-walk controls (S_i, nu), holding each walk's last control to the longest."""
    nstep = max(len(u) for u in ctrls)
    return np.stack([np.vstack([u, np.tile(u[-1], (nstep - len(u), 1))]) for u in ctrls])


def run_rollout(
    models: mujoco.MjModel | Sequence[mujoco.MjModel],
    states0: np.ndarray,
    ctrl: np.ndarray,
    threads: int,
) -> tuple[np.ndarray, np.ndarray]:
    """``mujoco.rollout`` of walks (B, S, nu) from states (B, nstate) on one model or one
    model per walk, with ``threads`` MjData; returns states (B, S, nstate) and sensors."""
    first = models if isinstance(models, mujoco.MjModel) else models[0]
    datas = [mujoco.MjData(first) for _ in range(max(1, min(threads, len(states0))))]
    states, sensors = rollout.rollout(models, datas, states0, ctrl)
    return states, sensors


def simulate_batch(
    trajectories: Sequence[JointTrajectory], cfg: SimConfig | None = None, threads: int = 1
) -> list[SimResult]:
    """Simulate several joint trajectories, ``threads`` at a time (MuJoCo's threaded rollout;
    trajectories played on different models, e.g. with different still arms, run as separate
    rollouts). Results are bit-identical to simulating each trajectory alone."""
    cfg = cfg or SimConfig()
    check_threads(threads)
    groups: dict[tuple[object, ...], list[int]] = {}
    for k, jt in enumerate(trajectories):
        groups.setdefault((frozen_joints(jt, cfg), floor_quat(jt)), []).append(k)
    results: dict[int, SimResult] = {}
    for (frozen, quat), members in groups.items():
        sim = sim_model(cfg.servo, cfg.timestep, frozen, quat)  # type: ignore[arg-type]
        jts = [trajectories[k] for k in members]
        ctrls = [controls(jt, sim, cfg) for jt in jts]
        states0 = np.stack([initial_state(jt, sim) for jt in jts])
        states, sensors = run_rollout(
            sim.mj, states0, pad_controls([u.ctrl for u in ctrls]), threads
        )
        results |= dict(
            zip(
                members,
                post_process(jts, sim, cfg, states, sensors, states0, ctrls, threads),
                strict=True,
            )
        )
    return [results[k] for k in range(len(trajectories))]


def post_process(
    jts: Sequence[JointTrajectory],
    sim: SimModel,
    cfg: SimConfig,
    states: np.ndarray,
    sensors: np.ndarray,
    states0: np.ndarray,
    ctrls: Sequence[Controls],
    threads: int,
) -> list[SimResult]:
    """:func:`build_result` of every walk of a rollout, on ``threads`` threads."""

    def one(i: int) -> SimResult:
        u = ctrls[i]
        n = len(u.ctrl)
        return build_result(
            jts[i], sim, cfg, states[i, :n], sensors[i, :n], u.n_settle, states0[i], u.motor_ff
        )

    if threads <= 1 or len(jts) == 1:
        return [one(i) for i in range(len(jts))]
    with ThreadPoolExecutor(max_workers=threads) as pool:
        return list(pool.map(one, range(len(jts))))


def simulate(jt: JointTrajectory, cfg: SimConfig | None = None) -> SimResult:
    """Simulate one joint trajectory (see the module docstring)."""
    return simulate_batch([jt], cfg, threads=1)[0]
