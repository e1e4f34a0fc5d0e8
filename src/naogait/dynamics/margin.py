"""Support polygons and the signed distance of the ZMP to their boundary.

Positive inside (distance to the nearest edge), negative outside (minus the distance to the
polygon). Single support: the sole rectangle of the standing foot; double support: the convex
hull of both soles. Vectorised over samples.
"""

from __future__ import annotations

import numpy as np

from naogait.model import constants as c


def sole_corners(
    T_world_sole: np.ndarray, side: c.Side, R_world_floor: np.ndarray | None = None
) -> np.ndarray:
    """Sole rectangle corners in floor coordinates (the world's x, y on a flat floor;
    ``R_world_floor`` the floor frame otherwise), (N, 4, 2) [m] (CCW)."""
    local = np.c_[c.sole_polygon(side), np.zeros(4), np.ones(4)]
    pts = np.einsum("nij,kj->nki", T_world_sole[:, :3, :], local)
    if R_world_floor is not None:
        pts = pts @ R_world_floor
    return pts[:, :, :2]


def sole_centroid(
    T_world_sole: np.ndarray, side: c.Side, R_world_floor: np.ndarray | None = None
) -> np.ndarray:
    """Centroid of the sole rectangle in floor coordinates, (N, 2) [m]."""
    return sole_corners(T_world_sole, side, R_world_floor).mean(axis=1)


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    t = np.clip(
        np.einsum("n...i,n...i->n...", p - a, ab)
        / np.maximum(np.einsum("n...i,n...i->n...", ab, ab), 1e-300),
        0.0,
        1.0,
    )
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def signed_distance(points: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """Signed distance of points (N, 2) to convex polygons given by ANY set of their vertices
    (N, K, 2) (the hull is found per sample: an edge (i, j) belongs to it when all vertices lie
    on one side of it). Returns (N,) [m]."""
    k = vertices.shape[1]
    i, j = np.triu_indices(k, 1)
    a, b = vertices[:, i], vertices[:, j]  # (N, E, 2) candidate edges
    normal = np.stack([-(b - a)[..., 1], (b - a)[..., 0]], axis=-1)
    length = np.linalg.norm(normal, axis=-1)
    normal = normal / np.maximum(length, 1e-300)[..., None]
    side = (
        np.einsum("nei,nki->nek", normal, vertices) - np.einsum("nei,nei->ne", normal, a)[..., None]
    )
    pos, neg = (side >= -1e-12).all(axis=2), (side <= 1e-12).all(axis=2)
    hull = (pos | neg) & (length > 1e-12)
    inward = np.where(pos, 1.0, -1.0)[..., None] * normal
    d_line = np.einsum("nei,nei->ne", inward, points[:, None] - a)
    inside_d = np.where(hull, d_line, np.inf).min(axis=1)
    seg = np.where(hull, _segment_distance(points[:, None], a, b), np.inf).min(axis=1)
    return np.where(inside_d >= 0.0, inside_d, -seg)
