# -*- coding: utf-8 -*-
"""naogait's guard on the real Nao: the checks every exported script runs before and while
the robot moves.

``naogait export`` copies this module byte for byte into the export folder as
``naogait_guard.py``; the open-loop and the closed-loop scripts import it. It is plain Python
that runs on the robot's Python 2.7 (NAOqi 2.1/2.8) and on Python 3 (NAOqi 2.9), with no
numpy. It holds no threshold of its own: they come from ``walk.json``'s ``"guard"`` table
(written by :mod:`naogait.export.limits`, covered by the manifest's hash). Units: SI (rad,
N, s), the battery as a fraction, temperatures in deg C.

Before the robot moves: :func:`verify_manifest` (every file of the export, the running
script included, has the size and SHA-256 the manifest lists), :func:`preflight` (battery,
joint temperatures and their NAOqi status, the robot standing on its FSRs),
:func:`check_slope` (the inertial unit against the walk's floor, in StandInit),
:func:`confirm_forced` (a forced export asks for a typed confirmation), :func:`quiet`
(autonomous life and breathing off, restored by :func:`restore`). While it moves:
:class:`Watch` (tilt and load, an abort to a crouch) and :class:`Ticker` (wall-clock cycle
with overrun detection). After, on any exit: :func:`write_csv`.
"""

from __future__ import division, print_function

import hashlib
import json
import math
import os
import time

MYPY = False
if MYPY:  # type names for the checker only: Python 2.7 has no typing module
    from typing import Any, Dict, List, Optional, Tuple  # noqa: F401

MANIFEST = "manifest.json"
BATTERY_KEY = "Device/SubDeviceList/Battery/Charge/Sensor/Value"
ANGLE_KEYS = (
    "Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value",
    "Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value",
)
FSR_KEYS = tuple(
    "Device/SubDeviceList/%s/FSR/%s/Sensor/Value" % (foot, pos)
    for foot in ("LFoot", "RFoot")
    for pos in ("FrontLeft", "FrontRight", "RearLeft", "RearRight")
)
LEG_JOINTS = (
    "LHipYawPitch",
    "LHipRoll",
    "LHipPitch",
    "LKneePitch",
    "LAnklePitch",
    "LAnkleRoll",
    "RHipRoll",
    "RHipPitch",
    "RKneePitch",
    "RAnklePitch",
    "RAnkleRoll",
)
TEMPERATURE_KEYS = tuple("Device/SubDeviceList/%s/Temperature/Sensor/Value" % j for j in LEG_JOINTS)
STATUS_KEYS = tuple("Device/SubDeviceList/%s/Temperature/Sensor/Status" % j for j in LEG_JOINTS)
#: NAOqi reports the FSRs in kilograms.
KG_TO_N = 9.81


class Refusal(Exception):
    """The robot must not move (before anything moved): the reason."""


class Abort(Exception):
    """Stop the walk now (the robot crouches): the reason."""


def sha256_of(path):
    # type: (str) -> str
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(65536), b""):
            h.update(block)
    return h.hexdigest()


def verify_manifest(folder, script):
    # type: (str, str) -> Dict[str, Any]
    """The manifest of the export in ``folder``, after checking that every file it lists has
    its size and SHA-256, and that ``script`` (the running script's file name) is one of
    them. Raises :class:`Refusal` on any mismatch."""
    path = os.path.join(folder, MANIFEST)
    if not os.path.isfile(path):
        raise Refusal("no %s beside the script: export the walk again" % MANIFEST)
    with open(path) as fh:
        manifest = json.load(fh)
    files = manifest.get("files", {})
    if script not in files:
        raise Refusal("%s is not part of the export in this folder (stale?)" % script)
    for name in sorted(files):
        entry = files[name]
        p = os.path.join(folder, name)
        if not os.path.isfile(p):
            raise Refusal("%s is missing (listed in %s)" % (name, MANIFEST))
        if os.path.getsize(p) != entry["bytes"] or sha256_of(p) != entry["sha256"]:
            raise Refusal("%s differs from the export (size or SHA-256): export again" % name)
    return manifest


