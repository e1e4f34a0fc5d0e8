"""``naogait fk``: forward kinematics (thesis MDH model) of a posture, in NAOqi frames."""

from __future__ import annotations

import argparse

import numpy as np

from naogait.cli.common import add_json, add_posture_args, posture_from_args, to_json
from naogait.model import fk
from naogait.spatial import rpy


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--support",
        choices=("right", "left"),
        default="right",
        help="support foot whose sole frame is the reference",
    )
    add_json(p, "the poses (4x4 matrices)")
    add_posture_args(p)


def run(args: argparse.Namespace) -> int:
    q = posture_from_args(args)[None]
    legs = fk.leg_fk(q, args.support)
    frames = {
        "T_sole_torso": legs.T_sole_torso[0],
        "T_sole_pelvis": legs.T_sole_pelvis[0],
        "T_sole_swing_sole": legs.T_sole_swing[0],
        "T_torso_lhand": fk.arm_fk(q, "left")[0],
        "T_torso_rhand": fk.arm_fk(q, "right")[0],
        "T_torso_head": fk.head_fk(q)[0],
    }
    if args.json:
        print(to_json({"support": args.support, "frames": frames}))
        return 0
    print(f"support sole: {args.support} (positions in mm)")
    for name, T in frames.items():
        p = T[:3, 3] * 1e3
        a = np.degrees(rpy(T[:3, :3]))
        print(
            f"  {name:18s} xyz ({p[0]:8.2f}, {p[1]:8.2f}, {p[2]:8.2f})  "
            f"rpy ({a[0]:7.2f}, {a[1]:7.2f}, {a[2]:7.2f}) deg"
        )
    return 0
