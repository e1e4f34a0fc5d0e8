"""Tune the balance controller's gains (the procedure of docs/control.md, "Tuning").

Usage: python tools/tune_controller.py [--gait aldebaran] [--trials 16] [--seed 100]

1. Signs: for each gyro feedback and the CoP tracking alone, the survival rate over the
   tuning trials with the gain and with its opposite; the sign that survives more is the
   controller's (the code's signs follow from the joint axes; this checks them).
2. Grid: every combination of the gyro gain (the same on ankle pitch, ankle roll and hip roll)
   in GYRO, the CoP gain (pitch and roll) in COP and contact timing on/off, scored on the
   tuning trials (seed 100 by default, not the evaluation seed 0): survival first, then the
   nominal delta_w* (which may not be more than 10 % above the open loop's).
Prints a table; the best row is the default of naogait.control.config.ControllerConfig.
"""

from __future__ import annotations

import argparse
import itertools

from naogait.control.config import ControllerConfig
from naogait.pipeline import prepare, run
from naogait.robustness.perturbations import Perturbations
from naogait.robustness.trials import run_trials
from naogait.sim.config import SimConfig

GYRO = (0.0, 0.01, 0.02, 0.04)
COP = (0.0, 0.5, 1.0, 2.0)


def flipped(ctl: ControllerConfig, keys: tuple[str, ...]) -> ControllerConfig:
    """The controller with some gains' signs flipped (the sign check only)."""

    class Flipped(ControllerConfig):
        def gains(self) -> dict[str, float]:
            g = super().gains()
            for k in keys:
                g[k] = -g[k]
            return g

    return Flipped(**ctl.as_dict())  # type: ignore[arg-type]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gait", default="aldebaran")
    ap.add_argument("--trials", type=int, default=16)
    ap.add_argument("--seed", type=int, default=100)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--skip-signs", action="store_true")
    args = ap.parse_args()
    g = prepare(args.gait)
    p = Perturbations()
    ids = list(range(args.trials))

    def survival(ctl: ControllerConfig | None) -> float:
        cfg = SimConfig(controller=ctl)
        outs = run_trials(g.joints, g.trajectory, p, args.seed, ids, cfg, args.threads)
        return sum(o.survived for o in outs) / len(outs)

    def nominal(ctl: ControllerConfig | None) -> float:
        r = run(g, SimConfig(controller=ctl))
        return 1e3 * r.contact.delta_w_mean if not r.sim.fell else float("inf")

    open_s, open_dw = survival(None), nominal(None)
    print(f"open loop: survival {open_s:.3f}, nominal delta_w* {open_dw:.1f} mm")
    off = ControllerConfig(gyro_enabled=False, cop_enabled=False, timing_enabled=False)
    if not args.skip_signs:
        checks = {
            "gyro ankle pitch": (
                off.replace(
                    gyro_enabled=True, gyro_ankle_roll=0.0, gyro_hip_roll=0.0, gyro_ankle_pitch=0.03
                ),
                ("gyro_ankle_pitch",),
            ),
            "gyro ankle roll": (
                off.replace(
                    gyro_enabled=True, gyro_ankle_pitch=0.0, gyro_hip_roll=0.0, gyro_ankle_roll=0.03
                ),
                ("gyro_ankle_roll",),
            ),
            "gyro hip roll": (
                off.replace(
                    gyro_enabled=True, gyro_ankle_pitch=0.0, gyro_ankle_roll=0.0, gyro_hip_roll=0.03
                ),
                ("gyro_hip_roll",),
            ),
            "cop": (
                off.replace(cop_enabled=True, cop_pitch=1.0, cop_roll=1.0),
                ("cop_pitch", "cop_roll"),
            ),
        }
        for name, (ctl, keys) in checks.items():
            plus = survival(ctl)
            minus = survival(flipped(ctl, keys))
            print(
                f"sign check {name:18s}: survival {plus:.3f} with the code's sign, "
                f"{minus:.3f} flipped"
            )
    rows = []
    for gyro, cop, timing in itertools.product(GYRO, COP, (False, True)):
        ctl = ControllerConfig(
            gyro_enabled=gyro > 0,
            gyro_ankle_pitch=gyro,
            gyro_ankle_roll=gyro,
            gyro_hip_roll=gyro,
            cop_enabled=cop > 0,
            cop_pitch=cop,
            cop_roll=cop,
            timing_enabled=timing,
        )
        s, dw = survival(ctl), nominal(ctl)
        rows.append((s, dw, gyro, cop, timing))
        print(
            f"gyro {gyro:5.3f} cop {cop:4.1f} timing {timing!s:5s}: survival {s:.3f}, "
            f"nominal delta_w* {dw:6.1f} mm"
        )
    ok = [r for r in rows if r[1] <= 1.1 * open_dw]
    best = max(ok, key=lambda r: (r[0], -r[1]))
    print(
        f"best within 10 % of the open loop's delta_w*: gyro {best[2]}, cop {best[3]}, "
        f"timing {best[4]} "
        f"(survival {best[0]:.3f}, delta_w* {best[1]:.1f} mm)"
    )


if __name__ == "__main__":
    main()