def read_values(memory, keys):
    # type: (Any, Tuple[str, ...]) -> List[float]
    return [float(v) for v in memory.getListData(list(keys))]


def fsr_load(memory):
    # type: (Any) -> float
    """Total load on the 8 FSRs [N]."""
    return sum(read_values(memory, FSR_KEYS)) * KG_TO_N


def preflight(memory, posture, limits):
    # type: (Any, Any, Dict[str, float]) -> None
    """Battery, leg-joint temperatures and statuses, and the robot standing on its feet."""
    check_battery_and_heat(memory, limits)
    if posture.getPostureFamily() != "Standing":
        raise Refusal("the robot does not stand; put it in StandInit first")
    if fsr_load(memory) < limits["min_standing_load"]:
        raise Refusal("the FSRs do not carry the robot; is it on the floor?")


def check_battery_and_heat(memory, limits):
    # type: (Any, Dict[str, float]) -> None
    """The battery at least ``battery_min``, every leg joint at most ``temperature_max``."""
    battery = float(memory.getData(BATTERY_KEY))
    if battery < limits["battery_min"]:
        raise Refusal(
            "battery at %.0f %%, below %.0f %%: charge it first"
            % (100 * battery, 100 * limits["battery_min"])
        )
    check_temperatures(memory, limits, limits["temperature_max"])


def check_temperatures(memory, limits, hottest):
    # type: (Any, Dict[str, float], float) -> None
    """Every leg joint at most ``hottest`` [deg C] and its NAOqi status within limits."""
    temps = read_values(memory, TEMPERATURE_KEYS)
    status = read_values(memory, STATUS_KEYS)
    for name, t, s in zip(LEG_JOINTS, temps, status):
        if t > hottest or s > limits["temperature_status_max"]:
            raise Refusal(
                "%s is hot (%.0f deg C, NAOqi status %d; limits %.0f deg C, status %d): "
                "let it cool" % (name, t, s, hottest, limits["temperature_status_max"])
            )


def check_stiffness(memory, names, least):
    # type: (Any, List[str], float) -> None
    """Every joint of ``names`` at least ``least`` stiff (the DCM's hardness actuator, 0-1)
    after a stiffness ramp; raises :class:`Abort` (the robot is already stiff elsewhere)."""
    keys = tuple("Device/SubDeviceList/%s/Hardness/Actuator/Value" % n for n in names)
    for name, value in zip(names, read_values(memory, keys)):
        if value < least:
            raise Abort(
                "%s's stiffness is %.2f after the ramp (at least %.2f): is its "
                "motor board answering?" % (name, value, least)
            )


def preflight_stand(memory, limits):
    # type: (Any, Dict[str, float]) -> None
    """Battery and leg-joint temperatures, and the robot on a stand (or held): its feet carry
    at most ``max_stand_load`` [N] (an identification moves the legs freely)."""
    check_battery_and_heat(memory, limits)
    load = fsr_load(memory)
    if load > limits["max_stand_load"]:
        raise Refusal(
            "the feet carry %.0f N (at most %.0f N): put the robot on a stand or hold it, "
            "its legs free" % (load, limits["max_stand_load"])
        )


def check_slope(memory, expected, limits):
    # type: (Any, List[float], Dict[str, float]) -> None
    """The torso's inertial angles (x, y) against those the walk's floor implies in
    StandInit (``expected`` [rad])."""
    ax, ay = read_values(memory, ANGLE_KEYS)
    dx, dy = ax - expected[0], ay - expected[1]
    if math.hypot(dx, dy) > limits["slope_tolerance"]:
        raise Refusal(
            "the inertial unit reads (%.1f, %.1f) deg, the walk's floor needs (%.1f, %.1f) "
            "deg within %.1f deg: is the floor the one the walk was planned on?"
            % tuple(
                math.degrees(v)
                for v in (ax, ay, expected[0], expected[1], limits["slope_tolerance"])
            )
        )


