"""The main job: simulate and compare gaits (thesis chapter 7), with a self-contained report."""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass

import numpy as np

from naogait.dynamics.gait_dynamics import GaitDynamics, gait_dynamics
from naogait.gait import feasibility
from naogait.gait.presets import load_gait
from naogait.gait.trajectory import GaitTrajectory, generate
from naogait.kinematics.joints import JointTrajectory, gait_joints
from naogait.model import constants as c
from naogait.report.figures import new_figure, png_bytes
from naogait.sim.config import SimConfig
from naogait.sim.feedforward import motor_feedforward
from naogait.sim.model import sim_model
from naogait.sim.playback import simulate_batch
from naogait.sim.result import SimResult
from naogait.stability.evaluate import model_stability, sim_stability, zmp_rms_from_model
from naogait.stability.indices import StabilityReport

THESIS_TABLE_7_3 = {  # F_eR, F_eL [mm] as printed
    "aldebaran": (44.315462, 43.408217),
    "double-support": (38.238735, 36.683348),
    "optimized": (30.574059, 31.048257),
}


@dataclass(frozen=True)
class GaitRun:
    """Everything computed for one gait."""

    name: str
    description: str
    traj: GaitTrajectory
    joints: JointTrajectory
    dynamics: GaitDynamics
    sim: SimResult
    model: StabilityReport
    contact: StabilityReport
    fsr: StabilityReport


def run_gaits(specs: list[str], threads: int = 2, cfg: SimConfig | None = None) -> list[GaitRun]:
    """Generate, solve, analyse and simulate (in parallel, with ``cfg``) every gait."""
    prepared = []
    for spec in specs:
        params, meta = load_gait(spec)
        traj = generate(params)
        feasibility.check(traj)
        jt = gait_joints(traj)
        prepared.append((meta.get("name", spec), meta.get("description", ""), traj, jt))
    sims = simulate_batch([p[3] for p in prepared], cfg, threads=threads)
    out = []
    for (name, desc, traj, jt), r in zip(prepared, sims, strict=True):
        d = gait_dynamics(traj, jt)
        out.append(
            GaitRun(
                name,
                desc,
                traj,
                jt,
                d,
                r,
                model_stability(d, traj),
                sim_stability(r, traj, "contact"),
                sim_stability(r, traj, "fsr"),
            )
        )
    return out


def over_limit(jt: JointTrajectory) -> list[str]:
    """Motors whose planned torque (the servo feedforward: inverse dynamics of the planned
    motion plus back-EMF, :mod:`naogait.sim.feedforward`) exceeds their maximum torque,
    as "name peak/limit N m"."""
    sim = sim_model()
    tau = np.abs(motor_feedforward(jt, sim)).max(axis=0)
    limit = sim.model.actuator_forcerange[:, 1]
    names = [c.JOINT_NAMES[j] for j in np.flatnonzero(sim.ctrl_idx >= 0)]
    return [
        f"{n} {t:.2f}/{lim:.2f} N m" for n, t, lim in zip(names, tau, limit, strict=True) if t > lim
    ]


def table(runs: list[GaitRun]) -> list[dict[str, object]]:
    """One row per gait, like Table 7.3 plus the walk's outcome (mm, J, A s)."""
    rows = []
    for g in runs:
        r = g.sim
        rows.append(
            {
                "gait": g.name,
                "W1_dy_p_mm": g.traj.params.dy_p.cruise * 1e3,
                "W2_dz_f_mm": g.traj.params.dz_f.cruise * 1e3,
                "delta_w_model_R_mm": g.model.delta_w["right"] * 1e3,
                "delta_w_model_L_mm": g.model.delta_w["left"] * 1e3,
                "delta_w_sim_R_mm": g.contact.delta_w["right"] * 1e3,
                "delta_w_sim_L_mm": g.contact.delta_w["left"] * 1e3,
                "delta_w_fsr_R_mm": g.fsr.delta_w["right"] * 1e3,
                "delta_w_fsr_L_mm": g.fsr.delta_w["left"] * 1e3,
                "delta_k_sim_mm": [round(s.delta_k * 1e3, 2) for s in g.contact.steps],
                "zmp_sim_vs_model_rms_mm": zmp_rms_from_model(r, g.dynamics) * 1e3,
                "zmp_margin_model_min_mm": float(g.dynamics.margin.min() * 1e3),
                "servo_torque_over_limit": over_limit(g.joints),
                "feedforward": r.feedforward,
                "fell": r.fell,
                "fall_time_s": r.t_fall if r.fell else None,
                "distance_m": r.distance,
                "speed_m_s": r.speed,
                "lateral_deviation_mm": r.lateral_deviation * 1e3,
                "heading_error_deg": float(np.degrees(r.heading_error)),
                "energy_j": r.energy.total_energy,
                "charge_a_s": r.energy.total_charge,
                "thesis_F_eR_F_eL_mm": THESIS_TABLE_7_3.get(g.name),
            }
        )
    return rows


