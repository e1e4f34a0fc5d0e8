"""Play a joint trajectory on the MuJoCo Nao: settle, walk, record.

1. The robot is put on the floor in the trajectory's first posture, soles flat, at rest, and
   held there for ``settle`` seconds by its servos (settled, not dropped).
2. The walk: position targets for the 23 motors (LHipYawPitch drives both HipYawPitch joints
   through the model's equality constraint), linearly interpolated at every physics step
   between the trajectory's samples, stepped in C by ``mujoco.rollout`` (one thread per
   batch item).
3. Recording: every physics step, the sensors (8 FSR touch sensors, torso pose, actuator
   torques) and the state; at ``record_rate`` the exact contact forces (post-processing with
   ``mj_forward`` on the recorded states, which reproduces the step's contacts exactly).
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np
from mujoco import rollout

from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.sim.config import SimConfig
from naogait.sim.feedforward import motor_feedforward
from naogait.sim.model import SimModel, sim_model
from naogait.sim.result import SimResult, build_result

_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


def still_joints(jt: JointTrajectory) -> tuple[tuple[str, float], ...]:
    """Arm and head joints whose angle never changes in the trajectory, with that angle [rad]."""
    legs = set(c.LEG_JOINTS["left"]) | set(c.LEG_JOINTS["right"])
    return tuple(
        (name, float(jt.q[0, j]))
        for j, name in enumerate(c.JOINT_NAMES)
        if name not in legs and np.ptp(jt.q[:, j]) == 0.0
    )


def playback_model(jt: JointTrajectory, cfg: SimConfig) -> SimModel:
    """The model a trajectory is played on: still arm/head joints welded if
    ``cfg.freeze_still_joints``."""
    return sim_model(cfg.servo, cfg.timestep, _frozen(jt, cfg))


def _frozen(jt: JointTrajectory, cfg: SimConfig) -> tuple[tuple[str, float], ...]:
    return still_joints(jt) if cfg.freeze_still_joints else ()


class _Interpolation:
    """Linear interpolation from sample times ``tp`` (N,) to times ``t`` (S,), for many
    columns at once (``np.interp`` column by column, vectorised)."""

    def __init__(self, tp: np.ndarray, t: np.ndarray) -> None:
        k = np.clip(np.searchsorted(tp, t, side="right") - 1, 0, len(tp) - 2)
        self.k = k
        self.w = np.clip((t - tp[k]) / (tp[k + 1] - tp[k]), 0.0, 1.0)[:, None]

    def __call__(self, fp: np.ndarray) -> np.ndarray:
        return fp[self.k] * (1.0 - self.w) + fp[self.k + 1] * self.w


def _controls(
    jt: JointTrajectory, sim: SimModel, cfg: SimConfig, n_settle: int
) -> tuple[np.ndarray, np.ndarray]:
    """Per physics step: the controls of the model's actuators, and the feedforward torques
    of all 23 motors [N m] (the holding torque of frozen ones, for their energy).

    Settle on q(0), then the trajectory interpolated linearly, as
    ``ctrl = q* + (kd dq* + tau_ff) / kp`` so that MuJoCo's position actuator
    ``kp (ctrl - q) - kd dq`` applies ``kp (q* - q) + kd (dq* - dq) + tau_ff``."""
    n_walk = round((jt.t[-1] - jt.t[0]) / cfg.timestep)
    t = jt.t[0] + np.arange(n_walk + 1) * cfg.timestep
    motor_joints = np.array([c.JOINT_INDEX[n] for n in c.MOTOR_NAMES])
    act = motor_joints[sim.actuated]
    lo, hi = c.LOWER[act], c.UPPER[act]
    at = _Interpolation(jt.t, t)
    q, qd = at(jt.q[:, act]), at(jt.qd[:, act])
    qd[(q <= lo) | (q >= hi)] = 0.0
    q = np.clip(q, lo, hi)
    m = sim.model
    kd_qd = -m.actuator_biasprm[:, 2] * qd  # biasprm[2] = -kv = -kd
    need_ff = cfg.feedforward or not sim.actuated.all()
    ff = motor_feedforward(jt, sim) if need_ff else np.zeros((len(jt.t), len(motor_joints)))
    ff_steps = at(ff)
    shift = kd_qd + (ff_steps[:, sim.actuated] if cfg.feedforward else 0.0)
    u = q + shift / m.actuator_gainprm[:, 0]
    u0 = u[0] - kd_qd[0] / m.actuator_gainprm[:, 0]  # at rest
    return (
        np.vstack([np.tile(u0, (n_settle, 1)), u]),
        np.vstack([np.tile(ff_steps[0], (n_settle, 1)), ff_steps]),
    )


def initial_state(jt: JointTrajectory, sim: SimModel) -> np.ndarray:
    """The full physics state at rest on the floor in the first posture."""
    data = mujoco.MjData(sim.model)
    sim.set_posture(data, jt.q[0])
    state = np.empty(mujoco.mj_stateSize(sim.model, _STATE))
    mujoco.mj_getState(sim.model, data, state, _STATE)
    return state


def simulate_batch(
    trajectories: Sequence[JointTrajectory], cfg: SimConfig | None = None, threads: int = 1
) -> list[SimResult]:
    """Simulate several joint trajectories, ``threads`` at a time (MuJoCo's threaded rollout;
    trajectories played on different models, e.g. with different still arms, run as separate
    rollouts).

    Results are bit-identical to simulating each trajectory alone.
    """
    cfg = cfg or SimConfig()
    n_settle = round(cfg.settle / cfg.timestep)
    groups: dict[tuple[tuple[str, float], ...], list[int]] = {}
    for k, jt in enumerate(trajectories):
        groups.setdefault(_frozen(jt, cfg), []).append(k)
    results: dict[int, SimResult] = {}
    for frozen, members in groups.items():
        sim = sim_model(cfg.servo, cfg.timestep, frozen)
        jts = [trajectories[k] for k in members]
        controls = [_controls(jt, sim, cfg, n_settle) for jt in jts]
        nstep = max(len(u) for u, _ in controls)
        padded = np.stack(
            [np.vstack([u, np.tile(u[-1], (nstep - len(u), 1))]) for u, _ in controls]
        )
        states0 = np.stack([initial_state(jt, sim) for jt in jts])
        datas = [mujoco.MjData(sim.model) for _ in range(max(1, threads))]
        states, sensors = rollout.rollout(sim.model, datas, states0, padded)
        for i, (k, jt) in enumerate(zip(members, jts, strict=True)):
            n = len(controls[i][0])
            results[k] = build_result(
                jt, sim, cfg, states[i, :n], sensors[i, :n], n_settle, states0[i], controls[i][1]
            )
    return [results[k] for k in range(len(trajectories))]


def simulate(jt: JointTrajectory, cfg: SimConfig | None = None) -> SimResult:
    """Simulate one joint trajectory (see the module docstring)."""
    return simulate_batch([jt], cfg, threads=1)[0]
