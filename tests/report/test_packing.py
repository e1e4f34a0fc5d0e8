"""Packed frames and scripts: round trips within half a quantisation step (property test),
per-channel steps, values beyond int32 refused, and the size they save on a smooth motion."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from naogait.report.packing import (
    POSE_STEPS,
    pack_frames,
    pack_text,
    unpack_frames,
    unpack_text,
)

finite = st.floats(-50.0, 50.0, allow_nan=False, width=32)


@settings(max_examples=40, deadline=None)
@given(arrays(np.float64, st.tuples(st.integers(1, 30), st.integers(1, 9)), elements=finite))
def test_frames_round_trip_within_half_a_step(a: np.ndarray) -> None:
    """Tolerance: half the step (1e-4 m), plus float rounding of the products."""
    back = unpack_frames(pack_frames(a, 1e-4))
    assert back.shape == a.reshape(len(a), -1).shape
    assert np.abs(back - a).max() <= 0.5e-4 + 1e-9


def test_per_channel_steps_repeat_over_a_frame() -> None:
    rng = np.random.default_rng(0)
    poses = rng.uniform(-1, 1, (20, 3, 7))  # 3 bodies of (x, y, z, qw, qx, qy, qz)
    p = pack_frames(poses, POSE_STEPS)
    assert p["n"] == 21 and p["q"] == list(POSE_STEPS) * 3  # type: ignore[operator]
    err = np.abs(unpack_frames(p).reshape(poses.shape) - poses)
    assert err[..., :3].max() <= 0.5e-4 + 1e-12 and err[..., 3:].max() <= 2.5e-4 + 1e-12


def test_beyond_int32_or_nan_is_refused() -> None:
    with pytest.raises(ValueError, match="int32"):
        pack_frames(np.array([[1e6]]), 1e-4)
    with pytest.raises(ValueError, match="int32"):
        pack_frames(np.array([[np.nan]]), 1e-4)


def test_a_smooth_motion_packs_three_times_smaller_than_float32() -> None:
    t = np.linspace(0, 10, 500)[:, None]
    a = np.c_[0.1 * t, 0.05 * np.sin(2 * np.pi * t), 0.3 + 0.01 * np.cos(4 * t)]
    size = len(str(pack_frames(a, 1e-4)["z"]))
    assert size < 0.3 * a.size * 4 * 4 / 3, size  # float32 as base64 (measured 21 %)


def test_text_round_trip() -> None:
    text = "export const x = 'three';\n" * 100
    assert unpack_text(pack_text(text)) == text and len(pack_text(text)) < len(text) / 5