def confirm_forced(forced, ask):
    # type: (List[str], Any) -> None
    """A forced export: show what it was forced past and ask for the word FORCE."""
    if not forced:
        return
    print("WARNING: this walk was exported with --force past %d check(s):" % len(forced))
    for v in forced:
        print("  " + v)
    answer = ask("Type FORCE to play it anyway: ")
    if str(answer).strip() != "FORCE":
        raise Refusal("not confirmed")


def quiet(life, motion):
    # type: (Any, Any) -> Dict[str, Any]
    """Autonomous life and breathing off; returns what :func:`restore` puts back."""
    saved = {"life": life.getState(), "breath": motion.getBreathEnabled("Body")}
    if saved["life"] != "disabled":
        life.setState("disabled")
    motion.setBreathEnabled("Body", False)
    return saved


def restore(life, motion, saved):
    # type: (Any, Any, Dict[str, Any]) -> None
    if not saved:
        return
    motion.setBreathEnabled("Body", bool(saved["breath"]))
    if saved["life"] != "disabled":
        life.setState(saved["life"])


class Watch(object):
    """The fall abort: the torso tilts beyond ``tilt`` [rad], or the FSRs carry less than
    ``min_load`` [N] for ``min_load_time`` [s] in a row (lifted, or falling)."""

    def __init__(self, limits):
        # type: (Dict[str, float]) -> None
        self.limits = limits
        self.unloaded_since = None  # type: Optional[float]

    def __call__(self, angle_x, angle_y, load, now):
        # type: (float, float, float, float) -> None
        tilt = math.hypot(angle_x, angle_y)
        if tilt > self.limits["tilt"]:
            raise Abort(
                "torso tilt %.1f deg beyond %.1f deg"
                % (math.degrees(tilt), math.degrees(self.limits["tilt"]))
            )
        if load >= self.limits["min_load"]:
            self.unloaded_since = None
            return
        if self.unloaded_since is None:
            self.unloaded_since = now
        elif now - self.unloaded_since >= self.limits["min_load_time"]:
            raise Abort("the FSRs carry %.0f N, less than %.0f N" % (load, self.limits["min_load"]))


class Ticker(object):
    """Wall-clock cycle of ``period`` [s]: :meth:`wait` sleeps until tick ``k`` is due and
    returns the ticks that are due by then (more than one after an overrun); a tick that
    starts more than ``late_tick`` [s] late counts as late, and ``max_late_ticks`` late ticks
    in a row abort."""

    def __init__(self, period, limits, clock=time.time, sleep=time.sleep):
        # type: (float, Dict[str, float], Any, Any) -> None
        self.period = float(period)
        self.late_tick = limits["late_tick"]
        self.max_late = int(limits["max_late_ticks"])
        self.clock, self.sleep = clock, sleep
        self.start = None  # type: Optional[float]
        self.late_run = 0
        self.late_total = 0

    def wait(self, k):
        # type: (int) -> int
        """Wait for tick ``k`` (0 starts the clock); returns the tick now due (>= k)."""
        now = self.clock()
        if self.start is None:
            self.start = now
            return k
        due = self.start + k * self.period
        if now < due:
            self.sleep(due - now)
            self.late_run = 0
            return k
        if now - due > self.late_tick:
            self.late_run += 1
            self.late_total += 1
            if self.late_run >= self.max_late:
                raise Abort(
                    "%d ticks in a row started more than %.0f ms late (the loop cannot hold "
                    "its %.0f-ms cycle here)"
                    % (self.late_run, 1e3 * self.late_tick, 1e3 * self.period)
                )
        else:
            self.late_run = 0
        return max(k, int((now - self.start) / self.period))


def write_csv(path, header, rows):
    # type: (str, List[str], List[List[float]]) -> None
    with open(path, "w") as fh:
        fh.write(",".join(header) + "\n")
        for row in rows:
            fh.write(",".join(repr(float(v)) for v in row) + "\n")
