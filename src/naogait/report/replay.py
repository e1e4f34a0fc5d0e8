"""What a 3D replay shows of a simulated walk, as data for the browser (:mod:`.replay_html`).

Per frame (default 25 Hz, the viewer interpolating the poses between frames; the
simulation's records picked at the nearest time): the world pose of every body that carries a
visible MJCF geom, posed from the simulated torso pose and joint angles with MuJoCo's own
forward kinematics (``mj_kinematics``), and the same for the planned motion (planned torso
pose and joints: the ghost); the contact ZMP; the support polygon (hull of the soles carrying
more than 5 % of the weight); the 8 FSR positions and readings. Once per walk: the geoms
(type, size, local pose, from the compiled MJCF), the planned footprints with the time each
foot lands, the floor's orientation, and the fall.

Arrays travel packed (:mod:`naogait.report.packing`: lengths to 0.1 mm, quaternion
components to 5e-4, forces to 0.01 N; about 85 KB for a 15-s walk, 1.1 MB as float32).
"""

from __future__ import annotations

from typing import Any, Final

import mujoco
import numpy as np
from scipy.spatial import ConvexHull

from naogait.engine.run import EngineRun
from naogait.model import constants as c
from naogait.model.inertial import total_mass
from naogait.model.sole import Sole
from naogait.model.sole import sole as sole_of
from naogait.pipeline import GaitRun
from naogait.report.packing import FORCE_STEP, LENGTH_STEP, POSE_STEPS, pack_frames
from naogait.sim.config import SimConfig
from naogait.sim.controls import floor_quat, playback_model
from naogait.sim.result import SimResult
from naogait.spatial import matrix_to_quat, quat_to_matrix

DEFAULT_FPS: Final = 25.0
SIDES: Final[tuple[c.Side, c.Side]] = ("left", "right")
#: A sole in contact carries more than this share of the weight.
CONTACT_SHARE: Final = 0.05
_TYPES: Final = {
    int(mujoco.mjtGeom.mjGEOM_BOX): "box",
    int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
    int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule",
    int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
    int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): "ellipsoid",
}
MIN_GEOM_SIZE: Final = 0.002  # [m]: smaller geoms (the sole's contact spheres) are not drawn


def _geoms(m: mujoco.MjModel) -> tuple[list[int], list[dict[str, Any]]]:
    """The drawn bodies and their geoms (local poses, sizes [m])."""
    keep = [
        g
        for g in range(m.ngeom)
        if int(m.geom_type[g]) in _TYPES
        and m.geom_bodyid[g] != 0
        and float(m.geom_size[g, 0]) >= MIN_GEOM_SIZE
    ]
    bodies = sorted({int(m.geom_bodyid[g]) for g in keep})
    out = [
        {
            "b": bodies.index(int(m.geom_bodyid[g])),
            "type": _TYPES[int(m.geom_type[g])],
            "size": [round(float(x), 5) for x in m.geom_size[g]],
            "pos": [round(float(x), 6) for x in m.geom_pos[g]],
            "quat": [round(float(x), 6) for x in m.geom_quat[g]],
            "name": mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "",
        }
        for g in keep
    ]
    return bodies, out


def _poses(sim: Any, bodies: list[int], q: np.ndarray, T_world_torso: np.ndarray) -> np.ndarray:
    """World poses (F, B, 7: x, y, z, qw, qx, qy, qz) of ``bodies`` for postures q (F, 24)
    with the torso at T_world_torso (F, 4, 4)."""
    data = mujoco.MjData(sim.mj)
    qpos = np.tile(sim.mj.qpos0, (len(q), 1))
    qpos[:, :3] = T_world_torso[:, :3, 3]
    qpos[:, 3:7] = matrix_to_quat(T_world_torso[:, :3, :3])
    qpos[:, sim.qpos_idx[sim.moving]] = q[:, sim.moving]
    out = np.empty((len(q), len(bodies), 7))
    for k in range(len(q)):  # one mj_kinematics per frame (MuJoCo's own FK)
        data.qpos[:] = qpos[k]
        mujoco.mj_kinematics(sim.mj, data)
        out[k, :, :3] = data.xpos[bodies]
        out[k, :, 3:] = data.xquat[bodies]
    return out


