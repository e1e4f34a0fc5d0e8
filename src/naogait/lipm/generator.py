"""The LIPM preview-control walk: the thesis's footsteps and swing feet, the pelvis from the
centre of mass that ZMP preview control plans on the linear inverted pendulum.

1. The cycloidal walk of the plan (:func:`naogait.gait.trajectory.generate`) gives the feet,
   the pelvis's heading, height and oscillation angles, and — through the coupled IK and the
   Newton–Euler model — the whole-body CoM relative to the pelvis, d(t) = c(t) - o_P(t) in
   floor coordinates (what the legs' and arms' configuration puts between them).
2. The ZMP reference of the footsteps (:mod:`naogait.lipm.reference`) is tracked by the
   cart-table preview controller (:mod:`naogait.lipm.preview`) per horizontal floor axis, at
   the CoM height z_c = the mean height of step 1's CoM above the floor, from rest at the
   initial CoM: the planned CoM c*(t).
3. Pelvis o_P = c* - d, with derivatives (d's by central differences on the sample grid).
4. Multibody correction (Kajita et al. 2003's second stage), ``corrections`` times: the
   Newton–Euler ZMP p of the motion is computed, its error p_ref - p is tracked by the same
   preview controller from rest at zero, and the resulting CoM shift is added to the pelvis.

Everything but the feet and the pelvis's horizontal motion in the floor plane is the
cycloidal walk's, so the two generators take the same plans (straight, omnidirectional, on
slopes) and differ only where they should: how the body's weight moves over the feet.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from naogait.dynamics.gait_dynamics import gait_dynamics
from naogait.gait.lipm_params import LipmParams
from naogait.gait.plan import FootstepPlan
from naogait.gait.trajectory import DEFAULT_RATE, GaitTrajectory, generate
from naogait.kinematics.joints import JointTrajectory, gait_joints
from naogait.lipm.preview import preview_gains, track
from naogait.lipm.reference import zmp_reference


@dataclass(frozen=True)
class LipmWalk:
    """A LIPM walk: the ``trajectory`` and its ``joints``, the ZMP reference ``p_ref`` (N, 2)
    [m, floor coordinates], the planned CoM ``com`` (N, 2) [m], the CoM height ``z_c`` [m],
    and the RMS distance [m] of the Newton–Euler model's ZMP to the reference after each
    pass (``rms[0]``: the plain LIPM plan, ``rms[k]``: after k corrections)."""

    trajectory: GaitTrajectory
    joints: JointTrajectory
    p_ref: np.ndarray
    com: np.ndarray
    z_c: float
    rms: tuple[float, ...]


def _with_pelvis_xy(
    base: GaitTrajectory, xy: tuple[np.ndarray, np.ndarray, np.ndarray]
) -> GaitTrajectory:
    """``base`` with the pelvis's floor-plane coordinates (and their first and second
    derivatives) replaced by ``xy`` ((N, 2) each)."""
    floor = base.floor
    Rf = floor.R_world_floor
    pel = base.pelvis
    new = []
    for world, plane in zip((pel.pos, pel.vel, pel.acc), xy, strict=True):
        f = world @ Rf  # floor coordinates
        f = np.c_[plane, f[:, 2]]
        new.append(f @ Rf.T)
    pelvis = dataclasses.replace(pel, pos=new[0], vel=new[1], acc=new[2])
    return dataclasses.replace(base, pelvis=pelvis)


def _derivatives(y: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    yd = np.gradient(y, dt, axis=0)
    return yd, np.gradient(yd, dt, axis=0)


def _model_zmp(traj: GaitTrajectory) -> tuple[JointTrajectory, np.ndarray, np.ndarray]:
    """Joints, Newton–Euler ZMP (N, 2) in floor coordinates and CoM (N, 3) in floor
    coordinates of a walk."""
    jt = gait_joints(traj)
    dyn = gait_dynamics(traj, jt)
    return jt, dyn.zmp, traj.floor.to_floor(dyn.com)


def lipm_walk(
    plan: FootstepPlan, settings: LipmParams | None = None, rate: float = DEFAULT_RATE
) -> LipmWalk:
    """The LIPM preview-control walk of ``plan`` sampled at ``rate`` [Hz] (see the module
    docstring)."""
    cfg = settings or LipmParams()
    base = generate(plan, rate)
    dt = float(base.t[1] - base.t[0])
    _, _, com0 = _model_zmp(base)
    pel0 = base.floor.to_floor(base.pelvis.pos)
    d = com0[:, :2] - pel0[:, :2]
    dd, ddd = _derivatives(d, dt)
    s = base.schedule
    first = (base.t >= s.t_start[0]) & (base.t < s.t_end[0])
    z_c = float(np.mean(com0[first, 2]))
    gains = preview_gains(dt, z_c, cfg.preview_s, cfg.q_zmp, cfg.r_jerk)
    p_ref = zmp_reference(base, cfg.transfer_s, cfg.inset)
    axes = [track(gains, p_ref[:, i], com0[0, i]) for i in range(2)]
    c = np.stack([a.c for a in axes], axis=1)
    cd = np.stack([a.cd for a in axes], axis=1)
    cdd = np.stack([a.cdd for a in axes], axis=1)
    xy = (c - d, cd - dd, cdd - ddd)
    traj = _with_pelvis_xy(base, xy)
    jt, p, _ = _model_zmp(traj)
    rms = [float(np.sqrt(np.mean(np.sum((p - p_ref) ** 2, axis=1))))]
    for _ in range(cfg.corrections):
        shift = [track(gains, p_ref[:, i] - p[:, i], 0.0) for i in range(2)]
        xy = (
            xy[0] + np.stack([a.c for a in shift], axis=1),
            xy[1] + np.stack([a.cd for a in shift], axis=1),
            xy[2] + np.stack([a.cdd for a in shift], axis=1),
        )
        traj = _with_pelvis_xy(base, xy)
        jt, p, _ = _model_zmp(traj)
        rms.append(float(np.sqrt(np.mean(np.sum((p - p_ref) ** 2, axis=1)))))
    return LipmWalk(traj, jt, p_ref, c, z_c, tuple(rms))


__all__ = ["LipmWalk", "lipm_walk"]
