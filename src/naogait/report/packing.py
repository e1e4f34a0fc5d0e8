"""Compact arrays and scripts for the report's pages (the replay's frames, three.js).

A frame array (F frames of N channels) travels quantised to a fixed step (``scale``, in the
array's own unit: 0.1 mm for positions, 1e-4 for quaternion components, 0.01 N for forces),
as int32 differences between consecutive frames (smooth motion: mostly small numbers),
zlib-compressed, base64: 3-25x smaller than float32 (a walk's simulated poses 325 -> 91 KB
at 50 Hz, its planned ones 325 -> 12 KB). The browser decodes it
with its own ``DecompressionStream("deflate")`` (``replay_app.js``: ``unpackFloats``); the
quantisation error is at most ``scale / 2`` per value. Scripts travel zlib-compressed too
(three.js: 655 KB -> 162 KB) and are turned into modules in the page (``replay_html``).
"""

from __future__ import annotations

import base64
import zlib
from typing import Final

import numpy as np

#: Quantisation steps: lengths [m], forces [N]; a body pose (x, y, z [m], unit quaternion):
#: 0.1 mm and 5e-4 a component (0.06 deg).
LENGTH_STEP: Final = 1e-4
FORCE_STEP: Final = 0.01
POSE_STEPS: Final = (1e-4, 1e-4, 1e-4, 5e-4, 5e-4, 5e-4, 5e-4)


def pack_frames(a: np.ndarray, scale: float | tuple[float, ...]) -> dict[str, object]:
    """``a`` (F, ...) as ``{"n": channels per frame, "q": scale, "z": base64}``: values
    rounded to multiples of ``scale`` (same unit as ``a``; a tuple: one step per channel of a
    frame's last axis, repeated over the others), differenced over frames."""
    frames = np.asarray(a, dtype=float).reshape(len(a), -1)
    steps = np.resize(np.asarray(scale, dtype=float), frames.shape[1])
    q = np.rint(frames / steps)
    if np.abs(q).max(initial=0.0) >= 2**31 or not np.isfinite(q).all():
        raise ValueError(f"pack_frames: values beyond int32 at step {scale}")
    d = np.diff(q, axis=0, prepend=0.0).astype("<i4")
    z = base64.b64encode(zlib.compress(d.tobytes(), 9)).decode()
    q_json = [float(x) for x in steps] if isinstance(scale, tuple) else float(scale)
    return {"n": int(frames.shape[1]), "q": q_json, "z": z}


def unpack_frames(p: dict[str, object]) -> np.ndarray:
    """The inverse of :func:`pack_frames`: (F, n) float values (what the page decodes)."""
    raw = zlib.decompress(base64.b64decode(str(p["z"])))
    d = np.frombuffer(raw, dtype="<i4").reshape(-1, int(p["n"]))  # type: ignore[call-overload]
    return np.cumsum(d, axis=0, dtype=np.int64) * np.asarray(p["q"], dtype=float)


def pack_text(text: str) -> str:
    """A script's text zlib-compressed, base64 (the page inflates it)."""
    return base64.b64encode(zlib.compress(text.encode(), 9)).decode()


def unpack_text(b64: str) -> str:
    """The inverse of :func:`pack_text`."""
    return zlib.decompress(base64.b64decode(b64)).decode()


__all__ = [
    "FORCE_STEP",
    "LENGTH_STEP",
    "POSE_STEPS",
    "pack_frames",
    "pack_text",
    "unpack_frames",
    "unpack_text",
]
