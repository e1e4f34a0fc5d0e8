"""An export folder is one consistent unit: its files, then a manifest written last.

``manifest.json`` lists every file of the export (bytes and SHA-256), the naogait version,
the gait's digest, the floor it was planned on, the mode (open or closed loop), the checks
and every check the export was forced past. It is written last and atomically, after the
previous manifest was removed: a folder whose export was interrupted has no manifest, and the
robot scripts (:func:`naogait.export.guard.verify_manifest`) refuse to move without one that
matches. ``--force`` into a folder of an earlier export removes that export's stale files
(naogait's own names only: recordings and logs, which are the user's data, stay).
"""

from __future__ import annotations

import fnmatch
import hashlib
import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Final

from naogait.export.guard import MANIFEST
from naogait.files import write_atomic

#: The file names an export writes (glob patterns): what ``--force`` may remove.
NAOGAIT_FILES: Final = (
    "walk.json",
    "control.json",
    "engine.json",
    "excitation.json",
    "joints.csv",
    "naogait_control.py",
    "naogait_guard.py",
    "naogait_engine/*.py",
    "play_walk_*.py",
    "play_engine_*.py",
    "excite_*.py",
    MANIFEST,
)
#: The one sub-folder an export writes (the engine's robot code).
SUBDIRS: Final = ("naogait_engine",)


def is_naogait_file(name: str) -> bool:
    return any(fnmatch.fnmatchcase(name, p) for p in NAOGAIT_FILES)


def digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def write_export(out: Path, files: Mapping[str, str], info: Mapping[str, Any]) -> list[Path]:
    """Write ``files`` (name -> text) into ``out`` (created if missing), remove naogait's
    files of an earlier export that are not among them, then write the manifest with
    ``info``. Returns the written paths, the manifest last."""
    out.mkdir(parents=True, exist_ok=True)
    (out / MANIFEST).unlink(missing_ok=True)  # the folder is not a valid export until the end
    for name in files:
        (out / name).parent.mkdir(exist_ok=True)  # naogait_engine/ (one level, SUBDIRS)
    written = [write_atomic(out / name, text) for name, text in files.items()]
    for old in [
        *out.iterdir(),
        *(p for d in SUBDIRS if (out / d).is_dir() for p in (out / d).iterdir()),
    ]:
        name = old.relative_to(out).as_posix()
        if old.is_file() and is_naogait_file(name) and name not in files:
            old.unlink()
    for d in SUBDIRS:
        if (out / d).is_dir() and not any((out / d).iterdir()):
            (out / d).rmdir()
    entries = {
        name: {"bytes": len(text.encode()), "sha256": digest(text)} for name, text in files.items()
    }
    manifest = {**info, "files": entries}
    written.append(write_atomic(out / MANIFEST, json.dumps(manifest, indent=2, allow_nan=False)))
    return written


def read_manifest(out: Path) -> dict[str, Any]:
    """The manifest of an export folder (for tests and tools)."""
    data: dict[str, Any] = json.loads((out / MANIFEST).read_text())
    return data


__all__ = ["NAOGAIT_FILES", "SUBDIRS", "digest", "is_naogait_file", "read_manifest", "write_export"]
