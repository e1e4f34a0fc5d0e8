"""Constants of the Nao V5: names, limits, symmetry, feet."""

from __future__ import annotations

import numpy as np
import pytest

from naogait.errors import JointLimitError, UnknownJointError
from naogait.model import constants as c
from naogait.model.posture import POSTURES


def test_joint_names_are_the_24_naoqi_joints() -> None:
    assert len(c.JOINT_NAMES) == 24 == len(set(c.JOINT_NAMES))
    assert set(c.JOINTS) == set(c.JOINT_NAMES)
    assert c.COUPLED_SLAVE not in c.MOTOR_NAMES and len(c.MOTOR_NAMES) == 23


def test_limits_and_rates_are_sane() -> None:
    assert np.all(c.LOWER < c.UPPER)
    assert np.all(c.MAX_VELOCITY > 0) and np.all(c.MAX_TORQUE > 0)
    for j in c.JOINTS.values():
        assert np.linalg.norm(j.axis) == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize("name", [n for n in c.JOINT_NAMES if n.startswith("L")])
def test_left_right_limits_are_mirror_images(name: str) -> None:
    """Roll/yaw ranges flip sign; pitch ranges match (tolerance 0.02 rad, the V5 data differ
    by up to 0.0094 rad between the ankles)."""
    left, right = c.JOINTS[name], c.JOINTS["R" + name[1:]]
    if "Pitch" in name:
        assert (right.lower, right.upper) == pytest.approx((left.lower, left.upper), abs=0.02)
    else:
        assert (right.lower, right.upper) == pytest.approx((-left.upper, -left.lower), abs=1e-9)


def test_fsrs_lie_inside_their_sole() -> None:
    for side in ("left", "right"):
        poly = c.sole_polygon(side)
        for name in c.FSR_NAMES[side]:
            x, y = c.FSR_POSITIONS[name]
            assert poly[:, 0].min() < x < poly[:, 0].max()
            assert poly[:, 1].min() < y < poly[:, 1].max()
    # the two feet mirror each other: left's outer (L) sensors are the right's outer (R) ones
    mirror = {"LFsrFL": "RFsrFR", "LFsrFR": "RFsrFL", "LFsrRL": "RFsrRR", "LFsrRR": "RFsrRL"}
    for a, b in mirror.items():
        (xl, yl), (xr, yr) = c.FSR_POSITIONS[a], c.FSR_POSITIONS[b]
        assert (xl, yl) == pytest.approx((xr, -yr), abs=1e-3)  # the V5 data differ by 0.6 mm


def test_unknown_joint_names_the_valid_ones() -> None:
    with pytest.raises(UnknownJointError) as err:
        c.joint_index("LKnee")
    assert "LKneePitch" in str(err.value) and err.value.joint == "LKnee"


def test_check_limits_reports_joint_time_value_and_range() -> None:
    q = np.tile(POSTURES["walk_init"], (3, 1))
    c.check_limits(q)
    q[2, c.joint_index("RKneePitch")] = 2.5
    with pytest.raises(JointLimitError) as err:
        c.check_limits(q, t=np.array([0.0, 0.01, 0.02]))
    e = err.value
    assert (e.joint, e.value, e.upper, e.time) == (
        "RKneePitch",
        2.5,
        c.JOINTS["RKneePitch"].upper,
        0.02,
    )
    assert "RKneePitch" in str(e) and "0.02" in str(e)
    q[2] = POSTURES["walk_init"]
    q[1, 0] = np.nan
    with pytest.raises(JointLimitError):
        c.check_limits(q)
