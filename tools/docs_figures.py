"""Every measured figure quoted in docs/ and README.md, rechecked by the code that makes it.

A figure in the docs carries a marker right after its number, ``46.3<!-- fig:KEY -->``
(invisible when the Markdown is rendered). Each KEY belongs to a *group* below, a function
that measures it again. ``--check`` recomputes the groups named (all of them by default) and
compares each marked number with the new value at the precision the docs print it (equal to
within one unit of the last digit shown); a stale figure fails. ``--write`` puts the new values
into the docs (after a change of model, say), ``--list`` lists the keys and the markers no
group knows (an error too).

Usage: .venv/bin/python tools/docs_figures.py [--check | --write | --list | --show] [GROUP ...]
(``--show`` prints every value the groups measure, marked in the docs or not.)

Groups and their cost on this project's 2-core machine: ``presets`` (every preset simulated
open loop, closed loop and in the thesis's conditions; ~20 s), ``heading`` (walks to (1, 0, 0)
per preset body; ~20 s), ``suite`` (the walk suite closed loop; ~30 s), ``sole`` (the CoP
against the measured outline; ~5 s), ``slowed`` (the slowed gait's ZMP; ~10 s),
``pushes`` (the push benchmark of five gaits, open and closed loop; ~5 min), ``robustness``
(200 perturbed trials per gait, open and
closed loop; ~25 min). The default suite checks that every marker belongs to a group; the slow
suite runs ``--check presets heading sole slowed``.
"""

from __future__ import annotations

import math
import re
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DOCS = (*sorted((ROOT / "docs").glob("*.md")), ROOT / "README.md")
MARKER = re.compile(r"(-?\d+(?:\.\d+)?)<!-- fig:([\w.\-]+) -->")
GAITS = ("aldebaran", "double-support", "optimized", "lipm", "fast", "fast-balanced")
ROBUST = GAITS


def _presets() -> dict[str, float]:
    from naogait.control.config import ControllerConfig
    from naogait.pipeline import run_many
    from naogait.sim.config import SimConfig

    configs = {
        "open": SimConfig(),
        "closed": SimConfig(controller=ControllerConfig()),
        "thesis": SimConfig(sole="thesis", feedforward=True),
    }
    out: dict[str, float] = {}
    from naogait.model import constants as c
    from naogait.stability.sources import zmp_rms_from_model

    legs = [c.JOINT_INDEX[j] for side in ("left", "right") for j in c.LEG_JOINTS[side]]
    for mode, cfg in configs.items():
        for g in run_many([*GAITS, "elementary", "oscillating"], cfg, threads=2):
            r, k = g.sim, f"preset.{g.name}.{mode}"
            jt, walk = g.prepared.joints, r.walking
            target = np.stack([np.interp(r.t[walk], jt.t, jt.q[:, j]) for j in legs], axis=1)
            err = r.q[walk][:, legs] - target
            out[f"{k}.leg_tracking_rms_deg"] = math.degrees(float(np.sqrt(np.mean(err**2))))
            out[f"{k}.zmp_rms_mm"] = zmp_rms_from_model(r, g.dynamics) * 1e3
            out[f"{k}.distance_m"] = r.distance
            out[f"{k}.lateral_mm"] = r.lateral_deviation * 1e3
            out[f"{k}.heading_deg"] = math.degrees(r.heading_error)
            out[f"{k}.t_fall_s"] = r.t_fall if r.fell else 0.0
            out[f"{k}.energy_j"] = r.energy.total_energy
            out[f"{k}.charge_as"] = r.energy.total_charge
            for src in ("model", "contact", "fsr", "naoqisim"):
                rep = getattr(g, src)
                for side, s in (("right", "R"), ("left", "L")):
                    out[f"{k}.dw_{src}_{s}_mm"] = rep.delta_w[side] * 1e3
    return out


def _heading() -> dict[str, float]:
    from naogait.control.config import ControllerConfig
    from naogait.gait.registry import PRESETS
    from naogait.sim.config import SimConfig
    from naogait.walking import WalkCommand, walks

    out: dict[str, float] = {}
    for mode, cfg in (("open", SimConfig()), ("closed", SimConfig(controller=ControllerConfig()))):
        for preset in PRESETS:
            (w,) = walks([WalkCommand(to=(1.0, 0.0, 0.0))], preset, cfg, threads=1)
            dist, turn = w.error
            out[f"heading.{preset}.{mode}.error_cm"] = dist * 100
            out[f"heading.{preset}.{mode}.error_deg"] = math.degrees(turn)
    return out


