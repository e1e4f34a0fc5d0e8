"""The online walk engine's row of the comparison (``naogait compare --engine``).

The engine has no plan, so the planned-walk columns (the gait's parameters, delta_w* of the
model ZMP, the thesis's figures, the coupled IK's orientation error) are empty; its simulated
walk fills the others: the outcome, distance and speed, the energy and charge from the
simulated torques (the same estimate as a gait's, docs/simulation.md), the servos held at
their torque limit (:func:`naogait.engine.export_checks.saturation`), and — with trials —
survival and push limits (:func:`naogait.engine.evaluate.engine_robustness`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from naogait.engine.motion import Command
from naogait.engine.params import EngineParams
from naogait.engine.run import EngineRun, run_engine
from naogait.model import constants as c
from naogait.sim.config import SimConfig
from naogait.sim.energy import Energy, energy_from_steps

#: How long the engine walks for its row [s] (after standing 0.5 s).
ROW_TIME = 10.0
#: The columns of a planned gait that an engine walk does not have.
PLANNED_ONLY = (
    "W1_dy_p_mm",
    "W2_dz_f_mm",
    "zmp_sim_vs_model_rms_mm",
    "zmp_margin_model_min_mm",
    "ik_error_max_deg",
    "thesis_F_eR_F_eL_mm",
    "thesis_gait",
    "double_support_charge_a_s",
)


def engine_energy(r: EngineRun, cfg: SimConfig) -> Energy:
    """Energy and charge of world 0 of an engine walk from its simulated actuator torques."""
    sim = r.sim
    n = int(r.run.n_steps[0])
    s, states = r.run.sensors[0, r.run.n_settle : n], r.run.states[0, r.run.n_settle : n]
    motors = np.flatnonzero(sim.ctrl_idx >= 0)
    tau = np.zeros((len(s), len(c.MOTOR_NAMES)))
    w = np.zeros_like(tau)
    act = sim.actuated
    tau[:, act] = np.stack([sim.sensor(s, f"{c.JOINT_NAMES[j]}_torque")[:, 0] for j in motors], 1)
    w[:, act] = states[:, 1 + sim.mj.nq + sim.qvel_idx[motors]]
    return energy_from_steps(tau, w, cfg.timestep, cfg.motors, cfg.substeps)


def engine_row_walk(
    commands: Sequence[Command], params: EngineParams | None = None, cfg: SimConfig | None = None
) -> EngineRun:
    """The engine's walk of its row, recorded (the report's replay draws it)."""
    return run_engine(commands, ROW_TIME + 0.5, params, cfg, record=True)


def engine_row(
    commands: Sequence[Command],
    name: str,
    params: EngineParams | None = None,
    cfg: SimConfig | None = None,
    run: EngineRun | None = None,
) -> dict[str, object]:
    """The comparison's row of the engine following ``commands`` for :data:`ROW_TIME` (its
    walk ``run`` when it has been simulated already: :func:`engine_row_walk`)."""
    from naogait.engine.export_checks import saturation

    cfg = cfg or SimConfig()
    params = params or EngineParams()
    r = run or engine_row_walk(commands, params, cfg)
    w = r.walk(0, cfg)
    e = engine_energy(r, cfg)
    x, y, yaw = w.final_pose
    walked = ROW_TIME + 0.5 if not w.fell else w.t_fall
    row: dict[str, object] = {
        "gait": name,
        "generator": "online engine",
        **{f"delta_w_{k}_{s}_mm": None for k in ("model", "sim", "fsr", "naoqisim") for s in "RL"},
        **dict.fromkeys(PLANNED_ONLY),
        "delta_k_sim_mm": [],
        "fsr_clipped_fraction": None,
        "servo_torque_over_limit": [str(p) for p in saturation(r, cfg)],
        "feedforward": False,
        "sole": cfg.sole,
        "run": "engine",
        "fell": w.fell,
        "t_fall_s": w.t_fall if w.fell else None,
        "duration_s": ROW_TIME + 0.5,
        "distance_m": math.hypot(x, y),
        "speed_m_s": math.hypot(x, y) / walked,
        "lateral_deviation_mm": abs(y) * 1e3,
        "heading_error_deg": math.degrees(yaw),
        "energy_j": e.total_energy,
        "energy_per_m_j": e.total_energy / math.hypot(x, y) if math.hypot(x, y) > 0.01 else None,
        "charge_a_s": e.total_charge,
        "leg_energy_j": float(e.energy[e.leg_motors].sum()),
        "swing_time_s": params.step_time,
        "steps": len(w.footsteps),
    }
    return row


__all__ = ["PLANNED_ONLY", "ROW_TIME", "engine_energy", "engine_row", "engine_row_walk"]
