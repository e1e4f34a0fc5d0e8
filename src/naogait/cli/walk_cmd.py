"""``naogait walk``: plan a walk to a pose or from a velocity, simulate it, report the pose
reached (docs/gait.md, "naogait walk")."""

from __future__ import annotations

import argparse
import dataclasses
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from naogait.cli.common import (
    UsageError,
    add_force,
    add_json,
    add_replay_arg,
    add_sim_args,
    add_threads,
    check_replay_path,
    finite_float,
    output_dir,
    parse_slope,
    parse_triple,
    sim_config,
    to_json,
    warn_findings,
    write_dir,
    write_replay,
)
from naogait.files import write_atomic

if TYPE_CHECKING:
    from naogait.engine.response import CommandResponse


def add_arguments(p: argparse.ArgumentParser) -> None:
    goal = p.add_mutually_exclusive_group(required=True)
    goal.add_argument(
        "--to",
        metavar="X,Y,YAW_DEG",
        help="target torso pose relative to the start [m, m, deg], like NAOqi's moveTo",
    )
    goal.add_argument(
        "--velocity",
        metavar="VX,VY,OMEGA",
        help="body velocity [m/s, m/s, deg/s] (with --duration)",
    )
    goal.add_argument(
        "--commands",
        metavar="TOML",
        help="--engine: a timed list of velocity commands ([[command]] t, vx, vy, turn_deg)",
    )
    goal.add_argument(
        "--suite",
        action="store_true",
        help="the measured walks of docs/gait.md (forward, backward, sideways, turns, arc, "
        "diagonal, slopes), simulated in parallel",
    )
    p.add_argument(
        "--duration", type=finite_float, metavar="S", help="walk time with --velocity [s]"
    )
    p.add_argument(
        "--gait",
        default="double-support",
        help="gait whose body and timing the steps use (preset or .toml; default double-support)",
    )
    p.add_argument(
        "--slope",
        metavar="DEG[,DIR_DEG]",
        help="floor slope [deg] and the direction of steepest ascent [deg] (0: uphill ahead)",
    )
    p.add_argument(
        "--engine",
        action="store_true",
        help="walk with the online walk engine (velocity commands in, footsteps chosen every "
        "step from the measured state; docs/engine.md) instead of a planned walk",
    )
    p.add_argument(
        "--engine-config", metavar="TOML", help="--engine: the engine's parameters (docs/engine.md)"
    )
    p.add_argument("--out", metavar="DIR", help="write plan.toml, walk.json and walk.png here")
    add_json(p, "the summary")
    add_replay_arg(p)
    add_threads(p)
    add_force(p)
    add_sim_args(p)


def run(args: argparse.Namespace) -> int:
    from naogait.gait.io import dump_gait
    from naogait.walking import walk, walk_summary

    if args.engine or args.commands or args.engine_config:
        return _run_engine(args)
    if args.suite:
        return _run_suite(args)
    to = velocity = None
    if args.to:
        x, y, yaw = parse_triple(args.to, "--to")
        to = (x, y, math.radians(yaw))
    else:
        if args.duration is None:
            raise UsageError("walk: --velocity needs --duration S")
        vx, vy, om = parse_triple(args.velocity, "--velocity")
        velocity = (vx, vy, math.radians(om))
    if args.to and args.duration is not None:
        raise UsageError("walk: --duration goes with --velocity (a --to walk takes its own time)")
    floor = parse_slope(args.slope) if args.slope else None
    cfg = sim_config(args)
    out = output_dir(args.out, args.force, "--out") if args.out else None
    replay = check_replay_path(args.replay, args.force) if args.replay else None
    w = walk(args.gait, to, velocity, args.duration, floor, cfg)
    from naogait.sim.summary import run_label

    info = walk_summary(w) | run_label(cfg)
    text = to_json(info)
    if out is not None:
        from naogait.report.figures import save
        from naogait.report.walk_figures import walk_figure

        plan = w.plan
        toml = dump_gait(
            plan.body, f"{w.run.name}", "footstep plan made by naogait walk", plan=plan
        )
        fig = walk_figure(w)
        write_dir(out)
        write_atomic(out / "plan.toml", toml)
        write_atomic(out / "walk.json", text)
        save(fig, out / "walk.png")
    if args.json:
        print(text)
    else:
        warn_findings(w.run.joints)
        t, s = info["target"], info["sim_final"]
        state = f"FELL at {w.run.sim.t_fall:.2f} s" if w.run.sim.fell else "no fall"
        print(
            f"{info['steps']} steps in {info['duration_s']} s; target ({t['x_m']}, {t['y_m']} m, "  # type: ignore[index]
            f"{math.degrees(t['yaw_rad']):.1f} deg), reached ({s['x_m']}, {s['y_m']} m, "  # type: ignore[index]
            f"{math.degrees(s['yaw_rad']):.1f} deg): {info['error_m'] * 100:.1f} cm and "  # type: ignore[index, operator]
            f"{math.degrees(info['error_rad']):.1f} deg off; {state}"  # type: ignore[arg-type]
        )
    if replay is not None:
        print(f"wrote {write_replay(replay, [w.run], cfg)}")
    return 0


def _slug(name: str) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in name).strip("_").replace("__", "_")