def ordering(rows: list[dict[str, object]], key: str) -> list[str]:
    """Gait names from the least to the most stable by the mean of the R/L index ``key``."""

    def score(r: dict[str, object]) -> float:
        return float(r[f"{key}_R_mm"]) + float(r[f"{key}_L_mm"])  # type: ignore[arg-type]

    return [str(r["gait"]) for r in sorted(rows, key=score, reverse=True)]


def _img(fig: object) -> str:
    data = base64.b64encode(png_bytes(fig)).decode()  # type: ignore[arg-type]
    return f'<img alt="figure" src="data:image/png;base64,{data}"/>'


def figures(runs: list[GaitRun]) -> list[tuple[str, str]]:
    """(caption, <img>) pairs: ZMP paths, indices, currents, stick figures."""
    from naogait.report.sticks import draw_sticks
    from naogait.report.zmp_figures import zmp_path_axes

    out = []
    fig = new_figure(13.0, 3.6 * len(runs))
    for k, g in enumerate(runs):
        ax = fig.add_subplot(len(runs), 1, k + 1)
        zmp_path_axes(
            ax,
            g.traj.footprints,
            {"model ZMP": g.dynamics.zmp, "simulated ZMP (contacts)": g.sim.zmp_contact},
            f"{g.name}: ZMP paths",
        )
    out.append(("ZMP paths over the footprints (Figs. 7.3-7.5)", _img(fig)))
    fig = new_figure(13.0, 4.0)
    for k, side in enumerate(("right", "left")):
        ax = fig.add_subplot(1, 3, k + 1)
        for g in runs:
            for rep, ls, lab in ((g.model, "-", "model"), (g.contact, ":", "sim")):
                st = [s for s in rep.steps if s.support == side]
                ax.plot(
                    [s.step for s in st],
                    [s.delta_k * 1e3 for s in st],
                    ls,
                    marker=".",
                    label=f"{g.name} ({lab})",
                )
        ax.set_title(f"δk* per step, {side} foot (Figs. 7.6/7.7)", fontsize=9)
        ax.set_xlabel("step")
        ax.set_ylabel("mm")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    ax = fig.add_subplot(1, 3, 3)
    x = np.arange(len(runs))
    for j, (side, off) in enumerate((("right", -0.2), ("left", 0.2))):
        ax.bar(
            x + off - 0.1,
            [g.model.delta_w[side] * 1e3 for g in runs],
            0.2,
            label=f"model {side}",
            color=f"C{j}",
        )
        ax.bar(
            x + off + 0.1,
            [g.contact.delta_w[side] * 1e3 for g in runs],
            0.2,
            label=f"sim {side}",
            color=f"C{j}",
            alpha=0.5,
        )
    ax.set_xticks(x, [g.name for g in runs], fontsize=8)
    ax.set_title("δw* (Fig. 7.8)", fontsize=9)
    ax.set_ylabel("mm")
    ax.legend(fontsize=6)
    out.append(("Stability indices δk* and δw*", _img(fig)))
    fig = new_figure(13.0, 8.0)
    motors = runs[0].sim.energy.motors
    for k, side in enumerate(("L", "R")):
        ax = fig.add_subplot(2, 2, k + 1)
        for g in runs:
            legs = [
                j
                for j, n in enumerate(motors)
                if n.startswith(side) and any(p in n for p in ("Hip", "Knee", "Ankle"))
            ]
            cur = g.sim.energy.current[:, legs].sum(axis=1)
            ax.plot(g.sim.t[: len(cur)], cur, lw=0.8, label=g.name)
        ax.set_title(
            f"{'left' if side == 'L' else 'right'} leg estimated current (Figs. 7.12/7.13)",
            fontsize=9,
        )
        ax.set_xlabel("t [s]")
        ax.set_ylabel("A")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    ax = fig.add_subplot(2, 2, 3)
    legs = [j for j, n in enumerate(motors) if any(p in n for p in ("Hip", "Knee", "Ankle"))]
    for k, g in enumerate(runs):
        ax.bar(
            np.arange(len(legs)) + 0.8 * k / len(runs),
            g.sim.energy.charge[legs],
            0.8 / len(runs),
            label=g.name,
        )
    ax.set_xticks(np.arange(len(legs)), [motors[j] for j in legs], rotation=90, fontsize=6)
    ax.set_title("charge per leg joint (Fig. 7.14)", fontsize=9)
    ax.set_ylabel("A s")
    ax.legend(fontsize=7)
    ax = fig.add_subplot(2, 2, 4)
    ax.bar([g.name for g in runs], [g.sim.energy.total_charge for g in runs])
    ax.set_title("total charge (Fig. 7.15)", fontsize=9)
    ax.set_ylabel("A s")
    out.append(("Estimated joint currents (simulation)", _img(fig)))
    for g in runs:
        fig = new_figure(13.0, 4.0)
        draw_sticks(fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2), g.traj, g.joints)
        fig.suptitle(g.name)
        out.append((f"{g.name}: posture sequence from the forward model", _img(fig)))
    return out


