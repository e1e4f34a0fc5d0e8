"""The main job: simulate and compare gaits (thesis chapter 7): runs, table, explanation.

The self-contained HTML report is :mod:`naogait.report.compare_html`.
"""

from __future__ import annotations

import numpy as np

from naogait.gait.params import GaitParams
from naogait.gait.presets import load
from naogait.kinematics.joints import JointTrajectory
from naogait.model import constants as c
from naogait.pipeline import GaitRun
from naogait.sim.config import SimConfig
from naogait.sim.controls import playback_model
from naogait.sim.feedforward import motor_feedforward
from naogait.stability.sources import zmp_rms_from_model

THESIS_TABLE_7_3 = {  # F_eR, F_eL [mm] as printed
    "aldebaran": (44.315462, 43.408217),
    "double-support": (38.238735, 36.683348),
    "optimized": (30.574059, 31.048257),
}


def thesis_figures(params: GaitParams) -> tuple[str, tuple[float, float]] | None:
    """The thesis's Table 7.3 (F_eR, F_eL) of the preset whose parameters these are (the
    parameters decide, not the name), or None."""
    for preset, figures in THESIS_TABLE_7_3.items():
        if load(preset).params == params:
            return preset, figures
    return None


def over_limit(jt: JointTrajectory, cfg: SimConfig | None = None) -> list[str]:
    """Motors whose planned torque (the servo feedforward: inverse dynamics of the planned
    motion plus back-EMF, :mod:`naogait.sim.feedforward`, with the servos of ``cfg``)
    exceeds their maximum torque, as "name peak/limit N m"."""
    cfg = cfg or SimConfig()
    sim = playback_model(jt, cfg.replace(freeze_still_joints=False))
    tau = np.abs(motor_feedforward(jt, sim)).max(axis=0)
    limit = sim.mj.actuator_forcerange[: sim.n_motors, 1]
    names = [c.JOINT_NAMES[j] for j in np.flatnonzero(sim.ctrl_idx >= 0)]
    return [
        f"{n} {t:.2f}/{lim:.2f} N m" for n, t, lim in zip(names, tau, limit, strict=True) if t > lim
    ]


def table(runs: list[GaitRun], cfg: SimConfig | None = None) -> list[dict[str, object]]:
    """One row per gait, like Table 7.3 plus the walk's outcome (mm, J, A s)."""
    rows = []
    for g in runs:
        r = g.sim
        thesis = thesis_figures(g.traj.params)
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
                "servo_torque_over_limit": over_limit(g.joints, cfg),
                "feedforward": r.feedforward,
                "fell": r.fell,
                "fall_time_s": r.t_fall if r.fell else None,
                "distance_m": r.distance,
                "speed_m_s": r.speed,
                "lateral_deviation_mm": r.lateral_deviation * 1e3,
                "heading_error_deg": float(np.degrees(r.heading_error)),
                "energy_j": r.energy.total_energy,
                "charge_a_s": r.energy.total_charge,
                "thesis_F_eR_F_eL_mm": thesis[1] if thesis else None,
                "thesis_gait": thesis[0] if thesis else None,
            }
        )
    return rows


def ordering(rows: list[dict[str, object]], key: str) -> list[str]:
    """Gait names from the least to the most stable by the mean of the R/L index ``key``;
    for the simulated indices a walk that fell is less stable than any that walked (earlier
    falls first)."""

    def score(r: dict[str, object]) -> tuple[float, float]:
        mean = float(r[f"{key}_R_mm"]) + float(r[f"{key}_L_mm"])  # type: ignore[arg-type]
        simulated = key != "delta_w_model"
        if simulated and r["fell"]:
            return (1.0, -float(r["fall_time_s"]))  # type: ignore[arg-type]
        return (0.0, mean)

    return [str(r["gait"]) for r in sorted(rows, key=score, reverse=True)]


def explanation(rows: list[dict[str, object]]) -> str:
    """The measured orderings and what they mean, compared with the thesis."""
    thesis = ["aldebaran", "double-support", "optimized"]
    model_order, sim_order = ordering(rows, "delta_w_model"), ordering(rows, "delta_w_sim")
    parts = [
        f"Measured ordering, least to most stable, by the model ZMP: "
        f"{' > '.join(model_order)}; by the simulated contact ZMP: {' > '.join(sim_order)}."
    ]
    as_thesis = {str(r["gait"]): r["thesis_gait"] for r in rows if r.get("thesis_gait")}
    model_order = [str(as_thesis[n]) for n in model_order if n in as_thesis]
    sim_order = [str(as_thesis[n]) for n in sim_order if n in as_thesis]
    if set(thesis) <= set(as_thesis.values()):
        parts.append(
            "The thesis finds aldebaran > double-support > optimized (Table 7.3). "
            + (
                "The model-ZMP indices agree with it. "
                if model_order == thesis
                else "The model-ZMP indices do not reproduce it. "
            )
            + (
                "The simulated indices agree with it."
                if sim_order == thesis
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


def text_table(rows: list[dict[str, object]]) -> str:
    """The comparison table as plain text (what ``naogait compare`` prints)."""
    lines = [
        f"{'gait':16s} {'dw* model R/L':>15s} {'dw* sim R/L':>15s} {'fell':>5s} "
        f"{'dist m':>7s} {'speed':>6s} {'lat mm':>7s} {'E J':>6s} {'Q A s':>6s} thesis R/L"
    ]
    for r in rows:
        v = {
            k: float(x)
            for k, x in r.items()
            if isinstance(x, int | float) and not isinstance(x, bool)
        }
        th = r["thesis_F_eR_F_eL_mm"]
        thesis = f"{th[0]:.1f}/{th[1]:.1f}" if isinstance(th, tuple) else "-"
        lines.append(
            f"{r['gait']!s:16s} {v['delta_w_model_R_mm']:7.1f}/{v['delta_w_model_L_mm']:<7.1f}"
            f" {v['delta_w_sim_R_mm']:7.1f}/{v['delta_w_sim_L_mm']:<7.1f} {r['fell']!s:>5s}"
            f" {v['distance_m']:7.3f} {v['speed_m_s']:6.3f} {v['lateral_deviation_mm']:7.1f}"
            f" {v['energy_j']:6.1f} {v['charge_a_s']:6.1f} {thesis}"
        )
    return "\n".join(lines)
