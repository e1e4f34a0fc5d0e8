"""``naogait identify joints.csv -o gait.toml``: fit the cycloidal gait to a recording."""

from __future__ import annotations

import argparse

from naogait.cli.common import add_force, add_json, load_recording, output_file, to_json


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "recording",
        help="CSV: a time column [s] and the leg joints' angles [rad] (joint names or ALMemory "
        "Position keys, e.g. the exported script's recording.csv)",
    )
    p.add_argument("-o", "--output", metavar="TOML", help="write the identified gait here")
    p.add_argument("--name", default="identified", help="gait name written in the file")
    p.add_argument(
        "--lift-threshold",
        type=float,
        default=None,
        metavar="MM",
        help="a foot this far above the other sole's plane is in the air [mm] (0-50; default "
        "naogait.gait.observe.LIFT_THRESHOLD, 0.1 mm)",
    )
    p.add_argument(
        "--free-foot-yaw",
        action="store_true",
        help="mark the gait as leaving the foot yaw free (elementary gait)",
    )
    add_json(p, "the result")
    add_force(p)


def run(args: argparse.Namespace) -> int:
    import math

    import numpy as np

    from naogait.errors import ParameterError
    from naogait.files import write_atomic
    from naogait.gait.identify import identify_joints
    from naogait.gait.io import dump_gait
    from naogait.gait.observe import LIFT_THRESHOLD
    from naogait.gait.summary import params_table

    lift = LIFT_THRESHOLD * 1e3 if args.lift_threshold is None else args.lift_threshold
    if not (math.isfinite(lift) and 0.0 < lift < 50.0):
        raise ParameterError("--lift-threshold", lift, "must be in (0, 50) mm")
    if args.output:
        output_file(args.output, args.force, "--output", (".toml",), [args.recording])
    rec = load_recording(args.recording)
    rec.require("joints")
    result = identify_joints(rec.t, rec.q, lift * 1e-3, args.free_foot_yaw)
    text = dump_gait(result.params, args.name, f"identified from {args.recording}")
    info = {
        "samples": len(rec.t),
        "steps": result.params.ns,
        "first_swing": result.params.first_swing,
        "fit_rms_position_m": result.rms_position,
        "fit_rms_angle_rad": result.rms_angle,
        "parameters": params_table(result.params),
    }
    json_text = to_json(info)  # refuses non-finite numbers before anything is written
    if args.output:
        write_atomic(args.output, text)
    if args.json:
        print(json_text)
        return 0
    print(
        f"identified {result.params.ns} steps from {len(rec.t)} samples "
        f"(first swing: {result.params.first_swing})"
    )
    print(
        f"fit residual: {result.rms_position * 1e3:.4f} mm RMS position, "
        f"{np.degrees(result.rms_angle):.4f} deg RMS angle"
    )
    if args.output:
        print(f"wrote {args.output}")
    return 0
