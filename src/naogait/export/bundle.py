"""What an export writes, as one unit: the files of the open-loop or the closed-loop export
and the manifest that binds them (:mod:`naogait.export.folder`; the engine's export,
:mod:`naogait.engine.export`, writes its own through the same folder).

``export(jt, out, ...)`` is the one way naogait writes an export folder (the CLI and the
Python API both call it); the checks come first (:mod:`naogait.export.safety`).
"""

from __future__ import annotations

import hashlib
import inspect
import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from naogait.control import core
from naogait.control.config import ControllerConfig
from naogait.errors import ParameterError, expect
from naogait.export import guard
from naogait.export.closed_loop import CORE_FILE, closed_loop_script, control_spec
from naogait.export.closed_loop import script_name as closed_name
from naogait.export.folder import write_export
from naogait.export.limits import guard_limits
from naogait.export.naoqi import ScriptParams, Sdk, recorder_script, script_name, walk_json
from naogait.kinematics.joints import JointTrajectory
from naogait.version import __version__

GUARD_FILE = "naogait_guard.py"


def export_files(
    jt: JointTrajectory,
    sdk: Sdk,
    params: ScriptParams,
    ctl: ControllerConfig | None = None,
    forced: list[str] | None = None,
    csv_text: str | None = None,
) -> dict[str, str]:
    """File name -> text of an export: open loop (``ctl`` None) or closed loop."""
    expect(jt, JointTrajectory, "joints")
    expect(params, ScriptParams, "params")
    limits = guard_limits(ctl).as_dict()
    files = {
        "walk.json": robot_json(walk_json(jt, forced, limits)),
        GUARD_FILE: inspect.getsource(guard),
    }
    if ctl is None:
        files[script_name(sdk)] = recorder_script(sdk, params)
        if csv_text is not None:
            files["joints.csv"] = csv_text
    else:
        files["control.json"] = robot_json(control_spec(jt, ctl))
        files[CORE_FILE] = inspect.getsource(core)
        files[closed_name(sdk)] = closed_loop_script(sdk, params)
    return files


def robot_json(data: object) -> str:
    """``data`` as JSON for the robot; a non-finite number is refused (nothing written)."""
    try:
        return json.dumps(data, allow_nan=False)
    except ValueError:
        raise ParameterError(
            "export", "walk", "a non-finite number would reach the robot (nothing written)"
        ) from None


def gait_digest(spec: Any) -> str:
    """A digest of a gait (its plan, generator and LIPM settings: what decides the walk)."""
    text = repr((spec.plan, spec.generator, spec.lipm))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def export(
    jt: JointTrajectory,
    out: Path,
    sdk: Sdk,
    params: ScriptParams,
    ctl: ControllerConfig | None = None,
    forced: list[str] | None = None,
    csv_text: str | None = None,
    info: Mapping[str, Any] | None = None,
) -> list[Path]:
    """Write an export folder (files, then the manifest; see :mod:`naogait.export.folder`).
    ``info`` adds to the manifest (the gait's name and digest, the checks' settings)."""
    files = export_files(jt, sdk, params, ctl, forced, csv_text)
    manifest = {
        "naogait": __version__,
        "mode": "open-loop" if ctl is None else "closed-loop",
        "sdk": sdk,
        "samples": len(jt.t),
        "duration_s": float(jt.t[-1] - jt.t[0]),
        "floor": {
            "slope_rad": jt.floor.slope,
            "direction_rad": jt.floor.direction,
        },
        "forced": list(forced or []),
        **dict(info or {}),
    }
    return write_export(out, files, manifest)


__all__ = ["GUARD_FILE", "export", "export_files", "gait_digest", "robot_json"]
