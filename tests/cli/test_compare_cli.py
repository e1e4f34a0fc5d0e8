"""The main job: ``naogait compare`` and its report."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from naogait.cli.main import main


@pytest.mark.slow
def test_compare_default_gaits_in_the_thesis_conditions(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """The thesis's sole (the rectangle) and servos that track (the torque feedforward, as
    Webots's motors): its orderings, like with like."""
    argv = ["compare", "--out", str(tmp_path), "--json", "--trials", "0"]
    assert main([*argv, "--sole", "thesis", "--feedforward"]) == 0
    info = json.loads(capsys.readouterr().out)
    rows = {r["gait"]: r for r in info["rows"]}
    assert set(rows) == {"aldebaran", "double-support", "optimized", "fast"}
    fast = rows.pop("fast")  # the search's fastest gait (docs/optimization.md)
    assert fast["fell"] is False and fast["speed_m_s"] > 0.095  # measured 0.103 m/s (default sim)
    for r in rows.values():
        assert r["fell"] is False and r["distance_m"] > 0.7
        assert len(r["delta_k_sim_mm"]) > 20
    # the model-ZMP ordering of the thesis (Table 7.3), as measured
    model = {g: r["delta_w_model_R_mm"] + r["delta_w_model_L_mm"] for g, r in rows.items()}
    assert model["aldebaran"] > model["double-support"] > model["optimized"]
    # ... and the simulation's: aldebaran first, the two double-support gaits tied within
    # 1 mm of summed delta_w* (measured 77.1 and 77.2 mm; docs/stability.md), each within 10 mm
    # RMS of its planned ZMP (measured 4.6-5.6)
    sim = {g: r["delta_w_sim_R_mm"] + r["delta_w_sim_L_mm"] for g, r in rows.items()}
    assert sim["aldebaran"] > max(sim["double-support"], sim["optimized"]) + 5.0
    assert abs(sim["double-support"] - sim["optimized"]) < 1.0
    for r in rows.values():
        assert r["zmp_sim_vs_model_rms_mm"] < 10.0
        assert r["servo_torque_over_limit"] == [] and r["sole"] == "thesis"
    # the thesis's figures, as it computed them: from naoqisim's FSR values (measured means
    # 47.3, 30.7, 30.6 mm against the thesis's 43.9, 37.5, 30.8)
    naoqi = {g: r["delta_w_naoqisim_R_mm"] + r["delta_w_naoqisim_L_mm"] for g, r in rows.items()}
    assert naoqi["aldebaran"] > naoqi["double-support"] and naoqi["aldebaran"] > naoqi["optimized"]
    assert rows["aldebaran"]["thesis_gait"] == "aldebaran"
    assert "naoqisim" in info["explanation"] and "contact ZMP" in info["explanation"]
    page = (tmp_path / "index.html").read_text()
    assert page.count("data:image/png;base64,") == 2 and "Table 7.3" in page  # indices, charge
    for name in rows:  # a card per gait: ZMP, joints, torques, energy, postures (no trials)
        card = (tmp_path / "gaits" / f"{name}.html").read_text()
        assert card.count("data:image/png;base64,") == 5


def test_over_limit_names_the_saturating_motors() -> None:
    """The oscillating gait (chapter 6, no double support) asks the ankle rolls for about
    5 N m against their 3.35 N m."""
    from naogait.gait.presets import load
    from naogait.gait.trajectory import generate
    from naogait.kinematics.joints import gait_joints
    from naogait.report.compare import over_limit

    found = over_limit(gait_joints(generate(load("oscillating").params)))
    assert any(f.startswith("LAnkleRoll ") and f.endswith("/3.35 N m") for f in found)
    assert over_limit(gait_joints(generate(load("aldebaran").params))) == []


@pytest.mark.slow
def test_compare_with_feedforward(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """With the torque feedforward and the thesis's rectangle (the thesis's conditions) the
    simulated walks follow their plan within 10 mm RMS (measured 4.6-6.0 mm)."""
    argv = ["compare", "aldebaran", "double-support", "--feedforward", "--sole", "thesis"]
    assert main([*argv, "--json", "--trials", "0", "--out", str(tmp_path)]) == 0
    info = json.loads(capsys.readouterr().out)
    assert all(r["feedforward"] is True and r["sole"] == "thesis" for r in info["rows"])
    assert all(r["zmp_sim_vs_model_rms_mm"] < 10.0 for r in info["rows"])
