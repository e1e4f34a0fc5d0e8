"""The public API: every name in ``naogait.__all__`` resolves, typed objects, no stray names."""

from __future__ import annotations

import subprocess
import sys

import naogait as ng


def test_every_public_name_resolves() -> None:
    for name in ng.__all__:
        assert getattr(ng, name) is not None, name
    assert set(ng._API) | {"__version__"} == set(ng.__all__)


def test_import_naogait_does_not_load_mujoco() -> None:
    code = "import sys, naogait; assert 'mujoco' not in sys.modules; print(naogait.__version__)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ng.__version__


def test_wrong_types_are_refused_with_a_naogait_error() -> None:
    """Every public entry point names a wrong argument (ParameterError), never a bare
    AttributeError or KeyError from deep inside."""
    import numpy as np
    import pytest

    from naogait.model import fk

    calls = {
        "simulate(None)": lambda: ng.simulate(None),
        "simulate_batch(None)": lambda: ng.simulate_batch(None),
        "generate('x')": lambda: ng.generate("x"),
        "arm_fk(side='up')": lambda: fk.arm_fk(np.zeros(24), "up"),
        "leg_fk(support='middle')": lambda: fk.leg_fk(np.zeros(24), "middle"),
        "leg_fk(q='abc')": lambda: fk.leg_fk("abc", "left"),
        "gait_joints(None)": lambda: ng.gait_joints(None),
        "gait_dynamics(None, None)": lambda: ng.gait_dynamics(None, None),
        "model_stability(None, None)": lambda: ng.model_stability(None, None),
        "sim_stability(None, None)": lambda: ng.sim_stability(None, None),
        "run(None)": lambda: ng.run(None),
        "robustness_report(None)": lambda: ng.robustness_report(None),
        "load(None)": lambda: ng.load(None),
        "plan_to(None, ...)": lambda: ng.plan_to(None, (1.0, 0.0, 0.0)),
        "walk(to='x')": lambda: ng.walk(to="x"),
        "prepare(3)": lambda: ng.prepare(3),
        "export_naoqi(None, ...)": lambda: ng.export_naoqi(None, None, "naoqi", None),
        "export_engine(None, ...)": lambda: ng.export_engine(None, 1.0, None, "naoqi", None),
        "check_export(None, 4)": lambda: ng.check_export(None, 4.0),
        "replay_data(None)": lambda: ng.replay_data(None),
        "SimConfig(timestep='a')": lambda: ng.SimConfig(timestep="a"),
    }
    for name, call in calls.items():
        with pytest.raises(ng.ParameterError):
            call()
        assert name  # each case is named for the failure report


def test_no_public_name_is_a_submodule() -> None:
    """Importing ``naogait.X`` binds the module to the package's attribute ``X``: a public
    function of that name would be shadowed (``ng.walk`` became the walk module)."""
    import pkgutil

    subs = {m.name for m in pkgutil.iter_modules(ng.__path__)}
    assert not (subs & set(ng.__all__)), subs & set(ng.__all__)
