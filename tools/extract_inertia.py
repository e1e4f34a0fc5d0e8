"""Regenerate src/naogait/model/data/thesis_inertia.json from the thesis extraction links.json.

Usage: python tools/extract_inertia.py ../shared/nao-thesis/links.json

The packaged file keeps the numbers exactly as printed in the thesis (appendix B), in the
thesis's units (mm, kg, kg m^2). Corrections of misprints are NOT applied here: they are code
in naogait.model.inertial, each with its reason, so that the decision trail stays visible.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

BODY_OF_LINK = {
    "1": "r_ankle",
    "2": "RAnklePitch",
    "3": "RTibia",
    "4": "RThigh",
    "5": "RHip",
    "6": "RPelvis",
    "P": "torso",
    "7": "LPelvis",
    "8": "LHip",
    "9": "LThigh",
    "10": "LTibia",
    "11": "LAnklePitch",
    "12": "l_ankle",
    "13": "RShoulder",
    "14": "RBicep",
    "15": "RElbow",
    "16": "RForeArm",
    "17": "r_wrist",
    "18": "LShoulder",
    "19": "LBicep",
    "20": "LElbow",
    "21": "LForeArm",
    "22": "l_wrist",
    "23": "Neck",
    "24": "Head",
}


def main(argv: list[str]) -> int:
    src = json.loads(Path(argv[0]).read_text())
    out = []
    for link in src["links"]:
        if not link["count_in_total_mass"]:
            continue  # the torso's second (B.2.2) entry
        checks = link["checks"]
        out.append(
            {
                "link": link["id"],
                "joint": link["joint_name"].replace("LHeadYaw (sic; HeadYaw)", "HeadYaw"),
                "body": BODY_OF_LINK[link["id"]],
                "mass_kg": link["mass_kg"]["value"],
                "com_raw_mm": link["com_raw_mm"]["value"],
                "inertia_raw_kgm2": link["inertia_raw"]["value"],
                "com_frame_mm": link["com_frame_mm"]["value"],
                "inertia_frame_kgm2": link["inertia_frame"]["value"],
                "R_aldebaran_to_frame": checks["R_aldebaran_to_frame"],
                "source_equations": [
                    link["mass_kg"].get("equation"),
                    link["com_raw_mm"].get("equation"),
                    link["inertia_raw"].get("equation"),
                ],
            }
        )
    dest = Path(__file__).resolve().parents[1] / "src/naogait/model/data/thesis_inertia.json"
    dest.write_text(json.dumps({"source": src["source"], "links": out}, indent=1) + "\n")
    print(f"wrote {len(out)} bodies to {dest}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
