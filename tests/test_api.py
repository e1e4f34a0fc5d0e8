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