def _suite() -> dict[str, float]:
    from naogait.control.config import ControllerConfig
    from naogait.sim.config import SimConfig
    from naogait.walking import SUITE, walks

    out: dict[str, float] = {}
    cfg = SimConfig(controller=ControllerConfig())
    for name, w in zip(SUITE, walks(list(SUITE.values()), cfg=cfg, threads=2), strict=True):
        signed = name.lower().replace("+", "plus ").replace(" -", " minus ")
        slug = re.sub(r"[^a-z0-9]+", "-", signed).strip("-")
        dist, turn = w.error
        out[f"suite.{slug}.error_cm"] = dist * 100
        out[f"suite.{slug}.error_deg"] = math.degrees(turn)
        out[f"suite.{slug}.fell"] = float(w.run.sim.fell)
        out[f"suite.{slug}.steps"] = float(w.plan.ns)
        out[f"suite.{slug}.duration_s"] = float(w.run.prepared.joints.t[-1])
        out[f"suite.{slug}.dw_R_mm"] = w.run.contact.delta_w["right"] * 1e3
        out[f"suite.{slug}.dw_L_mm"] = w.run.contact.delta_w["left"] * 1e3
    return out


def _sole() -> dict[str, float]:
    sys.path.insert(0, str(ROOT / "tools"))
    from measure_sole_cop import GAITS as COP_GAITS
    from measure_sole_cop import outside

    from naogait.pipeline import prepare
    from naogait.sim.config import SimConfig
    from naogait.sim.playback import simulate_batch

    out: dict[str, float] = {}
    prepared = [prepare(g) for g in COP_GAITS]
    for name in ("thesis", "measured"):
        runs = simulate_batch([p.joints for p in prepared], SimConfig(sole=name), threads=2)
        for g, r in zip(COP_GAITS, runs, strict=True):
            res = [outside(r, side, k) for k, side in enumerate(("left", "right"))]
            out[f"sole.{name}.{g}.outside_pct"] = 100 * sum(a for a, _ in res) / 2
            out[f"sole.{name}.{g}.outside_mm"] = 1e3 * max(b for _, b in res)
    return out


def _slowed() -> dict[str, float]:
    """The validation case of docs/simulation.md: the slowed double-support gait."""
    from naogait.dynamics.gait_dynamics import gait_dynamics
    from naogait.gait.params import Staged
    from naogait.gait.presets import load
    from naogait.gait.trajectory import generate
    from naogait.kinematics.joints import gait_joints
    from naogait.sim.config import SimConfig
    from naogait.sim.playback import simulate

    sys.path.insert(0, str(ROOT))
    from tests.sim.test_playback import slowed  # the test's own slowed gait

    p = load("double-support").params.replace(dy_p=Staged(0.04, 0.08, 0.04), ns=5)
    traj = generate(slowed(p, 4.0))
    jt = gait_joints(traj)
    d = gait_dynamics(traj, jt)
    out: dict[str, float] = {}
    for name, cfg in (("pd", SimConfig()), ("ff", SimConfig(feedforward=True))):
        r = simulate(jt, cfg)
        model = np.stack([np.interp(r.t, d.t, d.zmp[:, i]) for i in range(2)], axis=1)
        rms = float(np.sqrt(np.mean(np.sum((r.zmp_contact - model) ** 2, axis=1))))
        out[f"slowed.{name}.zmp_rms_mm"] = rms * 1e3
        out[f"slowed.{name}.distance_m"] = r.distance
    return out


def _robustness() -> dict[str, float]:
    from naogait.control.config import ControllerConfig
    from naogait.pipeline import prepare
    from naogait.robustness.report import robustness
    from naogait.sim.config import SimConfig

    out: dict[str, float] = {}
    for mode, cfg in (("open", SimConfig()), ("closed", SimConfig(controller=ControllerConfig()))):
        for gait in ROBUST:
            rep = robustness(prepare(gait), 200, 0, None, cfg, 2, pushes=True)
            k = f"rob.{gait}.{mode}"
            lo, hi = rep.survival_ci95
            out[f"{k}.survival_pct"] = 100 * rep.survival_rate
            out[f"{k}.ci_lo_pct"], out[f"{k}.ci_hi_pct"] = 100 * lo, 100 * hi
            assert rep.pushes is not None
            for d, v in rep.pushes.worst().items():
                out[f"{k}.push_{d}_Ns"] = v
            median = rep.delta_w_mm()["median"] or {"right": math.nan, "left": math.nan}
            out[f"{k}.trial_dw_R_mm"], out[f"{k}.trial_dw_L_mm"] = median["right"], median["left"]
            fails = rep.failures()
            for cause in ("forward", "backward", "left", "right"):
                out[f"{k}.fell_{cause}"] = float(fails.get(f"fell {cause}", 0))
    return out | _families()


def _pushes() -> dict[str, float]:
    """The push benchmark (4 phases, 8 directions) of the gaits, open and closed loop: per
    main direction the smallest limit over the phases and its ratio to that instant's
    N-step LIPM bound, and the limits per phase (docs/robustness.md, "The push benchmark")."""
    from naogait.control.config import ControllerConfig
    from naogait.pipeline import prepare
    from naogait.pushes.benchmark import benchmark
    from naogait.sim.config import SimConfig

    out: dict[str, float] = {}
    for mode, cfg in (("open", SimConfig()), ("closed", SimConfig(controller=ControllerConfig()))):
        for gait in ("aldebaran", "double-support", "optimized", "lipm", "fast"):
            b = benchmark(prepare(gait), cfg, threads=2)
            ratio = b.ratio()
            for d in ("forward", "backward", "left", "right"):
                ph = min(b.phases, key=lambda p_, d=d: b.limits[d][p_])
                k = f"push.{gait}.{mode}.{d}"
                out[f"{k}.min_Ns"] = b.limits[d][ph]
                out[f"{k}.ratio"] = min(ratio[d][ph], 99.0)
                for p_ in b.phases:
                    out[f"{k}.{p_}_Ns"] = b.limits[d][p_]
                    out[f"{k}.{p_}_bound_Ns"] = b.bounds_by_phase[p_][d]["N"]
    return out


