"""Validation of gait parameters, gait files (TOML) and the packaged presets."""

from __future__ import annotations

import math
from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings

from naogait.errors import GaitFileError, InfeasibleGaitError, ParameterError
from naogait.gait import feasibility
from naogait.gait.io import dump_gait, load_spec, params_from_dict, spec_from_dict
from naogait.gait.params import GaitParams, Staged
from naogait.gait.presets import PRESETS, load
from naogait.gait.trajectory import generate
from tests.gait.strategies import gait_params


@pytest.mark.parametrize(
    ("changes", "name"),
    [
        ({"ns": 0}, "ns"),
        ({"ns": 1}, "ns"),
        ({"ns": 2.5}, "ns"),
        ({"ns": True}, "ns"),
        ({"T1": 0.0}, "T1"),
        ({"T2": -0.5}, "T2"),
        ({"T3": math.nan}, "T3"),
        ({"T1": 0.7}, "T1"),  # > 4/3 T2: the pelvis would go backwards
        ({"Td": 0.48}, "Td"),
        ({"Td": -0.1}, "Td"),
        ({"T_before": -1.0}, "T_before"),
        ({"dx_p": -0.01}, "dx_p"),
        ({"dx_p": math.inf}, "dx_p"),
        ({"z_pini": 0.0}, "z_pini"),
        ({"y_fini": 0.03}, "y_fini"),
        ({"dy_p": -0.01}, "dy_p.start"),
        ({"dy_f": Staged(0.0, -0.01, 0.0)}, "dy_f.cruise"),
        ({"dz_f": 0.0}, "dz_f.start"),
        ({"dz_p": Staged(0.0, math.nan, 0.0)}, "dz_p.cruise"),
        ({"mu_pini": 1.0}, "mu_pini"),
        ({"dmu_f": 0.9}, "dmu_f"),
        ({"first_swing": "both"}, "first_swing"),
        ({"x_pini": "0"}, "x_pini"),
    ],
)
def test_every_validation_rule_names_its_parameter(changes: dict, name: str) -> None:
    with pytest.raises(ParameterError) as err:
        GaitParams(**changes)
    assert err.value.name == name
    assert str(err.value).startswith(name)


def test_unreachable_step_names_dx_p() -> None:
    with pytest.raises(ParameterError, match="dx_p") as err:
        feasibility.check(generate(GaitParams(dx_p=0.2)))
    assert "reaches 202.9 mm" in str(err.value)


def test_too_high_pelvis_names_z_pini() -> None:
    with pytest.raises(ParameterError, match="z_pini"):
        feasibility.check(generate(GaitParams(z_pini=0.30)))


def test_foot_rotation_into_the_floor_names_the_rotation() -> None:
    """A 17 deg foot pitch with a 2 mm lift digs a sole corner 25.5 mm into the floor: the
    pitch is named (no lift of the default 15 mm clears it)."""
    p = GaitParams(dz_f=Staged(0.002, 0.002, 0.002), dmu_f=Staged(0.3, 0.3, 0.3))
    with pytest.raises(InfeasibleGaitError, match=r"^dmu_f = 0.3: a sole corner goes 25.5"):
        feasibility.check(generate(p))


def test_too_low_lift_for_a_small_rotation_names_the_lift() -> None:
    p = GaitParams(dz_f=Staged(0.001, 0.001, 0.001), dmu_f=Staged(0.05, 0.05, 0.05))
    with pytest.raises(InfeasibleGaitError, match=r"^dz_f"):
        feasibility.check(generate(p))


def test_unknown_and_malformed_keys_in_files() -> None:
    with pytest.raises(ParameterError, match=r"unknown key.*valid keys: ns, T1"):
        params_from_dict({"ns": 4, "T5": 0.5})
    with pytest.raises(ParameterError, match="start, cruise, stop"):
        params_from_dict({"dy_p": {"start": 1.0, "cruise": 2.0}})
    with pytest.raises(ParameterError, match="must be a number"):
        params_from_dict({"dx_p": "fifty"})
    with pytest.raises(ParameterError, match="units"):
        params_from_dict({"units": "inches"})


def test_bad_files(tmp_path: Path) -> None:
    with pytest.raises(GaitFileError, match="does not exist"):
        load_spec(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("ns = [")
    with pytest.raises(GaitFileError, match="not valid TOML"):
        load_spec(bad)
    with pytest.raises(ParameterError, match="valid presets: elementary"):
        load("walk-fast")


def _partial(data: dict) -> GaitParams:
    """A gait file that names some parameters and inherits the others."""
    return spec_from_dict({"base": "aldebaran", **data}, "test.toml").params


def test_thesis_units_convert_to_si() -> None:
    p = _partial({"dx_p": 50, "mu_pini": 10, "dy_p": {"start": 1, "cruise": 2, "stop": 3}})
    assert p.dx_p == pytest.approx(0.05, rel=1e-15)
    assert p.mu_pini == pytest.approx(math.radians(10), rel=1e-15)
    assert p.dy_p == Staged(0.001, 0.002, 0.003)
    assert _partial({"units": "si", "dx_p": 0.05}).dx_p == 0.05


@settings(max_examples=50, deadline=None)
@given(gait_params())
def test_toml_round_trip(p: GaitParams) -> None:
    for units in ("thesis", "si"):
        import tomllib

        back = params_from_dict(tomllib.loads(dump_gait(p, units=units)))
        for f in fields(GaitParams):
            a, b = getattr(p, f.name), getattr(back, f.name)
            if isinstance(a, Staged):
                assert np.allclose(a.values(), b.values(), rtol=1e-9, atol=1e-15)
            elif isinstance(a, float):
                assert b == pytest.approx(a, rel=1e-9, abs=1e-15)
            else:
                assert a == b


@pytest.mark.parametrize("name", PRESETS)
def test_each_preset_loads_samples_is_feasible_and_plots(name: str, tmp_path: Path) -> None:
    from naogait.report.figures import save
    from naogait.report.gait_figures import gait_figure

    spec = load(name)
    params, meta = spec.params, {"name": spec.name}
    assert meta["name"] == name
    traj = generate(params)
    feasibility.check(traj)
    # 100 Hz from 0 to the end, the end included (fast's 9.721 s ends off the 10-ms grid)
    assert traj.t[0] == 0.0 and abs(traj.t[-1] - params.duration) < 1e-12
    assert len(traj.t) == int(np.floor(params.duration * 100 + 1e-9)) + 1 + (
        not np.isclose(params.duration * 100, round(params.duration * 100))
    )
    assert np.all(np.diff(traj.t) <= 0.01 + 1e-12)
    out = save(gait_figure(traj, name), tmp_path / "g.png")
    assert out.stat().st_size > 10_000


def test_chapter_7_gaits_walk_one_metre_in_the_same_time() -> None:
    gaits = {n: load(n).params for n in ("aldebaran", "double-support", "optimized")}
    assert {round(g.distance, 6) for g in gaits.values()} == {1.001}
    assert len({g.duration for g in gaits.values()}) == 1
    assert gaits["aldebaran"].Td == 0.0 and gaits["double-support"].Td > 0.0
    opt = gaits["optimized"]
    assert opt.dy_p.cruise == pytest.approx(0.0412097, abs=1e-12)  # W1, Table 7.3
    assert opt.dz_f.cruise == pytest.approx(0.0234897, abs=1e-12)  # W2, Table 7.3
