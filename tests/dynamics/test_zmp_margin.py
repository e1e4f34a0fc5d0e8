"""ZMP margin, double-support split, gait dynamics and the ``zmp`` CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest

from naogait.cli.main import main
from naogait.dynamics import margin
from naogait.dynamics.gait_dynamics import gait_dynamics
from naogait.gait.presets import load
from naogait.gait.trajectory import PHASES, generate
from naogait.kinematics.joints import gait_joints


def test_signed_distance_of_a_square() -> None:
    sq = np.array([[[0, 0], [1, 0], [1, 1], [0, 1]]], float)
    pts = np.array([[0.5, 0.5], [0.9, 0.5], [1.5, 0.5], [2.0, 2.0], [0.5, -0.25]])
    d = margin.signed_distance(pts, np.repeat(sq, len(pts), axis=0))
    assert d == pytest.approx([0.5, 0.1, -0.5, -np.sqrt(2), -0.25], abs=1e-12)


def test_hull_of_two_soles_is_used_in_double_support() -> None:
    """A point between two disjoint rectangles is inside their convex hull."""
    a = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    b = a + np.array([3.0, 0.0])
    d = margin.signed_distance(np.array([[2.0, 0.5]]), np.concatenate([a, b])[None])
    assert d[0] == pytest.approx(0.5, abs=1e-12)


def test_gait_dynamics_of_the_double_support_gait() -> None:
    traj = generate(load("double-support").params)
    jt = gait_joints(traj)
    d = gait_dynamics(traj, jt)
    assert np.abs(d.zmp - d.zmp_centroidal).max() < 1e-9
    share = d.load[:, 0]
    assert np.all(share[traj.phase == PHASES.index("left")] == 1.0)
    assert np.all(share[traj.phase == PHASES.index("right")] == 0.0)
    double = traj.phase == PHASES.index("double")
    assert np.any((share[double] > 0.0) & (share[double] < 1.0))
    assert d.load.sum(axis=1) == pytest.approx(1.0)
    total = np.einsum("nf,nfi->ni", d.load, d.foot_zmp)
    assert total == pytest.approx(d.zmp, abs=1e-12)
    assert d.margin.min() > 0.0  # the model ZMP stays in the support polygon


def test_zmp_cli(capsys: pytest.CaptureFixture[str], tmp_path) -> None:
    png = tmp_path / "z.png"
    assert main(["zmp", "aldebaran", "--plot", str(png), "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["zmp_forms_max_difference_m"] < 1e-9
    assert info["zmp_margin_min_m"] < 0.0 < info["zmp_margin_mean_m"]
    assert png.stat().st_size > 10_000
