"""Hypothesis strategies: random valid gait parameter sets."""

from __future__ import annotations

import math

from hypothesis import strategies as st

from naogait.gait.params import GaitParams, Staged

_DEG = math.pi / 180.0


def staged(lo: float, hi: float) -> st.SearchStrategy[Staged]:
    f = st.floats(lo, hi, allow_nan=False)
    return st.builds(Staged, f, f, f)


@st.composite
def gait_params(draw: st.DrawFn, foot_angles: bool = True) -> GaitParams:
    T2 = draw(st.floats(0.3, 1.0))
    T1 = T2 * draw(st.floats(0.5, 4.0 / 3.0))
    T3 = T2 * draw(st.floats(0.5, 4.0 / 3.0))
    ns = draw(st.integers(2, 7))
    if ns == 2:  # no cruise step: T1 and T3 within 4/3 of their mean (docs/gait.md)
        T3 = min(max(T3, T1 / 2.0 + 1e-9), 2.0 * T1 - 1e-9)
    shortest = min(T1, T3) if ns == 2 else min(T1, T2, T3)
    Td = draw(st.floats(0.0, shortest - 0.06))
    ang = 3.0 * _DEG if foot_angles else 0.0
    return GaitParams(
        ns=ns,
        T1=T1,
        T2=T2,
        T3=T3,
        Td=Td,
        T_before=draw(st.floats(0.0, 0.5)),
        T_after=draw(st.floats(0.0, 0.5)),
        first_swing=draw(st.sampled_from(["left", "right"])),
        x_pini=draw(st.floats(-0.01, 0.01)),
        y_pini=draw(st.floats(-0.005, 0.005)),
        z_pini=draw(st.floats(0.26, 0.28)),
        lambda_pini=draw(st.floats(-3 * _DEG, 3 * _DEG)),
        mu_pini=draw(st.floats(-10 * _DEG, 10 * _DEG)),
        nu_pini=draw(st.floats(-3 * _DEG, 3 * _DEG)),
        dx_p=draw(st.floats(0.0, 0.045)),
        dy_p=draw(staged(0.0, 0.025)),
        dz_p=draw(staged(-0.004, 0.004)),
        dlambda_p=draw(staged(-4 * _DEG, 4 * _DEG)),
        dmu_p=draw(staged(-4 * _DEG, 4 * _DEG)),
        dnu_p=draw(staged(-4 * _DEG, 4 * _DEG)),
        y_fini=draw(st.floats(0.045, 0.06)),
        dy_f=draw(staged(0.0, 0.008)),
        dz_f=draw(staged(0.01, 0.03)),
        dlambda_f=draw(staged(-ang, ang)),
        dmu_f=draw(staged(-ang, ang)),
        dnu_f=draw(staged(-ang, ang)),
    )
