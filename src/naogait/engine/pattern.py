"""The walk engine's pattern (robot code, like :mod:`naogait.engine.core`: plain Python for
the Nao's Python 2.7 and Python 3, no numpy): the linear inverted pendulum of the CoM and the
ZMP that steers its capture point. Lengths in m, times in s, omega in 1/s."""

import math

#: How far [m] beyond the soles' centroids a weight shift's ZMP may go.
ZMP_REACH = 0.03


def lipm_step(c, v, zmp, omega, dt):
    # type: (list[float], list[float], list[float], float, float) -> tuple[list[float], list[float]]
    """The CoM position ``c`` and velocity ``v`` (x, y) after ``dt`` [s] with the ZMP fixed at
    ``zmp`` (the LIPM's exact solution)."""
    ch, sh = math.cosh(omega * dt), math.sinh(omega * dt)
    c2, v2 = [0.0, 0.0], [0.0, 0.0]
    for i in range(2):
        d = c[i] - zmp[i]
        c2[i] = zmp[i] + d * ch + v[i] / omega * sh
        v2[i] = d * omega * sh + v[i] * ch
    return c2, v2


def dcm_zmp(c, v, omega, target, p_time, points):
    # type: (list[float], list[float], float, tuple[float, float], float, tuple[tuple[float, float], tuple[float, float]]) -> list[float]
    """The constant ZMP that brings the capture point c + v/omega to ``target`` in ``p_time``
    [s], kept within :data:`ZMP_REACH` of the box of the two soles' ZMP ``points``."""
    e = math.exp(omega * p_time)
    xi = [c[i] + v[i] / omega for i in range(2)]
    z = [(target[i] - xi[i] * e) / (1.0 - e) for i in range(2)]
    a, b = points
    lo = [min(a[i], b[i]) - ZMP_REACH for i in range(2)]
    hi = [max(a[i], b[i]) + ZMP_REACH for i in range(2)]
    return [max(lo[i], min(hi[i], z[i])) for i in range(2)]
