"""``naogait demo``: the main job of ``make demo``, the most complete pipeline that exists.

Build the robot model (MJCF + URDF), check it (mass, MDH vs MuJoCo kinematics), simulate it
standing in the initial walking posture, then run the main job, ``naogait compare`` of the
three chapter-7 gaits, writing report/index.html.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np

from naogait.cli.common import to_json
from naogait.cli.compare_cmd import DEFAULT_GAITS, compare, print_table
from naogait.cli.model_cmd import summary
from naogait.files import write_atomic
from naogait.model import fk
from naogait.model.mjcf import build_mjcf
from naogait.model.posture import posture
from naogait.model.urdf import build_urdf
from naogait.report.compare import explanation
from naogait.sim.model import sim_model
from naogait.sim.stand import stand


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("demo", help="run the main job (what `make demo` runs)")
    p.add_argument("--out", default="build", help="model files and summary (created if missing)")
    p.add_argument("--report", default="report", help="comparison report directory")
    p.set_defaults(run=run)


def _fk_check(n: int = 200, seed: int = 0) -> float:
    """Max |MDH - MuJoCo| over n random postures, torso in the right sole frame [m or -]."""
    from naogait.model import constants as c

    sim = sim_model()
    data = mujoco.MjData(sim.model)
    rng = np.random.default_rng(seed)
    q = rng.uniform(c.LOWER, c.UPPER, size=(n, c.N_JOINTS))
    mdh = fk.leg_fk(q, "right").T_sole_torso
    sole = sim.id(mujoco.mjtObj.mjOBJ_SITE, "r_sole")
    err = 0.0
    for k in range(n):
        data.qpos[sim.qpos_idx] = q[k]
        mujoco.mj_kinematics(sim.model, data)
        T_ws, T_wt = np.eye(4), np.eye(4)
        T_ws[:3, :3], T_ws[:3, 3] = data.site_xmat[sole].reshape(3, 3), data.site_xpos[sole]
        T_wt[:3, :3] = data.xmat[sim.torso_body].reshape(3, 3)
        T_wt[:3, 3] = data.xpos[sim.torso_body]
        err = max(err, float(np.abs(np.linalg.solve(T_ws, T_wt) - mdh[k]).max()))
    return err


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "nao.xml", build_mjcf())
    write_atomic(out / "nao.urdf", build_urdf())
    q0 = posture("walk_init")
    standing = stand(q0, 5.0)
    model_info = summary(q0)
    fk_error = _fk_check()
    report = {
        "model": model_info,
        "mdh_vs_mujoco_max_error": fk_error,
        "stand_5s": {
            "height_drift_m": standing.height_drift,
            "max_tilt_rad": standing.max_tilt,
        },
    }
    write_atomic(out / "summary.json", to_json(report))
    print(f"naogait demo -> {out}/")
    print(
        f"  model: {out / 'nao.xml'}, {out / 'nao.urdf'} "
        f"(mass {model_info['total_mass_kg']:.5f} kg)"
    )
    print(f"  MDH vs MuJoCo forward kinematics, 200 random postures: max error {fk_error:.2e}")
    print(
        f"  standing 5 s in walk_init: torso drift {standing.height_drift * 1e3:.3f} mm, "
        f"max tilt {np.degrees(standing.max_tilt):.2f} deg"
    )
    print(f"  summary: {out / 'summary.json'}")
    print("naogait compare (thesis chapter 7): aldebaran, double-support, optimized")
    rows = compare(list(DEFAULT_GAITS), args.report, threads=2)
    print_table(rows)
    print(explanation(rows))
    print(f"  report: {Path(args.report) / 'index.html'}")
    return 0
