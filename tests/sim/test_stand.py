"""The robot released on the floor holds its initial walking posture."""

from __future__ import annotations

import numpy as np
import pytest

from naogait.errors import ParameterError
from naogait.model.posture import posture
from naogait.sim.model import SimModel
from naogait.sim.stand import stand


def test_walk_init_posture_stands_5_s_with_less_than_5_mm_drift(sim: SimModel) -> None:
    result = stand(posture("walk_init"), 5.0, sim)
    assert result.t[-1] == pytest.approx(5.0)
    assert not result.fell
    assert result.height_drift < 5e-3  # issue #2: < 5 mm
    assert result.max_tilt < np.radians(2.0)


def test_starts_with_soles_on_the_floor(sim: SimModel) -> None:
    """At release the torso height equals the FK torso height above the sole (1e-9 m)."""
    from naogait.model import fk

    q = posture("walk_init")
    result = stand(q, 0.01, sim)
    expected = fk.leg_fk(q[None], "right").T_sole_torso[0, 2, 3]
    assert result.torso_height[0] == pytest.approx(expected, abs=1e-9)


def test_bad_duration() -> None:
    with pytest.raises(ParameterError, match="duration"):
        stand(posture("walk_init"), float("nan"))
