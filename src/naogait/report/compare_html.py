"""The self-contained HTML report of a gait comparison (``report/index.html``): the table,
the explanation and every figure embedded as PNG."""

from __future__ import annotations

import base64
import html

import numpy as np

from naogait.pipeline import GaitRun
from naogait.report.compare import energy_explanation, explanation, verdict
from naogait.report.figures import new_figure, png_bytes
from naogait.robustness.report import RobustnessReport


def robustness_text(robust: list[RobustnessReport], rows: list[dict[str, object]]) -> str:
    """Which gait is most robust, and whether that agrees with delta_w*."""
    from naogait.report.compare import ordering

    stablest = ordering(rows, "delta_w_sim")[-1]
    best = max(
        robust, key=lambda r: (r.survival_rate, min(r.pushes.worst().values()) if r.pushes else 0)
    )
    parts = [
        f"{r.name}: survival {100 * r.survival_rate:.0f} % (95 % CI "
        f"{100 * r.survival_ci95[0]:.0f}-{100 * r.survival_ci95[1]:.0f} %)"
        + (f", weakest push {min(r.pushes.worst().values()):.2f} N s" if r.pushes else "")
        for r in robust
    ]
    return (
        f"Perturbed trials ({robust[0].trials} per gait, default perturbations): "
        + "; ".join(parts)
        + f". Most robust: {best.name}; most stable by delta_w* (contact ZMP): {stablest} — "
        + ("the two agree." if best.name == stablest else "they disagree.")
    )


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
    from naogait.report.energy_figures import ESTIMATE_NOTE

    out.append(
        (
            "Estimated motor currents from the simulated torques (Figs. 7.12-7.15)",
            _img(fig) + f"<p><small>{html.escape(ESTIMATE_NOTE)}</small></p>",
        )
    )
    for g in runs:
        fig = new_figure(13.0, 4.0)
        draw_sticks(fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2), g.traj, g.joints)
        fig.suptitle(g.name)
        out.append((f"{g.name}: posture sequence from the forward model", _img(fig)))
    return out


def html_report(
    runs: list[GaitRun], rows: list[dict[str, object]], robust: list[RobustnessReport] | None = None
) -> str:
    """A self-contained HTML page (figures embedded)."""
    cols = [
        "gait",
        "generator",
        "W1_dy_p_mm",
        "W2_dz_f_mm",
        "delta_w_model_R_mm",
        "delta_w_model_L_mm",
        "delta_w_sim_R_mm",
        "delta_w_sim_L_mm",
        "delta_w_fsr_R_mm",
        "delta_w_fsr_L_mm",
        "delta_w_naoqisim_R_mm",
        "delta_w_naoqisim_L_mm",
        "thesis_F_eR_F_eL_mm",
        *(
            [
                "survival_rate",
                "survival_ci95",
                "max_push_forward_Ns",
                "max_push_backward_Ns",
                "max_push_left_Ns",
                "max_push_right_Ns",
            ]
            if robust
            else []
        ),
        "zmp_sim_vs_model_rms_mm",
        "fsr_clipped_fraction",
        "ik_error_max_deg",
        "feedforward",
        "fell",
        "distance_m",
        "speed_m_s",
        "lateral_deviation_mm",
        "heading_error_deg",
        "energy_j",
        "energy_per_m_j",
        "charge_a_s",
        "swing_time_s",
        "double_support_charge_a_s",
        "servo_torque_over_limit",
    ]

    def fmt(v: object) -> str:
        if isinstance(v, tuple) and len(v) == 2 and all(isinstance(x, float) and x <= 1 for x in v):
            return f"{v[0]:.2f}-{v[1]:.2f}"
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
        "<tr>" + "".join(f"<td>{fmt(r.get(c_))}</td>" for c_ in cols) + "</tr>" for r in rows
    )
    figs = "".join(f"<h3>{html.escape(cap)}</h3>{img}" for cap, img in figures(runs))
    if robust:
        from naogait.report.robustness_figures import robustness_figure

        text = html.escape(robustness_text(robust, rows))
        figs = (
            "<h3>Robustness: survival over perturbed trials and push limits "
            f"(docs/robustness.md)</h3>{_img(robustness_figure(robust))}<p>{text}</p>" + figs
        )
    from naogait.report.replay import replay_data
    from naogait.report.replay_html import replay_section

    replay = replay_section([replay_data(g) for g in runs])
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
<p>{html.escape(_conditions(rows))}</p>
<h2>The walks in 3D</h2>
{replay}
<p>Stability index δw* (7.4), in mm (smaller is more stable), from four ZMPs: the model ZMP
(Newton-Euler on the planned motion), the simulated contact ZMP (where the ZMP physically is),
the simulated FSRs under a rigid sole, and the FSR values Webots for Nao infers (naoqisim), which
is how the thesis computed its Table 7.3. Energy and charge are estimates from the simulated
actuator torques (docs/simulation.md).</p>
<table><tr>{head}</tr>{body}</table>
<p>{html.escape(explanation(rows))}</p>
<p>{html.escape(verdict(rows))}</p>
<p>{html.escape(energy_explanation(rows))}</p>
{figs}
<h2>Parameters</h2>{params}
</body></html>
"""


def _conditions(rows: list[dict[str, object]]) -> str:
    """How the walks were simulated: the loop, the servos, the sole, naogait's version."""
    from naogait.version import __version__

    if not rows:
        return ""
    r = rows[0]
    servos = (
        "PD servos + torque feedforward (ideal tracking)"
        if r.get("feedforward")
        else ("PD servos on the angles only (as the robot)")
    )
    sole = "the measured sole outline" if r.get("sole") == "measured" else "the thesis's rectangle"
    return f"Simulated: {r.get('run')}, {servos}, {sole}; naogait {__version__}."


def _params_text(g: GaitRun) -> str:
    from naogait.gait.io import dump_gait

    return dump_gait(g.traj.params, g.name)