def explanation(rows: list[dict[str, object]]) -> str:
    """The measured orderings and what they mean, compared with the thesis."""
    thesis = ["aldebaran", "double-support", "optimized"]
    model_order, sim_order = ordering(rows, "delta_w_model"), ordering(rows, "delta_w_sim")
    parts = [
        f"Measured ordering, least to most stable, by the model ZMP: "
        f"{' > '.join(model_order)}; by the simulated contact ZMP: {' > '.join(sim_order)}."
    ]
    names = {str(r["gait"]) for r in rows}
    if set(thesis) <= names:
        parts.append(
            "The thesis finds aldebaran > double-support > optimized (Table 7.3). "
            + (
                "The model-ZMP indices agree with it. "
                if [n for n in model_order if n in thesis] == thesis
                else "The model-ZMP indices do not reproduce it. "
            )
            + (
                "The simulated indices agree with it."
                if [n for n in sim_order if n in thesis] == thesis
                else "The simulated indices do not; the column zmp_sim_vs_model_rms_mm shows "
                "how far each simulated walk departs from its planned ZMP (a few mm when the "
                "servos deliver the planned torques; tens of mm when joints saturate or the "
                "servos sag). Neither the gaits nor the physics were tuned to change this "
                "(docs/simulation.md)."
            )
        )
    if not all(r["feedforward"] for r in rows):
        parts.append(
            "These walks were simulated with pure PD servos, without the torque feedforward: "
            "the servos sag under load (tau / kp), so each swing foot lands early and tilted "
            "and the walks depart from their plans (zmp_sim_vs_model_rms_mm)."
        )
    over = [
        f"{r['gait']} ({', '.join(str(x) for x in r['servo_torque_over_limit'])})"  # type: ignore[attr-defined]
        for r in rows
        if r["servo_torque_over_limit"]
    ]
    if over:
        parts.append(
            "The planned motion asks more torque than the servos give for "
            + "; ".join(over)
            + ": in simulation these joints saturate and track their targets less well, "
            "which also degrades those walks."
        )
    return " ".join(parts)


def html_report(runs: list[GaitRun], rows: list[dict[str, object]]) -> str:
    """A self-contained HTML page (figures embedded)."""
    cols = [
        "gait",
        "W1_dy_p_mm",
        "W2_dz_f_mm",
        "delta_w_model_R_mm",
        "delta_w_model_L_mm",
        "delta_w_sim_R_mm",
        "delta_w_sim_L_mm",
        "delta_w_fsr_R_mm",
        "delta_w_fsr_L_mm",
        "zmp_sim_vs_model_rms_mm",
        "feedforward",
        "fell",
        "distance_m",
        "speed_m_s",
        "lateral_deviation_mm",
        "heading_error_deg",
        "energy_j",
        "charge_a_s",
        "thesis_F_eR_F_eL_mm",
        "servo_torque_over_limit",
    ]

    def fmt(v: object) -> str:
        if isinstance(v, float):
            return f"{v:.3f}" if abs(v) < 10 else f"{v:.1f}"
        if isinstance(v, tuple):
            return " / ".join(f"{x:.1f}" for x in v)
        if isinstance(v, list):
            return html.escape("; ".join(str(x) for x in v)) if v else "none"
        if v is None:
            return "-"
        return html.escape(str(v))

    head = "".join(f"<th>{html.escape(c_)}</th>" for c_ in cols)
    body = "".join(
        "<tr>" + "".join(f"<td>{fmt(r[c_])}</td>" for c_ in cols) + "</tr>" for r in rows
    )
    figs = "".join(f"<h3>{html.escape(cap)}</h3>{img}" for cap, img in figures(runs))
    params = "".join(
        f"<h3>{html.escape(g.name)}</h3><p>{html.escape(g.description)}</p><pre>"
        f"{html.escape(_params_text(g))}</pre>"
        for g in runs
    )
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>naogait: gait comparison</title>
<style>body{{font-family:sans-serif;max-width:1400px;margin:auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #aaa;padding:3px 6px;font-size:12px}}img{{max-width:100%}}</style>
</head><body>
<h1>Nao V5 gait comparison (thesis chapter 7)</h1>
<p>Stability index δw* (7.4), in mm (smaller is more stable), from the model ZMP (Newton-Euler on
the planned motion), from the simulated contact ZMP and from the simulated FSR ZMP (MuJoCo).
Energy and charge are estimates from the simulated actuator torques (docs/simulation.md).</p>
<table><tr>{head}</tr>{body}</table>
<p>{html.escape(explanation(rows))}</p>
{figs}
<h2>Parameters</h2>{params}
</body></html>
"""


def _params_text(g: GaitRun) -> str:
    from naogait.gait.io import dump_gait

    return dump_gait(g.traj.params, g.name)
