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
from naogait.sim.config import SimConfig
from naogait.sim.model import SimModel, sim_model
from naogait.sim.result import SimResult, build_result

_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


def _targets(jt: JointTrajectory, sim: SimModel, cfg: SimConfig, n_settle: int) -> np.ndarray:
    """Motor targets per physics step: settle on q(0), then q(t) interpolated linearly."""
    motors = np.flatnonzero(sim.ctrl_idx >= 0)
    n_walk = round((jt.t[-1] - jt.t[0]) / cfg.timestep)
    t = jt.t[0] + np.arange(n_walk + 1) * cfg.timestep
    q = np.stack([np.interp(t, jt.t, jt.q[:, j]) for j in motors], axis=1)
    q = np.clip(q, sim.model.actuator_ctrlrange[:, 0], sim.model.actuator_ctrlrange[:, 1])
    return np.vstack([np.tile(q[0], (n_settle, 1)), q])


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
    """Simulate several joint trajectories, ``threads`` at a time (MuJoCo's threaded rollout).

    Results are bit-identical to simulating each trajectory alone.
    """
    cfg = cfg or SimConfig()
    sim = sim_model(cfg.servo, cfg.timestep)
    n_settle = round(cfg.settle / cfg.timestep)
    controls = [_targets(jt, sim, cfg, n_settle) for jt in trajectories]
    nstep = max(len(u) for u in controls)
    padded = np.stack([np.vstack([u, np.tile(u[-1], (nstep - len(u), 1))]) for u in controls])
    states0 = np.stack([initial_state(jt, sim) for jt in trajectories])
    datas = [mujoco.MjData(sim.model) for _ in range(max(1, threads))]
    states, sensors = rollout.rollout(sim.model, datas, states0, padded)
    return [
        build_result(
            jt,
            sim,
            cfg,
            states[k, : len(controls[k])],
            sensors[k, : len(controls[k])],
            n_settle,
            states0[k],
        )
        for k, jt in enumerate(trajectories)
    ]


def simulate(jt: JointTrajectory, cfg: SimConfig | None = None) -> SimResult:
    """Simulate one joint trajectory (see the module docstring)."""
    return simulate_batch([jt], cfg, threads=1)[0]
