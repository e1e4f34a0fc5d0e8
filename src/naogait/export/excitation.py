"""``naogait export --excitation JOINTS --naoqi DIR``: the identification script for a robot
on a stand (docs/sysid.md).

The folder: ``excitation.json`` (the excitation of :mod:`naogait.sysid.excitation` as
ALMotion keyframes every 10 ms, the stand posture, the guard's limits), the guard, the script
``excite_<sdk>.py`` and the manifest. Checks before anything is written: every target within
its joint's range less :data:`~naogait.sysid.excitation.RANGE_MARGIN`, no faster than the
joint (the export refuses otherwise, even with ``--force``).

On the robot (NAOqi 2.1/2.8 on Python 2.7, or 2.9 on Python 3; run there, 127.0.0.1): the
manifest; battery, temperatures and the feet free (the FSRs carry at most
``max_stand_load``: on a stand, or held); a typed confirmation; life and breathing off; the
leg stiffness ramped to 1 over 1 s and read back (each joint at least ``min_stiffness``);
the stand posture; then the excitation plays
(``angleInterpolation``) while the script samples ALMemory every 10 ms — per leg joint its
encoder, its command (the DCM's actuator value), its current and temperature, and the FSRs —
and aborts, stiffness ramped off (never ``rest``: the legs would fold onto the stand), when a
joint grows hotter than ``abort_temperature``, a foot meets something (``max_stand_load``),
a joint lags its command by more than ``max_lag`` for ``max_lag_time`` (blocked), or the
sampling falls behind. The recording (``excitation.csv``) is what ``naogait sysid`` reads.
"""

from __future__ import annotations

import inspect
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Final

import numpy as np

from naogait.errors import UnsafeTrajectoryError
from naogait.export import guard
from naogait.export.bundle import robot_json
from naogait.export.folder import write_export
from naogait.export.limits import guard_limits
from naogait.export.naoqi import CONNECT, head
from naogait.export.recordings import command_key, temperature_key
from naogait.export.script_params import ScriptParams, Sdk
from naogait.model import constants as c
from naogait.sysid.excitation import RANGE_MARGIN, TICK, excitation
from naogait.version import __version__

GUARD_FILE: Final = "naogait_guard.py"
#: What the script samples every 10 ms: per leg joint encoder, command, current, temperature;
#: then the 8 FSRs.
KEYS: Final = (
    *(c.POSITION_KEYS[j] for j in c.ALL_LEG_JOINTS),
    *(command_key(j) for j in c.ALL_LEG_JOINTS),
    *(c.CURRENT_KEYS[j] for j in c.ALL_LEG_JOINTS),
    *(temperature_key(j) for j in c.ALL_LEG_JOINTS),
    *c.FSR_KEYS,
)
#: The stand's limits (docs/sysid.md): the feet's load at most [N]; start at most [deg C]
#: and abort above [deg C]; a joint lagging its command by more [rad] for longer [s]; every
#: leg joint at least this stiff after the ramp [0-1].
STAND_LIMITS: Final = {
    "max_stand_load": 10.0,
    "start_temperature": 55.0,
    "abort_temperature": 70.0,
    "max_lag": 0.35,
    "max_lag_time": 0.3,
    "min_stiffness": 0.9,
}


def script_name(sdk: str) -> str:
    return f"excite_{sdk}.py"


def check_excitation(q: np.ndarray) -> None:
    """Refuse targets outside the ranges less the margin or faster than the joints."""
    legs = [c.JOINT_INDEX[j] for j in c.ALL_LEG_JOINTS]
    lo, hi = c.LOWER[legs] + RANGE_MARGIN - 1e-9, c.UPPER[legs] - RANGE_MARGIN + 1e-9
    x = q[:, legs]
    bad = np.flatnonzero(((x < lo) | (x > hi)).any(axis=0))
    if bad.size:
        j = c.ALL_LEG_JOINTS[int(bad[0])]
        raise UnsafeTrajectoryError(
            "the excitation", [f"it takes {j} within {RANGE_MARGIN} rad of its range"], False
        )
    speed = np.abs(np.diff(x, axis=0)).max(axis=0) / TICK
    fast = np.flatnonzero(speed > c.MAX_VELOCITY[legs] + 1e-9)
    if fast.size:
        j = c.ALL_LEG_JOINTS[int(fast[0])]
        raise UnsafeTrajectoryError(
            "the excitation", [f"it moves {j} faster than the joint"], False
        )


def excitation_json(joints: Sequence[str]) -> dict[str, Any]:
    """ALMotion keyframes of the excitation of ``joints`` (every 10 ms from the first move),
    the stand posture, the limits."""
    t, q = excitation(joints)
    check_excitation(q)
    legs = [c.JOINT_INDEX[j] for j in c.ALL_LEG_JOINTS]
    return {
        "joints": list(joints),
        "names": list(c.ALL_LEG_JOINTS),
        "initialPosture": q[0, legs].tolist(),
        "angleLists": q[1:, legs].T.tolist(),
        "timeLists": [(t[1:] - t[0]).tolist()] * len(legs),
        "duration_s": float(t[-1]),
        "guard": {**guard_limits(None).as_dict(), **STAND_LIMITS},
    }


