"""``naogait export GAIT --naoqi DIR`` and ``naogait analyze RECORDING.csv``."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from naogait.cli.common import UsageError, to_json
from naogait.cli.joints_cmd import joints_csv, joints_for
from naogait.errors import NaogaitError
from naogait.export import safety
from naogait.export.analyze import analyze, read_recording
from naogait.export.naoqi import export
from naogait.gait.presets import PRESETS
from naogait.gait.trajectory import DEFAULT_RATE


class UnsafeTrajectoryError(NaogaitError):
    """The trajectory breaks a safety rule (the message names the first violation)."""


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser("export", help="export a gait for NAOqi (json, script, csv) with checks")
    p.add_argument("gait", help=f"preset ({', '.join(PRESETS)}) or .toml gait file")
    p.add_argument("--naoqi", metavar="DIR", required=True, help="output directory")
    p.add_argument(
        "--sdk",
        choices=("naoqi", "qi"),
        default="naoqi",
        help="naoqi: NAOqi 2.1/2.8, Python 2.7; qi: NAOqi 2.9, Python 3",
    )
    p.add_argument("--ip", default="nao.local", help="robot address written in the script")
    p.add_argument("--port", type=int, default=9559, help="NAOqi port")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE, help="trajectory rate [Hz]")
    p.add_argument("--record-rate", type=float, default=50.0, help="ALMemory sampling [Hz]")
    p.add_argument(
        "--transition",
        type=float,
        default=4.0,
        help="time to move from StandInit to the first posture [s]",
    )
    p.add_argument("--arm-swing", type=float, default=0.0, metavar="DEG")
    p.add_argument("--csv", action="store_true", help="also write joints.csv")
    p.add_argument("--no-sim-check", action="store_true", help="skip the simulation (fall) check")
    p.add_argument("--force", action="store_true", help="export despite violations (listed)")
    p.set_defaults(run=run_export)
    a = sub.add_parser("analyze", help="analyse a real-robot recording (FSR ZMP, indices)")
    a.add_argument("recording", help="CSV recorded by the exported script")
    a.add_argument(
        "--gait",
        help="the gait that was played: its steps are used and its simulated walk is overlaid",
    )
    a.add_argument("--plot", metavar="PNG", help="write the figure")
    a.add_argument("--json", action="store_true", help="print JSON")
    a.set_defaults(run=run_analyze)


def run_export(args: argparse.Namespace) -> int:
    if not args.transition > 0:
        raise UsageError("--transition must be a positive number of seconds")
    _, jt, name = joints_for(args.gait, args.rate, args.arm_swing)
    fell_at = None
    if not args.no_sim_check:
        from naogait.sim.config import SimConfig
        from naogait.sim.playback import simulate

        # the robot receives joint angles only: check with pure PD servos, no feedforward
        r = simulate(jt, SimConfig(feedforward=False))
        fell_at = r.t_fall if r.fell else None
    problems = safety.check(jt, args.transition, fell_at=fell_at)
    for v in problems:
        print(f"naogait: {v}")
    if problems and not args.force:
        raise UnsafeTrajectoryError(
            f"refused to export {name}: {problems[0]} "
            f"({len(problems)} violation(s); --force to export anyway)"
        )
    written = export(
        jt,
        Path(args.naoqi),
        args.sdk,
        args.ip,
        args.port,
        args.record_rate,
        args.transition,
        joints_csv(jt) if args.csv else None,
    )
    for f in written:
        if f.suffix == ".py":
            compile(f.read_text(), str(f), "exec")  # a syntax error here is a naogait bug
        print(f"wrote {f}")
    return 0


def run_analyze(args: argparse.Namespace) -> int:
    schedule = None
    if args.gait:
        from naogait.gait.presets import load_gait
        from naogait.gait.schedule import build_schedule

        schedule = build_schedule(load_gait(args.gait)[0])
    res = analyze(*read_recording(args.recording), schedule=schedule)
    info = {
        "samples": len(res.t),
        "steps": len(res.swings),
        "delta_w_mm": {k: v * 1e3 for k, v in res.stability.delta_w.items()},
        "delta_k_mm": [s.delta_k * 1e3 for s in res.stability.steps],
        "charge_total_a_s": float(res.charge.sum()),
        "charge_per_step_a_s": res.charge_per_step.sum(axis=1),
    }
    if args.plot:
        from naogait.report.figures import new_figure, save

        fig = new_figure(12.0, 8.0)
        ax = fig.add_subplot(2, 1, 1)
        ax.plot(res.zmp[:, 0] * 1e3, res.zmp[:, 1] * 1e3, label="recorded ZMP (FSR)")
        if args.gait:
            from naogait.sim.playback import simulate

            _, jt, _ = joints_for(args.gait, DEFAULT_RATE, 0.0)
            sim = simulate(jt)
            ax.plot(sim.zmp_fsr[:, 0] * 1e3, sim.zmp_fsr[:, 1] * 1e3, label="simulated (FSR)")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        ax.legend()
        ax.set_aspect("equal", adjustable="datalim")
        ax = fig.add_subplot(2, 1, 2)
        ax.bar(np.arange(len(info["delta_k_mm"])), info["delta_k_mm"])
        ax.set_xlabel("step")
        ax.set_ylabel("delta_k* [mm]")
        save(fig, args.plot)
    if args.json:
        print(to_json(info))
    else:
        dw = res.stability.delta_w
        print(
            f"{len(res.swings)} steps, delta_w* right {dw['right'] * 1e3:.1f} mm, left "
            f"{dw['left'] * 1e3:.1f} mm, total charge {res.charge.sum():.1f} A s"
        )
    return 0