def _families() -> dict[str, float]:
    """Survival with one perturbation family at a time (16 trials, open loop)."""

    from naogait.pipeline import prepare
    from naogait.robustness.perturbations import FAMILIES, Family, Perturbations
    from naogait.robustness.report import robustness

    full, off = Perturbations(), {f: Family(False, 0.0, 0.0) for f in FAMILIES}
    out: dict[str, float] = {}
    for gait in ("aldebaran", "double-support"):
        g = prepare(gait)
        for fam in FAMILIES:
            if fam == "latency":  # acts on the controller only
                continue
            p = Perturbations(**(off | {fam: getattr(full, fam)}))
            rep = robustness(g, 16, 0, p, None, 2, pushes=False)
            out[f"rob.family.{gait}.{fam}.survival_pct"] = 100 * rep.survival_rate
    return out


GROUPS: dict[str, Callable[[], dict[str, float]]] = {
    "presets": _presets,
    "heading": _heading,
    "suite": _suite,
    "sole": _sole,
    "slowed": _slowed,
    "pushes": _pushes,
    "robustness": _robustness,
}
#: The key prefixes of each group (so that markers are checked against groups cheaply).
PREFIXES = {
    "presets": "preset.",
    "heading": "heading.",
    "suite": "suite.",
    "sole": "sole.",
    "slowed": "slowed.",
    "pushes": "push.",
    "robustness": "rob.",
}


def markers() -> Iterator[tuple[Path, int, str, str]]:
    """(file, line, number as printed, key) of every marker in the docs."""
    for path in DOCS:
        for n, line in enumerate(path.read_text().splitlines(), 1):
            for m in MARKER.finditer(line):
                yield path, n, m.group(1), m.group(2)


def group_of(key: str) -> str | None:
    return next((g for g, p in PREFIXES.items() if key.startswith(p)), None)


def agrees(printed: str, value: float) -> bool:
    """The printed number equals the value at its printed precision, within one unit."""
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    unit = 10.0**-decimals
    return abs(float(printed) - value) <= unit * 1.0000001


def _format(printed: str, value: float) -> str:
    decimals = len(printed.split(".")[1]) if "." in printed else 0
    text = f"{value:.{decimals}f}"
    return "0" if text in ("-0", "-0.0") and decimals == 0 else text.replace("-0.0", "0.0")


def main(argv: list[str]) -> int:
    modes = ("--check", "--write", "--list", "--show")
    options = [a for a in argv if a.startswith("-")]
    if any(a not in modes for a in options) or len(options) > 1:
        print(__doc__.split("Usage: ")[1].split("\n\n")[0])  # the usage, for --help too
        return 0 if options in (["-h"], ["--help"]) else 2
    mode = options[0] if options else "--check"
    names = [a for a in argv if not a.startswith("--")] or list(GROUPS)
    unknown = [n for n in names if n not in GROUPS]
    if unknown:
        print(f"unknown group {unknown[0]!r}; groups: {', '.join(GROUPS)}")
        return 2
    found = list(markers())
    orphans = [(p, n, k) for p, n, _, k in found if group_of(k) is None]
    for p, n, k in orphans:
        print(f"{p.relative_to(ROOT)}:{n}: no group measures {k!r}")
    if mode == "--list":
        for p, n, printed, k in found:
            print(f"{p.relative_to(ROOT)}:{n}: {k} = {printed}")
        return 1 if orphans else 0
    values: dict[str, float] = {}
    for name in names:
        print(f"measuring {name} ...", flush=True)
        values |= GROUPS[name]()
    if mode == "--show":
        for k, v in values.items():
            print(f"{k} = {v:.6g}")
        return 0
    stale = 0
    for p, n, printed, k in found:
        if group_of(k) not in names:
            continue
        if k not in values:
            print(f"{p.relative_to(ROOT)}:{n}: {k!r} is not among the {group_of(k)} figures")
            stale += 1
        elif not agrees(printed, values[k]):
            print(f"{p.relative_to(ROOT)}:{n}: {k} is {printed} in the docs, {values[k]:.6g} now")
            stale += 1
    if mode == "--write":
        for path in DOCS:
            text = path.read_text()

            def sub(m: re.Match[str]) -> str:
                k = m.group(2)
                if k in values and group_of(k) in names:
                    return f"{_format(m.group(1), values[k])}<!-- fig:{k} -->"
                return m.group(0)

            new = MARKER.sub(sub, text)
            if new != text:
                path.write_text(new)
                print(f"updated {path.relative_to(ROOT)}")
        return 1 if orphans else 0
    print(f"{len(found)} marked figures, {stale} stale" + (", orphans" if orphans else ""))
    return 1 if stale or orphans else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