#: The identification scripts' ``main`` up to their preflight: the options, the refusal to
#: run anywhere but on the robot, the manifest, the spec file ({spec}), the connection
#: ({connect}); ``--out``'s default ({out}).
LOCAL_MAIN: Final = """def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ip", default=DEFAULT_IP)
    parser.add_argument("--port", type=int, default=DEFAULT_PORT)
    parser.add_argument("--out", default="{out}")
    args = parser.parse_args()
    if args.ip not in ("127.0.0.1", "localhost", "::1"):
        print("naogait: refused: the 10-ms sampling runs on the robot: copy this folder to it "
              "and run the script there (--ip 127.0.0.1); docs/sysid.md", file=sys.stderr)
        return 2
    try:
        guard.verify_manifest(here, SCRIPT)
        ex = load("{spec}")
    except guard.Refusal as exc:
        print("naogait: refused: %s" % exc, file=sys.stderr)
        return 2
    limits = ex["guard"]
{connect}
    names = ex["names"]"""


#: The identification scripts' last lines: restore life and motion, write the recording.
LOCAL_END: Final = """        guard.restore(life, motion, saved)
        guard.write_csv(args.out, ["time"] + list(KEYS), rows)
        print("recorded %d samples to %s" % (len(rows), args.out))
    return code


if __name__ == "__main__":
    sys.exit(main())"""


def local_main(sdk: Sdk, spec: str, out: str) -> str:
    """:data:`LOCAL_MAIN` for ``sdk``, the spec file ``spec``, the recording ``out``."""
    return LOCAL_MAIN.format(connect=CONNECT[sdk], spec=spec, out=out)


_BODY: Final = '''
KEYS = {keys}
N = {n}


def sample(memory, running, limits, rows):
    """Sample every 10 ms while the excitation plays; abort on heat, a load, a lag."""
    ticker = guard.Ticker(0.01, limits)
    t0 = time.time()
    k, lagging = 0, 0.0
    while running():
        k = ticker.wait(k)
        v = guard.read_values(memory, KEYS)
        now = time.time() - t0
        rows.append([now] + v)
        hot = max(v[3 * N:4 * N])
        if hot > limits["abort_temperature"]:
            raise guard.Abort("a leg joint reached %.0f deg C" % hot)
        load = sum(v[4 * N:]) * guard.KG_TO_N
        if load > limits["max_stand_load"]:
            raise guard.Abort("the feet carry %.0f N: a leg met something" % load)
        lag = max(abs(v[i] - v[N + i]) for i in range(N))
        lagging = lagging + 0.01 if lag > limits["max_lag"] else 0.0
        if lagging > limits["max_lag_time"]:
            raise guard.Abort("a joint lags its command by %.2f rad: blocked?" % lag)
        k += 1


{main}
    rows, saved, moved, code = [], None, False, 0
    try:
        guard.preflight_stand(memory, dict(limits, temperature_max=limits["start_temperature"]))
        print("The legs (%s) will move for %.0f s." % (", ".join(ex["joints"]), ex["duration_s"]))
        if ask("Is the robot on a stand or held, its legs free? Type STAND to go on: ") != "STAND":
            raise guard.Refusal("not confirmed")
        saved = guard.quiet(life, motion)
        moved = True
        motion.stiffnessInterpolation(names, 1.0, 1.0)
        guard.check_stiffness(memory, names, limits["min_stiffness"])
        first = [[a] for a in ex["initialPosture"]]
        motion.angleInterpolation(names, first, [[TRANSITION]] * len(names), True)
        running, stop = play(names, ex["angleLists"], ex["timeLists"])
        try:
            sample(memory, running, limits, rows)
        except guard.Abort:
            stop()
            raise
    except guard.Refusal as exc:
        print("naogait: refused: %s" % exc, file=sys.stderr)
        code = 2
    except guard.Abort as exc:
        print("naogait: excitation aborted: %s" % exc, file=sys.stderr)
        code = 3
    finally:
        if moved:
            motion.stiffnessInterpolation(names, 0.0, 1.0)
{end}
'''


def excitation_script(sdk: Sdk, params: ScriptParams) -> str:
    """The identification script for ``sdk`` ("naoqi": Python 2.7, "qi": Python 3)."""
    name = script_name(sdk)
    doc = "Excite a Nao's leg joints on a stand and record them for naogait sysid."
    text = head(sdk, name, doc, params) + _BODY.format(
        keys=repr(list(KEYS)),
        n=len(c.ALL_LEG_JOINTS),
        main=local_main(sdk, "excitation.json", "excitation.csv"),
        end=LOCAL_END,
    )
    compile(text, name, "exec")  # a syntax error here is a naogait bug
    return text


def export_excitation(
    joints: Sequence[str], out: Path, sdk: Sdk, params: ScriptParams
) -> list[Path]:
    """Write the identification folder (module docstring) for ``joints``."""
    spec = excitation_json(joints)
    extra = {"joints": list(joints)}
    script = excitation_script(sdk, params)
    return write_identification(out, "excitation.json", spec, script_name(sdk), script, sdk,
                                "excitation", extra)  # fmt: skip


def write_identification(
    out: Path,
    spec_name: str,
    spec: dict[str, Any],
    name: str,
    script: str,
    sdk: Sdk,
    mode: str,
    extra: dict[str, Any] | None = None,
) -> list[Path]:
    """Write an identification folder: the spec ``spec_name``, the guard, the script
    ``name`` and the manifest (``mode``, the spec's duration, ``extra``)."""
    files = {spec_name: robot_json(spec), GUARD_FILE: inspect.getsource(guard), name: script}
    manifest = {"naogait": __version__, "mode": mode, "sdk": sdk, **(extra or {}),
                "duration_s": spec["duration_s"], "forced": []}  # fmt: skip
    return write_export(out, files, manifest)


__all__ = [
    "KEYS",
    "LOCAL_MAIN",
    "STAND_LIMITS",
    "excitation_json",
    "excitation_script",
    "export_excitation",
    "local_main",
    "script_name",
    "write_identification",
]
