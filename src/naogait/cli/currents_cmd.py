"""``naogait currents LOG.csv``: joint-current figures (Figs. 7.12-7.15) of a real-robot log,
optionally beside the simulated estimate of the gait that was played."""

from __future__ import annotations

import argparse

from naogait.cli.common import (
    add_force,
    add_json,
    add_sim_args,
    load_recording,
    output_file,
    sim_config,
    to_json,
)
from naogait.cli.outputs import PLOT_SUFFIXES


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("log", help="CSV: time [s] and per joint its ElectricCurrent [A]")
    p.add_argument(
        "--gait",
        help="the gait played (preset or .toml): per-step charges and the simulated estimate",
    )
    p.add_argument("--plot", metavar="PNG", help="write the figure")
    add_json(p, "the currents")
    add_force(p)
    add_sim_args(p)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from naogait.errors import RecordingError
    from naogait.model import constants as c
    from naogait.sim.energy import charge_between

    if args.plot:
        output_file(args.plot, args.force, "--plot", PLOT_SUFFIXES, [args.log])
    rec = load_recording(args.log)
    rec.require("currents")
    if len(rec.t) < 2:
        raise RecordingError(rec.path, "has one sample; a current log needs at least two")
    joints = [j for j in c.JOINT_NAMES if j in rec.current]
    cur = np.stack([rec.current[j] for j in joints], axis=1)
    total = charge_between(rec.t, cur, np.array([-np.inf]), np.array([np.inf]))[0]
    charge = dict(zip(joints, total.tolist(), strict=True))
    info: dict[str, object] = {
        "joints": joints,
        "charge_a_s": charge,
        "total_charge_a_s": float(total.sum()),
    }
    steps: list[dict[str, float]] = []
    simulated: dict[str, float] | None = None
    if args.gait:
        from naogait.pipeline import prepare
        from naogait.sim.playback import simulate

        g = prepare(args.gait)
        s = g.trajectory.schedule
        per = charge_between(rec.t, cur, s.t_start, s.t_end)
        for k in range(len(s.t_start)):
            steps.append(
                {
                    side: float(
                        sum(per[k, i] for i, j in enumerate(joints) if j in c.LEG_JOINTS[side])
                    )
                    for side in ("left", "right")
                }
            )
        r = simulate(g.joints, sim_config(args))
        simulated = dict(zip(r.energy.motors, r.energy.charge.tolist(), strict=True))
        info |= {
            "charge_per_step_a_s": steps,
            "simulated_estimate_charge_a_s": simulated,
            "simulated_estimate": "estimated motor current from simulated torques",
        }
    if args.plot:
        from naogait.report.energy_figures import currents_figure
        from naogait.report.figures import save

        save(currents_figure(rec.t, rec.current, steps, simulated), args.plot)
    if args.json:
        print(to_json(info))
    else:
        print(f"{len(joints)} joints, total charge {info['total_charge_a_s']:.2f} A s")
    return 0