def _support(
    r: SimResult, idx: np.ndarray, sole: Sole, robot: str
) -> tuple[np.ndarray, np.ndarray]:
    """Support polygons (F, P, 2) [m] (the hull of the loaded soles' contact points, P of
    them at most) and their vertex counts (F,)."""
    corners = []
    m = len(sole.contacts)
    for f, side in enumerate(SIDES):
        R = quat_to_matrix(r.sole_quat[idx, f])
        local = np.c_[sole.contact_points(side), np.zeros(m)]
        corners.append(r.sole_pos[idx, f, None, :] + np.einsum("nij,kj->nki", R, local))
    pts = np.concatenate(corners, axis=1)[:, :, :2]  # (F, 2m, 2)
    down = r.load[idx] > CONTACT_SHARE * total_mass(robot) * c.GRAVITY  # (F, 2)
    poly = np.zeros((len(idx), 2 * m, 2))
    count = np.zeros(len(idx), dtype=int)
    for k in range(len(idx)):  # a hull of at most 2m points per frame
        sel = pts[k, np.repeat(down[k], m)]
        if len(sel) >= 3:
            hull = sel[ConvexHull(sel).vertices]
            poly[k, : len(hull)] = hull
            count[k] = len(hull)
    return poly, count


def _nearest(ts: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Index of the sample of the sorted times ``ts`` nearest to each of ``t``."""
    k = np.clip(np.searchsorted(ts, t), 1, len(ts) - 1)
    return np.where(t - ts[k - 1] <= ts[k] - t, k - 1, k)


def _fall_direction(r: SimResult) -> str:
    """Which way the torso tipped at the fall, relative to its heading."""
    k = int(_nearest(r.t, np.array([r.t_fall]))[0])
    R = quat_to_matrix(r.torso_quat[k][None])[0]
    up = R[:2, 2]  # the torso's z axis, horizontal part: where the head went
    fwd = R[:2, 0] / max(float(np.linalg.norm(R[:2, 0])), 1e-9)
    ahead, left = float(up @ fwd), float(fwd[0] * up[1] - fwd[1] * up[0])
    if abs(ahead) >= abs(left):
        return "forward" if ahead > 0 else "backward"
    return "to the left" if left > 0 else "to the right"


def replay_data(run: GaitRun, fps: float = DEFAULT_FPS, cfg: SimConfig | None = None) -> dict:  # type: ignore[type-arg]
    """The replay of one simulated walk (see the module docstring) as a JSON-ready dict."""
    from naogait.errors import expect

    expect(run, GaitRun, "run")
    cfg = cfg or SimConfig()
    jt = run.joints
    sim = playback_model(jt, cfg)
    t = np.arange(0.0, float(run.sim.t[-1]) + 1e-9, 1.0 / fps)
    bodies, _ = _geoms(sim.mj)
    ghost = None
    if jt.T_world_torso is not None:
        kp = _nearest(jt.t, t)
        ghost = pack_frames(_poses(sim, bodies, jt.q[kp], jt.T_world_torso[kp]), POSE_STEPS)
    Rf = quat_to_matrix(np.asarray(floor_quat(jt))[None])[0]
    prints = [
        _print(p.side, Rf @ np.array([p.x, p.y, 0.0]), p.yaw, p.t) for p in run.traj.footprints
    ]
    out = _walk_data(run.sim, sim, fps, cfg, floor_quat(jt), prints)
    return {"name": run.name, "description": run.description, "ghost": ghost, **out}


def _print(side: str, pos: np.ndarray, yaw: float, t: float) -> dict[str, object]:
    return {
        "side": side,
        "pos": [round(float(v), 5) for v in pos],
        "yaw": round(float(yaw), 5),
        "t": round(float(t), 3),
    }


def _walk_data(
    r: SimResult,
    sim: Any,
    fps: float,
    cfg: SimConfig,
    fq: Any,
    prints: list[dict[str, object]],
) -> dict[str, object]:
    """The replay's frames at ``fps`` of the simulated walk ``r`` on the model ``sim``."""
    t = np.arange(0.0, float(r.t[-1]) + 1e-9, 1.0 / fps)
    bodies, geoms = _geoms(sim.mj)
    idx = _nearest(r.t, t)
    T = np.tile(np.eye(4), (len(t), 1, 1))
    T[:, :3, :3] = quat_to_matrix(r.torso_quat[idx])
    T[:, :3, 3] = r.torso_pos[idx]
    sim_poses = _poses(sim, bodies, r.q[idx], T)
    Rf = quat_to_matrix(np.asarray(fq)[None])[0]
    zmp = np.c_[r.zmp_contact[idx], np.zeros(len(t))] @ Rf.T
    sole = sole_of(cfg.sole)
    poly, count = _support(r, idx, sole, cfg.robot)
    fsr_pos = []
    for f, side in enumerate(SIDES):
        R = quat_to_matrix(r.sole_quat[idx, f])
        local = np.c_[c.fsr_positions(side), np.zeros(4)]
        fsr_pos.append(r.sole_pos[idx, f, None, :] + np.einsum("nij,kj->nki", R, local))
    fell_text = f"fell at t = {r.t_fall:.2f} s, {_fall_direction(r)}" if r.fell else ""
    return {
        "fps": fps,
        "frames": len(t),
        "duration": float(t[-1]),
        "bodies": len(bodies),
        "geoms": geoms,
        "sim": pack_frames(sim_poses, POSE_STEPS),
        "zmp": pack_frames(zmp, LENGTH_STEP),
        "support": pack_frames(poly, LENGTH_STEP),
        "support_count": [int(x) for x in count],
        "fsr_pos": pack_frames(np.concatenate(fsr_pos, axis=1), LENGTH_STEP),
        "fsr": pack_frames(r.fsr[idx], FORCE_STEP),
        "fsr_max": float(c.FSR_MAX_FORCE),
        "footprints": prints,
        "sole_outline": {s: sole.polygon(s).ravel().tolist() for s in SIDES},
        "sole": sole.name,
        "support_max": 2 * len(sole.contacts),
        "floor_quat": [float(x) for x in fq],
        "fell": bool(r.fell),
        "t_fall": float(r.t_fall) if r.fell else None,
        "fell_text": fell_text,
    }


def engine_replay_data(
    r: EngineRun, name: str, cfg: SimConfig | None = None, fps: float = DEFAULT_FPS
) -> dict:  # type: ignore[type-arg]
    """The replay of a recorded engine walk (world 0): the robot, its contact ZMP, support
    and FSRs as for a gait; the footprints it took (solid once landed), and the ones its
    commands first asked for (``planned_footprints``: the command's nominal steps from the same
    start, one every ``step_time``: where the feet would have gone on a robot that followed
    its plan)."""
    cfg = cfg or SimConfig()
    res = r.result(cfg)
    x0, y0 = float(r.state0[1]), float(r.state0[2])
    e = r.motion.engines[0]
    taken = [
        _print(side, np.array([x0 + x, y0 + y, 0.0]), yaw, te)
        for (side, x, y, yaw), te in zip(e.steps, e.exchanges, strict=True)
    ]
    planned = [
        _print(side, np.array([x0 + x, y0 + y, 0.0]), yaw, te)
        for (side, x, y, yaw), te in planned_steps(r, float(res.t[-1]))
    ]
    out = _walk_data(res, r.sim, fps, cfg, (1.0, 0.0, 0.0, 0.0), taken)
    return {
        "name": name,
        "description": "the online walk engine (docs/engine.md): footprints taken, and "
        "(grey) the ones its commands first asked for",
        "ghost": None,
        "planned_footprints": planned,
        **out,
    }


Step = tuple[tuple[str, float, float, float], float]


def planned_steps(r: EngineRun, duration: float) -> list[Step]:
    """The footsteps the run's commands ask for (:func:`naogait.engine.steps.nominal_step`
    from the start's soles, one every ``step_time`` from the end of the weight shift, the
    command clipped as the engine clips it; none for a walk to a goal pose), over
    ``duration`` [s]."""
    from naogait.engine.robot import Commands
    from naogait.engine.steps import nominal_step

    m = r.motion
    if m.goal is not None:
        return []
    e = m._robot().engine
    p, sched = e.p, Commands(m.commands)
    feet: dict[str, list[float]] = {side: list(e.feet[side]) for side in SIDES}
    out: list[Step] = []
    swing, t_next, closing = "", 0.0, False
    for k in range(round(duration / 0.01) + 1):
        t = k * 0.01
        sched.apply([e], t)
        moving = any(abs(v) > 1e-6 for v in e.cmd)
        if not swing:
            if moving:
                swing = "left" if e.cmd[1] > 0 or (e.cmd[1] == 0 and e.cmd[2] >= 0) else "right"
                t_next = t + p["start_time"] + p["step_time"]
            continue
        if t < t_next - 1e-9 or closing:
            continue
        stance = "right" if swing == "left" else "left"
        feet[swing] = nominal_step(swing, feet[stance], e.cmd, p["step_time"], p["width"], e.lim)
        x, y, yaw = feet[swing]
        out.append(((swing, x, y, yaw), t))
        closing = not moving  # a zero command: one step closes the feet
        swing, t_next = stance, t_next + p["step_time"]
    return out


__all__ = ["DEFAULT_FPS", "engine_replay_data", "replay_data"]
