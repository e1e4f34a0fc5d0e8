"""Synthetic stand recordings: what a robot with known servo numbers would record for an
excitation, from naogait's own MuJoCo (the test of identification, docs/sysid.md) — with the
V5's encoder quantisation, sensor noise and a command-to-encoder latency."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Final

import mujoco
import numpy as np
from mujoco import rollout

from naogait.model import constants as c
from naogait.model.actuation import ServoParams
from naogait.model.profile import JointServo
from naogait.sysid.stand import delayed, initial_qpos, resample, stand_controls, stand_spec

if TYPE_CHECKING:
    from naogait.sim.motion import Sensors

#: The V5's joint encoders: 12-bit magnetic rotary encoders, 2 pi / 4096 [rad] a count.
QUANTUM: Final = 2 * np.pi / 4096
#: The encoders' noise, 1 sigma [rad] (about a count).
NOISE: Final = 0.001
_ENCODED = tuple(j for j in c.ALL_LEG_JOINTS)


def synthesize(
    t: np.ndarray,
    q_cmd: np.ndarray,
    servo: ServoParams | None = None,
    latency_ticks: int = 1,
    noise: float = NOISE,
    quantum: float = QUANTUM,
    seed: int = 0,
) -> np.ndarray:
    """The measured angles (N, 24) [rad] (the legs'; the others are the commands) of a robot
    on the stand with ``servo``'s numbers told ``q_cmd`` (N, 24) at times ``t`` (10-ms grid),
    the commands acting ``latency_ticks`` late, each reading with Gaussian ``noise`` [rad]
    and rounded to ``quantum`` [rad] (0: none)."""
    model = stand_spec(servo, _ENCODED).compile()
    fine_t, fine_q = resample(t, delayed(q_cmd, latency_ticks), model.opt.timestep)
    ctrl = stand_controls(model, fine_t, fine_q)
    data = mujoco.MjData(model)
    data.qpos[:] = initial_qpos(model, q_cmd[0])
    mujoco.mj_forward(model, data)
    size = mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    state0 = np.empty(size)
    mujoco.mj_getState(model, data, state0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    _, sensors = rollout.rollout(model, data, state0, ctrl[:-1])
    enc = np.vstack([[q_cmd[0][[c.JOINT_INDEX[j] for j in _ENCODED]]], sensors[0]])
    per = round(0.01 / model.opt.timestep)
    out = q_cmd.copy()
    read = encoders(enc[::per][: len(t)], noise, quantum, seed)
    out[: len(read), [c.JOINT_INDEX[j] for j in _ENCODED]] = read
    return out


def encoders(q: np.ndarray, noise: float, quantum: float, seed: int) -> np.ndarray:
    """The true angles ``q`` [rad] as the encoders read them: Gaussian ``noise`` [rad]
    (seeded ``seed``) added, rounded to ``quantum`` [rad] (0: none of either)."""
    rng = np.random.default_rng(seed)
    read = q + rng.normal(0.0, noise, q.shape) if noise > 0 else q
    return np.round(read / quantum) * quantum if quantum > 0 else read


def simulate_one_foot(
    t: np.ndarray, q_cmd: np.ndarray, servo: ServoParams | None = None, latency_ticks: int = 1
) -> Sensors:
    """What a robot on the floor with ``servo``'s numbers reads, exactly, at each 10-ms tick
    ``t`` [s] told ``q_cmd`` (N, 24) [rad] (:class:`~naogait.sim.motion.Sensors`: its angles
    [rad], FSRs [N], inertial angles [rad] ...): naogait's simulation (the measured sole, the
    servos angle-only), the commands reaching the motors ``latency_ticks`` ticks late."""
    from naogait.kinematics.joints import joints_from_angles
    from naogait.sim.config import SimConfig
    from naogait.sim.model import sim_model
    from naogait.sim.motion import Playback
    from naogait.sim.sensing import SensorReader
    from naogait.sim.simulator import Simulator

    cfg = SimConfig(command_delay=0.01 * latency_ticks)
    sim = sim_model(servo or ServoParams(), cfg.timestep, sole_name=cfg.sole, robot=cfg.robot)
    data = mujoco.MjData(sim.mj)
    sim.set_posture(data, q_cmd[0])
    run = Simulator(sim, cfg).run(Playback(joints_from_angles(t, q_cmd)), sim.state(data))
    states, sensors = run.world(0)
    per = round(0.01 / cfg.timestep)
    at = run.n_settle - 1 + per * np.arange(len(t))  # the state at each tick's instant
    return SensorReader(sim, cfg.fsr_max)(sensors[at], states[at, 1 : 1 + sim.mj.nq])


def synthesize_one_foot(
    t: np.ndarray,
    q_cmd: np.ndarray,
    servo: ServoParams | None = None,
    latency_ticks: int = 1,
    noise: float = NOISE,
    quantum: float = QUANTUM,
    seed: int = 0,
) -> tuple[np.ndarray, np.ndarray]:
    """What a robot on the floor with ``servo``'s numbers records told ``q_cmd`` (N, 24)
    [rad] at times ``t`` (10-ms grid; the one-foot excitation, :mod:`naogait.sysid.one_foot`;
    :func:`simulate_one_foot`): the measured angles (N, 24) [rad] (the legs' with ``noise``
    and ``quantum`` as in :func:`synthesize`; the others the commands) and the 8 FSRs (N, 8)
    [kg, as NAOqi reports them]."""
    read = simulate_one_foot(t, q_cmd, servo, latency_ticks)
    cols = [c.JOINT_INDEX[j] for j in _ENCODED]
    out = q_cmd.copy()
    out[:, cols] = encoders(read.q[:, cols], noise, quantum, seed)
    return out, read.fsr / 9.81


def perturbed(
    joints: Sequence[str], seed: int, spread: float = 0.2, armature: bool = False
) -> dict[str, JointServo]:
    """Servo numbers of a made-up robot (the synthetic tests' and docs/sysid.md's): per joint
    kp, damping and torque limit (and with ``armature`` the armature; otherwise the motor's
    nominal) each drawn within ``spread`` of nominal (the torque limit then 10 % lower: a
    worn motor), friction 0.03 N m."""
    from naogait.sysid.problem import nominal

    rng = np.random.default_rng(seed)
    out = {}
    for j in joints:
        n, f = nominal(j), rng.uniform(1.0 - spread, 1.0 + spread, 4)
        arm = n.armature * f[2] if armature else n.armature
        out[j] = JointServo(n.kp * f[0], n.damping * f[1], arm, 0.03, n.torque_limit * f[3] * 0.9)
    return out


def recording_csv(
    t: np.ndarray, q_cmd: np.ndarray, q_meas: np.ndarray, fsr: np.ndarray | None = None
) -> str:
    """A recording's CSV text in the layout the exported excitation script writes (time [s];
    per leg joint its measured and commanded angle [rad]; with the 8 FSRs [kg] (a one-foot
    recording) every joint's measured angle too, :mod:`naogait.export.recordings`)."""
    measured = _ENCODED if fsr is None else c.JOINT_NAMES
    mcols = [c.JOINT_INDEX[j] for j in measured]
    cols = [c.JOINT_INDEX[j] for j in _ENCODED]
    header = ["time"] + list(measured) + [f"{j}/Command" for j in _ENCODED]
    header += list(c.FSR_KEYS) if fsr is not None else []
    rows = [",".join(header)]
    for k in range(len(t)):
        vals = [t[k], *q_meas[k, mcols], *q_cmd[k, cols], *(() if fsr is None else fsr[k])]
        rows.append(",".join(f"{v:.9g}" for v in vals))
    return "\n".join(rows) + "\n"


__all__ = [
    "NOISE",
    "QUANTUM",
    "encoders",
    "perturbed",
    "recording_csv",
    "simulate_one_foot",
    "synthesize",
    "synthesize_one_foot",
]
