# mypy: disable-error-code="untyped-decorator"
"""Compiled (Numba) Newton-Euler kernel: the same recursion as :mod:`.newton_euler`, per sample.

The vectorised NumPy recursion costs about 10 us per sample, dominated by NumPy's per-call
overhead on small arrays; this kernel runs the fixed tree in compiled, allocation-free code.
It is compiled on first use and cached on disk (``cache=True``), so later processes load it in
a fraction of a second. Inputs use the flat per-body tree of
:attr:`naogait.dynamics.rooted_tree.RootedTree.flat`.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline="always", fastmath=True)
def _cross(out: np.ndarray, a: np.ndarray, b: np.ndarray) -> None:  # pragma: no cover
    x = a[1] * b[2] - a[2] * b[1]
    y = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]
    out[0], out[1] = x, y


@njit(cache=True, inline="always", fastmath=True)
def _mv(out: np.ndarray, R: np.ndarray, v: np.ndarray) -> None:  # pragma: no cover
    for i in range(3):
        out[i] = R[i, 0] * v[0] + R[i, 1] * v[1] + R[i, 2] * v[2]


@njit(cache=True, inline="always", fastmath=True)
def _mtv(out: np.ndarray, R: np.ndarray, v: np.ndarray) -> None:  # pragma: no cover
    for i in range(3):
        out[i] = R[0, i] * v[0] + R[1, i] * v[1] + R[2, i] * v[2]


@njit(cache=True, fastmath=True, nogil=True)
def rnea(  # pragma: no cover - compiled
    trees_parent: np.ndarray,
    trees_joint: np.ndarray,
    trees_a: np.ndarray,
    trees_axis: np.ndarray,
    trees_s: np.ndarray,
    trees_b: np.ndarray,
    trees_mass: np.ndarray,
    trees_com: np.ndarray,
    trees_inertia: np.ndarray,
    tree_of: np.ndarray,
    R0: np.ndarray,
    p0: np.ndarray,
    cq: np.ndarray,
    sq: np.ndarray,
    qd: np.ndarray,
    qdd: np.ndarray,
    g: np.ndarray,
) -> tuple:  # type: ignore[type-arg]
    """Fixed-root inverse dynamics for N samples; bodies in BFS order, body 0 the root.

    ``trees_*`` stack the flat trees (one per support foot, leading axis) and ``tree_of[k]``
    picks sample k's tree; ``cq``, ``sq`` are the cosines and sines of the joint angles.
    Returns tau (N, 24), ground force (N, 3), ground moment about the world origin (N, 3),
    COM (N, 3), COM acceleration (N, 3), angular-momentum rate about the COM (N, 3).
    """
    n, nb = cq.shape[0], trees_parent.shape[1]
    tau = np.zeros((n, cq.shape[1]))
    F_out, M_out = np.zeros((n, 3)), np.zeros((n, 3))
    C_out, A_out, H_out = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3))
    R = np.zeros((nb, 3, 3))
    Rrel = np.zeros((3, 3))
    p, w, al, ac = np.zeros((nb, 3)), np.zeros((nb, 3)), np.zeros((nb, 3)), np.zeros((nb, 3))
    o, z, cb, acb = np.zeros((nb, 3)), np.zeros((nb, 3)), np.zeros((nb, 3)), np.zeros((nb, 3))
    nc, Fs, Ns = np.zeros((nb, 3)), np.zeros((nb, 3)), np.zeros((nb, 3))
    t1, t2, t3, r, v = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3)
    cm, am, h = np.zeros(3), np.zeros(3), np.zeros(3)
    for k in range(n):
        tr = tree_of[k]
        parent, joint, a, axis = trees_parent[tr], trees_joint[tr], trees_a[tr], trees_axis[tr]
        s, b, mass, com = trees_s[tr], trees_b[tr], trees_mass[tr], trees_com[tr]
        inertia = trees_inertia[tr]
        total = mass.sum()
        R[0] = R0[k]
        p[0] = p0[k]
        w[0, :] = 0.0
        al[0, :] = 0.0
        ac[0, :] = 0.0
        for i in range(1, nb):
            pa = parent[i]
            _mv(t1, R[pa], a[i])
            for j in range(3):
                o[i, j] = p[pa, j] + t1[j]
            _mv(z[i], R[pa], axis[i])
            ct, st = cq[k, joint[i]], s[i] * sq[k, joint[i]]
            x, y, zz = axis[i, 0], axis[i, 1], axis[i, 2]
            C = 1.0 - ct
            Rrel[0, 0] = ct + x * x * C
            Rrel[0, 1] = x * y * C - zz * st
            Rrel[0, 2] = x * zz * C + y * st
            Rrel[1, 0] = y * x * C + zz * st
            Rrel[1, 1] = ct + y * y * C
            Rrel[1, 2] = y * zz * C - x * st
            Rrel[2, 0] = zz * x * C - y * st
            Rrel[2, 1] = zz * y * C + x * st
            Rrel[2, 2] = ct + zz * zz * C
            for u in range(3):
                for vv in range(3):
                    R[i, u, vv] = (
                        R[pa, u, 0] * Rrel[0, vv]
                        + R[pa, u, 1] * Rrel[1, vv]
                        + R[pa, u, 2] * Rrel[2, vv]
                    )
            sqd = s[i] * qd[k, joint[i]]
            sqdd = s[i] * qdd[k, joint[i]]
            for j in range(3):
                t1[j] = z[i, j] * sqd
                w[i, j] = w[pa, j] + t1[j]
            _cross(t2, w[pa], t1)
            for j in range(3):
                al[i, j] = al[pa, j] + z[i, j] * sqdd + t2[j]
                r[j] = o[i, j] - p[pa, j]
            _cross(t1, al[pa], r)
            _cross(t2, w[pa], r)
            _cross(t3, w[pa], t2)
            for j in range(3):
                v[j] = ac[pa, j] + t1[j] + t3[j]  # acceleration of the joint origin
            _mv(r, R[i], b[i])
            _cross(t1, al[i], r)
            _cross(t2, w[i], r)
            _cross(t3, w[i], t2)
            for j in range(3):
                p[i, j] = o[i, j] + r[j]
                ac[i, j] = v[j] + t1[j] + t3[j]
        cm[:] = 0.0
        am[:] = 0.0
        for i in range(nb):
            _mv(r, R[i], com[i])
            _cross(t1, al[i], r)
            _cross(t2, w[i], r)
            _cross(t3, w[i], t2)
            for j in range(3):
                cb[i, j] = p[i, j] + r[j]
                acb[i, j] = ac[i, j] + t1[j] + t3[j]
                Fs[i, j] = mass[i] * (acb[i, j] - g[j])
                cm[j] += mass[i] * cb[i, j]
                am[j] += mass[i] * acb[i, j]
            # n = R (I (R^T alpha)) + omega x R (I (R^T omega))
            _mtv(t1, R[i], al[i])
            _mv(t2, inertia[i], t1)
            _mv(t3, R[i], t2)
            _mtv(t1, R[i], w[i])
            _mv(t2, inertia[i], t1)
            _mv(t1, R[i], t2)
            _cross(t2, w[i], t1)
            for j in range(3):
                nc[i, j] = t3[j] + t2[j]
            _cross(t1, cb[i], Fs[i])
            for j in range(3):
                Ns[i, j] = nc[i, j] + t1[j]
        for i in range(nb - 1, 0, -1):
            pa = parent[i]
            _cross(t1, o[i], Fs[i])
            tau[k, joint[i]] = s[i] * (
                z[i, 0] * (Ns[i, 0] - t1[0])
                + z[i, 1] * (Ns[i, 1] - t1[1])
                + z[i, 2] * (Ns[i, 2] - t1[2])
            )
            for j in range(3):
                Fs[pa, j] += Fs[i, j]
                Ns[pa, j] += Ns[i, j]
        for j in range(3):
            cm[j] /= total
            am[j] /= total
        h[:] = 0.0
        for i in range(nb):
            for j in range(3):
                r[j] = cb[i, j] - cm[j]
                t2[j] = mass[i] * acb[i, j]
            _cross(t1, r, t2)
            for j in range(3):
                h[j] += nc[i, j] + t1[j]
        for j in range(3):
            F_out[k, j], M_out[k, j], C_out[k, j] = Fs[0, j], Ns[0, j], cm[j]
            A_out[k, j], H_out[k, j] = am[j], h[j]
    return tau, F_out, M_out, C_out, A_out, H_out