def _run_suite(args: argparse.Namespace) -> int:
    from naogait.walking import SUITE, walk_summary, walks

    for flag in ("duration", "slope"):
        if getattr(args, flag) is not None:
            raise UsageError(f"walk: --{flag} does not go with --suite (each walk has its own)")
    cfg = sim_config(args)
    out = output_dir(args.out, args.force, "--out") if args.out else None
    replay = check_replay_path(args.replay, args.force) if args.replay else None
    results = walks(list(SUITE.values()), args.gait, cfg, threads=args.threads)
    if replay is not None:
        named = [
            dataclasses.replace(
                w.run,
                prepared=dataclasses.replace(
                    w.run.prepared, spec=dataclasses.replace(w.run.prepared.spec, name=n)
                ),
            )
            for n, w in zip(SUITE, results, strict=True)
        ]
        write_replay(replay, named, cfg)
    from naogait.sim.summary import run_label

    label = run_label(cfg)
    info = {name: walk_summary(w) | label for name, w in zip(SUITE, results, strict=True)}
    text = to_json(info)
    if out is not None:
        from naogait.report.figures import save
        from naogait.report.walk_figures import walk_figure

        figures = {f"{_slug(n)}.png": walk_figure(w) for n, w in zip(SUITE, results, strict=True)}
        write_dir(out)
        write_atomic(out / "suite.json", text)
        for file, fig in figures.items():
            save(fig, out / file)
    if args.json:
        print(text)
        return 0
    print(
        f"{'walk':32s} {'fell':>5s} {'error':>8s} {'heading':>8s} {'steps':>5s} "
        f"{'time':>6s} {'speed':>8s} {'dw* R/L':>12s}"
    )
    for name, s in info.items():
        dw = s["delta_w_mm"]
        print(
            f"{name:32s} {'yes' if s['fell'] else 'no':>5s} {s['error_m'] * 100:6.1f}cm "  # type: ignore[operator]
            f"{math.degrees(s['error_rad']):6.1f}° {s['steps']:5d} {s['duration_s']:5.1f}s "  # type: ignore[arg-type]
            f"{s['speed_m_s']:6.3f}m/s {dw['right']:5.1f}/{dw['left']:5.1f}mm"  # type: ignore[index]
        )
    if replay is not None:
        print(f"wrote {replay}")
    return 0


def _run_engine(args: argparse.Namespace) -> int:
    """``walk --engine --velocity VX,VY,W --duration S`` or ``--commands FILE``."""
    import sys

    from naogait.cli.engine_args import engine_commands
    from naogait.engine.params import EngineParams, load_engine_params
    from naogait.engine.run import run_engine

    if not args.engine:
        raise UsageError("walk: --commands and --engine-config go with --engine")
    if args.suite:
        raise UsageError("walk: --engine takes --velocity, --to or --commands (not --suite)")
    if args.controller or args.closed_loop:
        raise UsageError("walk: --engine closes its own loop (no --closed-loop)")
    params = load_engine_params(args.engine_config) if args.engine_config else EngineParams()
    commands, duration, goal = engine_commands(args, "walk", params)
    cfg = sim_config(args)
    out = output_dir(args.out, args.force, "--out") if args.out else None
    replay = check_replay_path(args.replay, args.force) if args.replay else None
    r = run_engine(commands, duration, params, cfg, goal=goal, record=replay is not None)
    w = r.walk(0, cfg)
    if replay is not None:
        from naogait.report.replay import engine_replay_data
        from naogait.report.replay_html import replay_page

        page = replay_page([engine_replay_data(r, "engine walk", cfg)], "naogait engine replay")
        print(f"wrote {write_atomic(replay, page)}", file=sys.stderr if args.json else sys.stdout)
    from naogait.sim.summary import run_label

    info = w.summary() | run_label(cfg, "engine")
    if goal is not None:
        info["goal"] = {"x_m": goal[0], "y_m": goal[1], "yaw_rad": goal[2]}
    text = to_json(info)
    if out is not None:
        write_dir(out)
        write_atomic(out / "walk.json", text)
    for msg in w.warnings:
        print(f"naogait: warning: {msg}", file=sys.stderr)
    if args.json:
        print(text)
        return 0
    x, y, th = w.final_pose
    vx, vy, om = w.velocity
    fall = f"fell at {w.t_fall:.2f} s" if w.fell else "no fall"
    if goal is not None:
        off = math.hypot(x - goal[0], y - goal[1])
        turn = math.degrees(math.remainder(th - goal[2], 2 * math.pi))
        fall += f"; {off * 100:.1f} cm and {turn:+.1f} deg from the pose asked for"
        fall += "" if "stop" in w.modes else " (still walking: give a longer --duration)"
    print(
        f"engine walk, {len(w.footsteps)} steps in {duration:.1f} s: ended at ({x:.3f}, {y:.3f} m, "
        f"{math.degrees(th):.1f} deg), last 2 s at ({vx:.3f}, {vy:.3f} m/s, "
        f"{math.degrees(om):.1f} deg/s); {fall}"
    )
    for line in _response_lines(w.response):
        print(line)
    return 0


def _response_lines(response: Sequence[CommandResponse]) -> list[str]:
    """Per command, the steps it took to be walked (naogait.engine.response)."""
    out = []
    for r in response:
        vx, vy, om = r.commanded
        ask = f"  {r.t:5.2f} s: ({vx:.3f}, {vy:.3f} m/s, {math.degrees(om):.1f} deg/s) "
        if r.steps == 0:
            out.append(ask + "held without a step")
        elif r.steps > 0:
            out.append(ask + f"walked after {r.steps} steps")
        else:
            a, b, c = r.reached
            out.append(ask + f"not reached (its last stride {a:.3f}, {b:.3f} m/s, "
                             f"{math.degrees(c):.1f} deg/s)")  # fmt: skip
    return out
