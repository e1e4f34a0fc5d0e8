"""``naogait simulate GAIT``: MuJoCo playback with FSRs, ZMP, falls, path and energy."""

from __future__ import annotations

import argparse
import io
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from naogait.cli.common import add_servo_args, sim_config, to_json
from naogait.cli.joints_cmd import joints_for
from naogait.dynamics.gait_dynamics import GaitDynamics, gait_dynamics
from naogait.files import write_atomic, write_atomic_bytes
from naogait.gait.presets import PRESETS
from naogait.gait.trajectory import DEFAULT_RATE
from naogait.kinematics.joints import JointTrajectory
from naogait.sim.config import SimConfig
from naogait.sim.playback import simulate
from naogait.sim.result import SimResult
from naogait.stability.evaluate import zmp_rms_from_model


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("simulate", help="simulate a gait in MuJoCo (FSR, ZMP, falls, energy)")
    p.add_argument("gait", help=f"preset ({', '.join(PRESETS)}) or .toml gait file")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="trajectory rate [Hz]")
    p.add_argument("--out", metavar="DIR", help="write summary.json, series.npz, sim.png here")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--view", action="store_true", help="open MuJoCo's viewer (needs a display)")
    p.add_argument("--video", metavar="MP4", help="render offscreen (needs an OpenGL backend)")
    add_servo_args(p)
    p.set_defaults(run=run)


def summary(r: SimResult, d: GaitDynamics | None = None) -> dict[str, object]:
    """The JSON summary of a simulated walk (SI units); with the model dynamics of the played
    gait, also the RMS distance of the simulated contact ZMP from the model ZMP."""
    walk = r.t <= r.t_fall if r.fell else np.ones(len(r.t), bool)  # never empty
    extra: dict[str, object] = {}
    if d is not None:
        extra["zmp_contact_vs_model_rms_m"] = zmp_rms_from_model(r, d)
    return {
        "fell": r.fell,
        "fall_time_s": r.t_fall if r.fell else None,
        "distance_m": r.distance,
        "speed_m_s": r.speed,
        "lateral_deviation_m": r.lateral_deviation,
        "max_lateral_deviation_m": r.max_lateral_deviation,
        "heading_error_rad": r.heading_error,
        "energy_j": r.energy.total_energy,
        "charge_a_s": r.energy.total_charge,
        "energy_per_motor_j": dict(zip(r.energy.motors, r.energy.energy.tolist(), strict=True)),
        "fsr_clipped_fraction": float(r.fsr_clipped.mean()),
        "zmp_contact_mean_m": r.zmp_contact[walk].mean(axis=0),
        "zmp_fsr_vs_contact_rms_m": float(
            np.sqrt(np.mean(np.sum((r.zmp_fsr[walk] - r.zmp_contact[walk]) ** 2, axis=1)))
        ),
        **extra,
        "samples": len(r.t),
    }


def _series(r: SimResult) -> bytes:
    buf = io.BytesIO()
    np.savez_compressed(
        buf,
        t=r.t,
        fsr=r.fsr,
        fsr_raw=r.fsr_raw,
        fsr_clipped=r.fsr_clipped,
        cop=r.cop,
        load=r.load,
        zmp_contact=r.zmp_contact,
        zmp_fsr=r.zmp_fsr,
        torso_pos=r.torso_pos,
        torso_quat=r.torso_quat,
        q=r.q,
        current=r.energy.current,
    )
    return buf.getvalue()


def _replay(jt: JointTrajectory, cfg: SimConfig) -> Iterator[tuple[Any, Any]]:
    """Step the walk as :func:`naogait.sim.playback.simulate` does, yielding (model, data)
    every 10 ms."""
    import mujoco

    from naogait.sim.playback import _controls, initial_state, playback_model

    sim = playback_model(jt, cfg)
    data = mujoco.MjData(sim.model)
    mujoco.mj_setState(sim.model, data, initial_state(jt, sim), mujoco.mjtState.mjSTATE_FULLPHYSICS)
    frame = round(0.01 / cfg.timestep)
    controls, _ = _controls(jt, sim, cfg, round(cfg.settle / cfg.timestep))
    for k, u in enumerate(controls):
        data.ctrl[:] = u
        mujoco.mj_step(sim.model, data)
        if k % frame == 0:
            yield sim.model, data


def view(jt: JointTrajectory, cfg: SimConfig) -> str:
    """Replay the walk in MuJoCo's interactive viewer (needs a display)."""
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        return "naogait: --view needs a display; none is available here, nothing shown"
    import time

    import mujoco.viewer

    viewer = None
    for model, data in _replay(jt, cfg):
        if viewer is None:
            viewer = mujoco.viewer.launch_passive(model, data)
        if not viewer.is_running():
            break
        viewer.sync()
        time.sleep(0.01)
    return "naogait: viewer closed"


def video(jt: JointTrajectory, cfg: SimConfig, path: str) -> str:
    """Render the walk offscreen to an MP4 (needs an OpenGL backend and imageio-ffmpeg)."""
    try:
        import imageio.v2 as imageio
        import mujoco

        frames = []
        renderer = None
        for model, data in _replay(jt, cfg):
            if renderer is None:
                renderer = mujoco.Renderer(model, 480, 640)
            renderer.update_scene(data)
            frames.append(renderer.render().copy())
    except Exception as exc:  # no GL context or no encoder: a one-line message, no file
        return (
            f"naogait: --video needs an offscreen OpenGL backend (MUJOCO_GL=egl/osmesa) "
            f"and imageio-ffmpeg; not available here ({type(exc).__name__}), no video"
        )
    imageio.mimwrite(path, frames, fps=100)
    return f"wrote {path}"


def run(args: argparse.Namespace) -> int:
    traj, jt, name = joints_for(args.gait, args.rate, 0.0)
    cfg = sim_config(args)
    r = simulate(jt, cfg)
    d = gait_dynamics(traj, jt)
    info = {"gait": name, "feedforward": cfg.feedforward} | summary(r, d)
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        write_atomic(out / "summary.json", to_json(info))
        write_atomic_bytes(out / "series.npz", _series(r))
        from naogait.report.figures import save
        from naogait.report.sim_figures import sim_figure

        save(sim_figure(r, traj.footprints, f"{name}: MuJoCo simulation"), out / "sim.png")
    if args.view:
        print(view(jt, cfg))
    if args.video:
        print(video(jt, cfg, args.video))
    if args.json:
        print(to_json(info))
    else:
        state = f"FELL at {r.t_fall:.2f} s" if r.fell else "walked without falling"
        print(
            f"{name}: {state}; distance {r.distance:.3f} m, speed {r.speed:.3f} m/s, "
            f"lateral deviation {r.lateral_deviation * 1e3:.1f} mm, heading "
            f"{np.degrees(r.heading_error):.1f} deg, energy {r.energy.total_energy:.1f} J, "
            f"contact ZMP vs model {zmp_rms_from_model(r, d) * 1e3:.1f} mm RMS"
        )
    return 0
