"""Turn a rollout (states and sensors at every physics step) into a :class:`SimResult`."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.sim.config import SimConfig
from naogait.sim.energy import Energy, energy_from_steps
from naogait.sim.model import SimModel

_FSR = tuple(c.FSR_NAMES["left"]) + tuple(c.FSR_NAMES["right"])
#: sensor values before the actuator torques: 8 FSR zones, 3 frames x (position, quaternion)
_N_POSE = 8 + 3 * 7


@dataclass(frozen=True)
class SimResult:
    """A simulated walk, sampled at ``record_rate`` from the start of the walk (t = 0 after
    the settling).

    Attributes:
        t: times [s], (M,).
        fsr: the 8 FSR readings [N], clipped to the sensor range, (M, 8) in the order
            LFsrFL LFsrFR LFsrRL LFsrRR RFsrFL RFsrFR RFsrRL RFsrRR; fsr_clipped flags them.
        fsr_raw: the unclipped forces on each FSR region [N].
        cop: exact centre of pressure of each foot from the contacts [m], (M, 2, 2) (left,
            right; the sole centroid when the foot carries nothing); load: its normal force [N].
        zmp_contact: total ZMP from the contact forces [m], (M, 2).
        zmp_fsr: total ZMP from the clipped FSR readings at the FSR positions, as the thesis
            computes it [m], (M, 2).
        torso_pos: torso origin [m], (M, 3); torso_quat (w, x, y, z), (M, 4); torso_tilt [rad].
        sole_pos: origins of the l_sole and r_sole frames [m], (M, 2, 3); sole_quat their
            orientations (w, x, y, z), (M, 2, 4).
        q: joint angles [rad], (M, 24).
        fell, t_fall: whether and when [s] the robot fell (NaN-free: t_fall = -1 if not).
        distance: advance of the torso along the walking direction [m]; speed [m/s];
            lateral_deviation: final sideways offset of the torso from the straight path [m];
            max_lateral_deviation [m]; heading_error: final yaw [rad].
        energy: per-joint mechanical energy, torque squared integral, estimated current.
        feedforward: whether the servos got the model's torque feedforward.
    """

    t: np.ndarray
    fsr: np.ndarray
    fsr_raw: np.ndarray
    fsr_clipped: np.ndarray
    cop: np.ndarray
    load: np.ndarray
    zmp_contact: np.ndarray
    zmp_fsr: np.ndarray
    torso_pos: np.ndarray
    torso_quat: np.ndarray
    torso_tilt: np.ndarray
    sole_pos: np.ndarray
    sole_quat: np.ndarray
    q: np.ndarray
    fell: bool
    t_fall: float
    distance: float
    speed: float
    lateral_deviation: float
    max_lateral_deviation: float
    heading_error: float
    energy: Energy
    feedforward: bool


def _rot(quat: np.ndarray) -> np.ndarray:
    """(M, 4) w, x, y, z -> (M, 3, 3)."""
    w, x, y, z = quat.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=1,
    )


def _points_world(pos: np.ndarray, R: np.ndarray, local: np.ndarray) -> np.ndarray:
    """Sole-frame points (K, 2) on the sole plane -> world xy (M, K, 2), for sole origins
    ``pos`` (M, 3) and orientations ``R`` (M, 3, 3)."""
    return pos[:, None, :2] + np.swapaxes(R[:, :2, :2] @ local.T, 1, 2)


def _cop(forces: np.ndarray, points: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    total = forces.sum(axis=1, keepdims=True)
    cop = (forces[:, :, None] * points).sum(axis=1) / np.maximum(total, 1e-12)
    return np.where(total > 1e-9, cop, fallback)


def _corners(side: c.Side) -> np.ndarray:
    """Sole box corners in the FSR order (FL, FR, RL, RR) [m]."""
    x0, x1, y0, y1 = c.SOLE_RECT_LEFT
    if side == "right":
        y0, y1 = -y1, -y0
    return np.array([[x1, y1], [x1, y0], [x0, y1], [x0, y0]])


def build_result(
    jt: JointTrajectory,
    sim: SimModel,
    cfg: SimConfig,
    states: np.ndarray,
    sensors: np.ndarray,
    n_settle: int,
    state0: np.ndarray,
    motor_ff: np.ndarray,
) -> SimResult:
    """States (S, nstate) and sensors (S, nsensor) of every physics step -> SimResult.

    ``motor_ff`` (S, 23) [N m]: the feedforward torques of all motors at every step, which
    are the torques of the model's frozen motors (zero velocity)."""
    m = sim.model
    nq, nv = m.nq, m.nv
    qvel_all = states[:, 1 + nq : 1 + nq + nv]
    sub = cfg.substeps
    walk = np.arange(n_settle, len(states), sub)
    t = (walk - n_settle + 1) * cfg.timestep
    s = sensors[walk]
    fsr_raw = s[:, :8]
    fsr = np.clip(fsr_raw, 0.0, cfg.fsr_max)
    torso_pos, torso_quat = s[:, 8:11], s[:, 11:15]
    sole = {"left": (s[:, 15:18], s[:, 18:22]), "right": (s[:, 22:25], s[:, 25:29])}
    cop, load, fsr_pts, cop_fsr = [], [], [], []
    sides: tuple[c.Side, c.Side] = ("left", "right")
    for k, side in enumerate(sides):
        pos, quat = sole[side]
        R_sole = _rot(quat)
        corners = _points_world(pos, R_sole, _corners(side))
        centre = corners.mean(axis=1)
        zone = fsr_raw[:, 4 * k : 4 * k + 4]
        cop.append(_cop(zone, corners, centre))
        load.append(zone.sum(axis=1))
        pts = _points_world(pos, R_sole, np.array([c.FSR_POSITIONS[n] for n in c.FSR_NAMES[side]]))
        fsr_pts.append(pts)
        cop_fsr.append(_cop(fsr[:, 4 * k : 4 * k + 4], pts, centre))
    cop_a, load_a = np.stack(cop, axis=1), np.stack(load, axis=1)
    zmp_contact = _cop(load_a, cop_a, cop_a.mean(axis=1))
    zmp_fsr = _cop(fsr, np.concatenate(fsr_pts, axis=1), cop_a.mean(axis=1))
    R = _rot(torso_quat)
    tilt = np.arccos(np.clip(R[:, 2, 2], -1.0, 1.0))
    z0 = float(state0[1 + 2])  # torso height at release
    fallen = (tilt > cfg.fall_tilt) | (torso_pos[:, 2] < cfg.fall_height * z0)
    fell = bool(fallen.any())
    t_fall = float(t[np.argmax(fallen)]) if fell else -1.0
    q = np.empty((len(walk), c.N_JOINTS))
    q[:, sim.moving] = states[walk][:, 1 + sim.qpos_idx[sim.moving]]
    for name, angle in sim.frozen:
        q[:, c.JOINT_INDEX[name]] = angle
    start = np.asarray(state0[1:4])
    end = torso_pos[-1] if not fell else torso_pos[np.argmax(fallen)]
    duration = float(jt.t[-1] - jt.t[0])
    yaw = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    act = sim.actuated
    n_steps = len(states) - n_settle
    tau = np.empty((n_steps, len(c.MOTOR_NAMES)))
    w = np.zeros_like(tau)
    tau[:, act] = sensors[n_settle:, _N_POSE : _N_POSE + m.nu]
    w[:, act] = qvel_all[n_settle:][:, sim.qvel_idx[sim.ctrl_idx >= 0]]
    tau[:, ~act] = motor_ff[n_settle:, ~act]
    energy = energy_from_steps(tau, w, cfg, sub)
    return SimResult(
        t=t,
        fsr=fsr,
        fsr_raw=fsr_raw,
        fsr_clipped=fsr_raw > cfg.fsr_max,
        cop=cop_a,
        load=load_a,
        zmp_contact=zmp_contact,
        zmp_fsr=zmp_fsr,
        torso_pos=torso_pos,
        torso_quat=torso_quat,
        torso_tilt=tilt,
        sole_pos=np.stack([sole["left"][0], sole["right"][0]], axis=1),
        sole_quat=np.stack([sole["left"][1], sole["right"][1]], axis=1),
        q=q,
        fell=fell,
        t_fall=t_fall,
        distance=float(end[0] - start[0]),
        speed=float(end[0] - start[0]) / max(duration, 1e-9),
        lateral_deviation=float(end[1] - start[1]),
        max_lateral_deviation=float(np.abs(torso_pos[:, 1] - start[1]).max()),
        heading_error=float(yaw[-1]),
        energy=energy,
        feedforward=cfg.feedforward,
    )


def contact_check(sim: SimModel, state: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Exact CoP of each foot from MuJoCo's contact list at one state (for verification):
    returns (cop (2, 2), normal load (2,)) [m, N]."""
    m = sim.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    mujoco.mj_forward(m, d)
    cop, load = np.zeros((2, 2)), np.zeros(2)
    geoms = [sim.id(mujoco.mjtObj.mjOBJ_GEOM, f"{s}_sole_geom") for s in ("l", "r")]
    f = np.zeros(6)
    for i in range(d.ncon):
        con = d.contact[i]
        for k, g in enumerate(geoms):
            if g in (con.geom1, con.geom2):
                mujoco.mj_contactForce(m, d, i, f)
                cop[k] += f[0] * con.pos[:2]
                load[k] += f[0]
    return cop / np.maximum(load, 1e-12)[:, None], load
