"""``naogait export --excitation one-foot --naoqi DIR``: the one-foot identification script
for a robot on the floor (docs/sysid.md, "The one-foot recording").

The folder: ``one_foot.json`` (:func:`~naogait.sysid.one_foot.one_foot_excitation`'s targets
for every joint as ALMotion keyframes every 10 ms, the guard's limits), the guard, the script
``one_foot_<sdk>.py`` and the manifest. Checks before anything is written (never forceable):
every leg target within its range less the stand excitation's margin and no faster than its
joint; and the motion played in naogait's simulation on the floor (the nominal servos, or
``--robot-profile``'s) stands: the torso within :data:`SIM_TILT` of upright, the servos within
:data:`SIM_LAG` of their commands (linear: not saturated), the feet carrying the robot.

On the robot (run there, 127.0.0.1): the manifest; battery, temperatures, the robot standing
on its feet; a typed confirmation (``ONEFOOT``: someone within reach to catch it); life and
breathing off; the body's stiffness ramped to 1 over 1 s and read back; the first posture
(the stand posture) over ``TRANSITION``; then the motion plays while the script samples
ALMemory every 10 ms — every joint's encoder, each leg joint's command, current and
temperature, the FSRs and the inertial angles — and aborts to the two-foot posture over
:data:`BACK` (stiff: never limp, it would fall) when the torso tilts beyond ``tilt``, the
FSRs stop carrying it, a joint lags its command by ``max_lag`` for ``max_lag_time`` (a
saturated servo: the robot is sinking), a leg joint grows hotter than
``abort_temperature``, or the sampling falls behind. It ends standing, stiff.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Final

import numpy as np

from naogait.errors import UnsafeTrajectoryError
from naogait.export import guard
from naogait.export.excitation import (
    LOCAL_END,
    STAND_LIMITS,
    check_excitation,
    local_main,
    write_identification,
)
from naogait.export.limits import guard_limits
from naogait.export.naoqi import head
from naogait.export.recordings import command_key, temperature_key
from naogait.export.script_params import ScriptParams, Sdk
from naogait.model import constants as c
from naogait.model.actuation import ServoParams

SPEC_FILE: Final = "one_foot.json"
#: What the script samples every 10 ms: every joint's encoder (the arms' and head's move the
#: CoM: the fit needs them), per leg joint its command, current and temperature, the 8 FSRs,
#: the inertial angles.
KEYS: Final = (
    *(c.POSITION_KEYS[j] for j in c.JOINT_NAMES),
    *(command_key(j) for j in c.ALL_LEG_JOINTS),
    *(c.CURRENT_KEYS[j] for j in c.ALL_LEG_JOINTS),
    *(temperature_key(j) for j in c.ALL_LEG_JOINTS),
    *c.FSR_KEYS,
    *guard.ANGLE_KEYS,
)
#: The script's limits: those of the stand's that apply (temperatures, stiffness) and, on
#: one foot, a lag of 0.1 rad for 0.3 s (a saturated servo: the body sinks), a tilt of
#: 0.2 rad (the motion rolls the torso 0.1 rad) [rad, s].
ONE_FOOT_LIMITS: Final = {
    "start_temperature": STAND_LIMITS["start_temperature"],
    "abort_temperature": STAND_LIMITS["abort_temperature"],
    "min_stiffness": STAND_LIMITS["min_stiffness"],
    "max_lag": 0.1,
    "max_lag_time": 0.3,
    "tilt": 0.2,
}
#: The abort's return to the two-foot posture [s].
BACK: Final = 2.0
#: The export's simulated check: the torso's tilt at most [rad] and every leg servo within
#: this of its command [rad] throughout.
SIM_TILT: Final = 0.15
SIM_LAG: Final = 0.03


def script_name(sdk: str) -> str:
    return f"one_foot_{sdk}.py"


def simulated_problems(t: np.ndarray, q: np.ndarray, servo: ServoParams) -> list[str]:
    """What goes wrong when naogait's simulated robot with ``servo`` plays the targets ``q``
    (N, 24) [rad] at times ``t`` [s] on the floor (no noise): empty when it stands."""
    from naogait.sysid.synth import simulate_one_foot

    read = simulate_one_foot(t, q, servo, 0)
    meas, fsr, angles = read.q, read.fsr, read.angles
    legs = [c.JOINT_INDEX[j] for j in c.ALL_LEG_JOINTS]
    lag = np.abs(q[:, legs] - meas[:, legs]).max(axis=0)
    out = []
    tilt = float(np.hypot(angles[:, 0], angles[:, 1]).max())
    if tilt > SIM_TILT:
        out.append(f"in simulation the torso tilts {np.degrees(tilt):.1f} deg (at most "
                   f"{np.degrees(SIM_TILT):.1f})")  # fmt: skip
    worst = int(np.argmax(lag))
    if lag[worst] > SIM_LAG:
        out.append(f"in simulation {c.ALL_LEG_JOINTS[worst]} lags its command by "
                   f"{lag[worst]:.3f} rad (a servo saturates)")  # fmt: skip
    if float(fsr.sum(axis=1).min()) < 15.0:  # [N]
        out.append("in simulation the feet stop carrying the robot")
    return out


def one_foot_json(servo: ServoParams | None = None) -> dict[str, Any]:
    """ALMotion keyframes of the one-foot excitation (every joint, every 10 ms), the limits;
    raises :class:`UnsafeTrajectoryError` (not forceable) when a check fails (module
    docstring)."""
    from naogait.sysid.one_foot import one_foot_excitation

    t, q, _ = one_foot_excitation()
    check_excitation(q)
    problems = simulated_problems(t, q, servo or ServoParams())
    if problems:
        raise UnsafeTrajectoryError("the one-foot excitation", problems, False)
    return {
        "names": list(c.JOINT_NAMES),
        "legs": list(c.ALL_LEG_JOINTS),
        "initialPosture": q[0].tolist(),
        "angleLists": q[1:].T.tolist(),
        "timeLists": [(t[1:] - t[0]).tolist()] * c.N_JOINTS,
        "duration_s": float(t[-1]),
        "guard": {**guard_limits(None).as_dict(), **ONE_FOOT_LIMITS},
    }


_BODY: Final = '''
KEYS = {keys}
N = {n}
J = {j}
LEGS = {legs}  # the leg joints' places among the J encoders


def sample(memory, running, limits, rows):
    """Sample every 10 ms while the motion plays; abort on a tilt, a lag, heat, no load."""
    ticker = guard.Ticker(0.01, limits)
    watch = guard.Watch(limits)
    t0 = time.time()
    k, lagging = 0, 0.0
    while running():
        k = ticker.wait(k)
        v = guard.read_values(memory, KEYS)
        now = time.time() - t0
        rows.append([now] + v)
        legs, cmd = [v[i] for i in LEGS], v[J:J + N]
        hot = max(v[J + 2 * N:J + 3 * N])
        if hot > limits["abort_temperature"]:
            raise guard.Abort("a leg joint reached %.0f deg C" % hot)
        load = sum(v[J + 3 * N:J + 3 * N + 8]) * guard.KG_TO_N
        watch(v[-2], v[-1], load, now)
        lag = max(abs(a - b) for a, b in zip(legs, cmd))
        lagging = lagging + 0.01 if lag > limits["max_lag"] else 0.0
        if lagging > limits["max_lag_time"]:
            raise guard.Abort("a leg joint lags its command by %.2f rad: saturated?" % lag)
        k += 1


{main}
    first = [[a] for a in ex["initialPosture"]]
    rows, saved, code = [], None, 0
    try:
        guard.preflight(memory, posture, dict(limits, temperature_max=limits["start_temperature"]))
        print("The robot will stand on each foot in turn for %.0f s." % ex["duration_s"])
        if ask("Is it on a flat floor, nothing within 0.5 m, someone within reach to catch "
               "it? Type ONEFOOT to go on: ") != "ONEFOOT":
            raise guard.Refusal("not confirmed")
        saved = guard.quiet(life, motion)
        motion.stiffnessInterpolation(names, 1.0, 1.0)
        guard.check_stiffness(memory, ex["legs"], limits["min_stiffness"])
        motion.angleInterpolation(names, first, [[TRANSITION]] * len(names), True)
        running, stop = play(names, ex["angleLists"], ex["timeLists"])
        try:
            sample(memory, running, limits, rows)
        except guard.Abort:
            stop()
            motion.angleInterpolation(names, first, [[{back}]] * len(names), True)
            raise
    except guard.Refusal as exc:
        print("naogait: refused: %s" % exc, file=sys.stderr)
        code = 2
    except guard.Abort as exc:
        print("naogait: aborted, back on both feet: %s" % exc, file=sys.stderr)
        code = 3
    finally:
{end}
'''


def one_foot_script(sdk: Sdk, params: ScriptParams) -> str:
    """The one-foot identification script for ``sdk`` ("naoqi": Python 2.7, "qi": 3)."""
    name = script_name(sdk)
    doc = "Stand a Nao on each foot in turn and record its servos' sag for naogait sysid."
    text = head(sdk, name, doc, params) + _BODY.format(
        keys=repr(list(KEYS)), n=len(c.ALL_LEG_JOINTS), j=c.N_JOINTS,
        legs=repr([c.JOINT_NAMES.index(j) for j in c.ALL_LEG_JOINTS]),
        main=local_main(sdk, SPEC_FILE, "one_foot.csv"), back=repr(BACK), end=LOCAL_END,
    )  # fmt: skip
    compile(text, name, "exec")  # a syntax error here is a naogait bug
    return text


def export_one_foot(
    out: Path, sdk: Sdk, params: ScriptParams, servo: ServoParams | None = None
) -> list[Path]:
    """Write the one-foot identification folder (module docstring), checked in simulation
    with ``servo`` (default: the nominal servos)."""
    spec = one_foot_json(servo)
    script = one_foot_script(sdk, params)
    return write_identification(out, SPEC_FILE, spec, script_name(sdk), script, sdk,
                                "one-foot excitation")  # fmt: skip


__all__ = [
    "KEYS",
    "ONE_FOOT_LIMITS",
    "export_one_foot",
    "one_foot_json",
    "one_foot_script",
    "script_name",
    "simulated_problems",
]
