"""The main job: simulate and compare gaits (thesis chapter 7): runs, table, explanation.

The self-contained HTML report is :mod:`naogait.report.compare_html`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from naogait.dynamics.gait_dynamics import GaitDynamics, gait_dynamics
from naogait.gait import feasibility
from naogait.gait.presets import load_gait
from naogait.gait.trajectory import GaitTrajectory, generate
from naogait.kinematics.joints import JointTrajectory, gait_joints
from naogait.model import constants as c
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
