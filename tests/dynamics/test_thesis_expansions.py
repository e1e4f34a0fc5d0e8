"""The thesis's printed sample expansions as regression tests of its recursion (B.1)-(B.6),
in its own units and conventions (mm, primed data, ^0p''_0 = (0, 0, -g)). Tolerance 1e-9
relative; the printed numeric test vector to its 8 printed digits."""

from __future__ import annotations

import numpy as np
import pytest

from naogait.dynamics.thesis_recursion import thesis_forward

rng = np.random.default_rng(12)
TH, DTH, DDTH = (
    rng.uniform(-1.5, 1.5, (50, 4)),
    rng.normal(0, 2, (50, 4)),
    rng.normal(0, 5, (50, 4)),
)


@pytest.fixture(params=[9.81, 9810.0], ids=["g=9.81", "g=9810"])
def out(request: pytest.FixtureRequest) -> tuple[float, dict]:
    return request.param, thesis_forward(TH, DTH, DDTH, request.param)


def test_b255_b256(out: tuple[float, dict]) -> None:
    g, o = out
    s1, c1, s2, c2 = np.sin(TH[:, 0]), np.cos(TH[:, 0]), np.sin(TH[:, 1]), np.cos(TH[:, 1])
    assert o["p_dd"][0] == pytest.approx(np.c_[-g * s1, -g * c1, 0 * s1], rel=1e-9, abs=1e-9)
    assert o["p_dd"][1] == pytest.approx(
        np.c_[-g * c2 * s1, g * s1 * s2, g * c1], rel=1e-9, abs=1e-9
    )


def test_b257(out: tuple[float, dict]) -> None:
    g, o = out
    t1, t2, t3 = TH[:, 0], TH[:, 1], TH[:, 2]
    d1, d2 = DTH[:, 0], DTH[:, 1]
    dd1, dd2 = DDTH[:, 0], DDTH[:, 1]
    s1, c1, s2, c2, s3, c3 = (
        np.sin(t1),
        np.cos(t1),
        np.sin(t2),
        np.cos(t2),
        np.sin(t3),
        np.cos(t3),
    )
    A = 102.9 * c2 * s2 * d1**2 + 102.9 * dd2 + g * s1 * s2
    B = 102.9 * d1**2 * c2**2 + 102.9 * d2**2 + g * s1 * c2
    expected = np.c_[
        s3 * A - c3 * B, s3 * B + c3 * A, g * c1 - 102.9 * dd1 * c2 + 205.8 * d1 * d2 * s2
    ]
    assert o["p_dd"][2] == pytest.approx(expected, rel=1e-9, abs=1e-7)


def test_b267_and_3_2(out: tuple[float, dict]) -> None:
    g, o = out
    t1, d1, dd1 = TH[:, 0], DTH[:, 0], DDTH[:, 0]
    s_dd = np.c_[
        32.39 * d1**2 - 3.3 * dd1 - g * np.sin(t1),
        -3.3 * d1**2 - 32.39 * dd1 - g * np.cos(t1),
        0 * t1,
    ]
    assert o["s_dd"][0] == pytest.approx(s_dd, rel=1e-9, abs=1e-9)
    f = np.c_[
        5.5658976 * d1**2 - 0.567072 * dd1 - 0.17184 * g * np.sin(t1),
        -0.567072 * d1**2 - 5.5658976 * dd1 - 0.17184 * g * np.cos(t1),
        0 * t1,
    ]
    assert o["f_hat"][0] == pytest.approx(f, rel=1e-9, abs=1e-9)  # (3.2)


def test_3_14() -> None:
    d1, dd1 = DTH[:, 0], DDTH[:, 0]
    o = thesis_forward(TH, DTH, DDTH, 9.81)
    expected = np.c_[
        0.0000058750501921 * d1**2 + 0.00013913327712 * dd1,
        0.00013913327712 * d1**2 - 0.0000058750501921 * dd1,
        0.00026930202148 * dd1,
    ]
    assert o["n_hat"][0] == pytest.approx(expected, rel=1e-9, abs=1e-15)


def test_b268(out: tuple[float, dict]) -> None:
    g, o = out
    t1, t2 = TH[:, 0], TH[:, 1]
    d1, d2, dd1, dd2 = DTH[:, 0], DTH[:, 1], DDTH[:, 0], DDTH[:, 1]
    s1, c1, s2, c2 = np.sin(t1), np.cos(t1), np.sin(t2), np.cos(t2)
    expected = np.c_[
        0.29 * dd1 * c2
        - 6.85 * d1**2 * c2**2
        - 0.45 * dd2
        + 0.225 * d1**2 * np.sin(2 * t2)
        - 6.85 * d2**2
        - g * c2 * s1,
        6.85 * dd2
        - 0.45 * d1**2 * s2**2
        + 3.425 * d1**2 * np.sin(2 * t2)
        - 0.29 * dd1 * s2
        - 0.45 * d2**2
        + g * s1 * s2,
        g * c1
        - 6.85 * dd1 * c2
        + 0.45 * dd1 * s2
        - 0.29 * d1**2
        + 0.9 * d1 * d2 * c2
        + 13.7 * d1 * d2 * s2,
    ]
    assert o["s_dd"][1] == pytest.approx(expected, rel=1e-9, abs=1e-7)


def test_printed_numeric_vector() -> None:
    """theta_1 = 0.3, dtheta_1 = 0.5, ddtheta_1 = -0.2 (dynamics.md): f_hat_1 and n_hat_1."""
    th = np.array([[0.3, 0, 0, 0]])
    d = np.array([[0.5, 0, 0, 0]])
    dd = np.array([[-0.2, 0, 0, 0]])
    assert thesis_forward(th, d, dd, 9.81)["f_hat"][0][0] == pytest.approx(
        [1.00671549, -0.63904735, 0.0], abs=5e-9
    )
    assert thesis_forward(th, d, dd, 9810.0)["f_hat"][0][0] == pytest.approx(
        [-496.66841779, -1609.48745716, 0.0], abs=5e-8
    )
    assert thesis_forward(th, d, dd, 9.81)["n_hat"][0][0] == pytest.approx(
        [-2.63578929e-5, 3.59583293e-5, -5.38604043e-5], abs=5e-14
    )
