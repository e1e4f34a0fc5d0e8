"""Atomic output files: all or nothing, with the permissions a plain open() would give."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from naogait.errors import ParameterError
from naogait.files import write_atomic, write_atomic_bytes


def test_written_file_has_umask_permissions(tmp_path: Path) -> None:
    old = os.umask(0o027)
    try:
        f = write_atomic(tmp_path / "a.txt", "hello")
    finally:
        os.umask(old)
    assert f.read_text() == "hello"
    assert stat.S_IMODE(f.stat().st_mode) == 0o640
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]  # no temporary left


def test_failed_write_leaves_nothing(tmp_path: Path) -> None:
    with pytest.raises(TypeError):
        write_atomic_bytes(tmp_path / "b.bin", "not bytes")  # type: ignore[arg-type]
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(ParameterError, match="directory does not exist"):
        write_atomic(tmp_path / "missing" / "c.txt", "x")
