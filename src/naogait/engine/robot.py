"""One robot's whole engine tick (robot code, like :mod:`naogait.engine.core`: the Nao's
Python 2.7 and Python 3, no numpy): readings in, 24 joint targets out, every 10 ms.

:class:`EngineRobot` wraps a :class:`~naogait.engine.core.WalkEngine` with what sits between
it and the servos:

* the **state estimate** (:class:`Estimator`): the CoM (x, y) and its velocity in the engine's
  odometry frame from the support leg's joint encoders (the leg's kinematics,
  :func:`naogait.engine.legs.leg_fk`), the inertial angles (roll, pitch) and the support
  sole's pose the engine holds; the support leg is the one the FSRs say carries the robot
  (:func:`support_leg`), not only the engine's clock (a foot that lifts while the engine still
  stands on it moved the estimate by up to 0.2 m/s); the feet's loads from the FSRs; the
  torso's tilt; the gyro;
* the **latency model**: the estimate reaches the engine ``latency`` ticks late (in the
  simulation the modelled sensing delay; on the robot 0, its delay is real);
* the **inverse kinematics** (:func:`naogait.engine.legs.coupled_ik`; an unreachable pose
  keeps the last targets and is counted);
* the **gyro damping** of the support legs and the joint ranges; a fallen robot crouches.

A reading is 24 floats: the 12 leg joints' measured angles [rad] (left HipYawPitch ..
AnkleRoll, then right), the inertial angles x, y [rad], the gyro x, y [rad/s] and the 8 FSRs
[N] (left FL, FR, RL, RR, then right). The simulation (:mod:`naogait.engine.motion`) runs this
code for every world, with the same IK vectorised over the worlds (tested equal).
"""

from __future__ import division

import math

from . import legs

MYPY = False
if MYPY:  # for the type comments only: the robot's Python 2.7 has no typing module
    from typing import Any  # noqa: F401 (used in the type comments)

CYCLE = 0.01
#: The CoM velocity's first-order filter per tick, and the gyro's (10-ms time constants).
VELOCITY_FILTER = 0.5
GYRO_FILTER = 0.5
READING = 24
#: The estimate's kinematics take the leg that carries this much [N] more than the engine's
#: support leg (a swing foot that has landed before the engine's exchange, the stance foot
#: that is already lifting).
SUPPORT_MARGIN = 5.0


def finite(values):
    # type: (list[float]) -> bool
    """No NaN and no infinity among ``values`` (two passes of C functions: a tenth of a
    generator's time in CPython, and in the 2.7 grammar)."""
    return not (any(map(math.isnan, values)) or any(map(math.isinf, values)))


class Estimator:
    """The measured state (module docstring) of one robot: ``(cx, cy, vx, vy, load_left,
    load_right, tilt, gyro_x, gyro_y)`` [m, m/s, N, rad, rad/s], or None for a reading that is
    not finite (the estimate's memory is then dropped)."""

    def __init__(self, body, com_offset, cycle=CYCLE):
        # type: (dict[str, Any], tuple[float, float, float], float) -> None
        self.body = body
        self.dt = float(cycle)
        self.com_offset = [float(v) for v in com_offset]
        self.prev = None  # type: tuple[str, list[float]] | None
        self.vel = [0.0, 0.0]

    def __call__(self, reading, stance, pose):
        # type: (list[float], str, list[float]) -> list[float] | None
        if len(reading) != READING or not finite(reading):
            self.prev = None
            return None
        q = reading[0:6] if stance == "left" else reading[6:12]
        roll, pitch = reading[12], reading[13]
        R_ta, p_ta = legs.leg_fk(q, stance, self.body)  # the support ankle in the torso frame
        h, o = self.body["foot_height"], self.com_offset
        # the CoM from the support sole, in the torso frame: the offset minus the sole's point
        d = [o[i] - p_ta[i] + R_ta[i][2] * h for i in range(3)]
        yaw = pose[2] + math.atan2(R_ta[0][1], R_ta[0][0])  # the torso's in the sole frame
        off = legs.rotate_zyx(yaw, pitch, roll, d)  # in the world (the torso's rotation)
        com = [pose[0] + off[0], pose[1] + off[1]]
        if self.prev is not None and self.prev[0] == stance:
            raw = [(com[i] - self.prev[1][i]) / self.dt for i in range(2)]
        else:
            raw = list(self.vel)
        self.vel = [self.vel[i] + VELOCITY_FILTER * (raw[i] - self.vel[i]) for i in range(2)]
        self.prev = (stance, com)
        loads = [sum(reading[16:20]), sum(reading[20:24])]
        tilt = math.acos(max(-1.0, min(1.0, math.cos(roll) * math.cos(pitch))))
        return com + list(self.vel) + loads + [tilt, reading[14], reading[15]]


def support_leg(engine, reading):
    # type: (Any, list[float]) -> tuple[str, list[float]]
    """The leg the estimate stands on and its sole's pose (x, y, yaw) in the odometry frame:
    the engine's support leg at the engine's pose of it, unless, walking, the swing foot
    carries :data:`SUPPORT_MARGIN` more by the FSRs: it has landed, and stands where the
    engine is putting it (where the exchange will put it). (Both feet down, the engine's
    leg: their loads are alike and would switch the leg back and forth.)"""
    stance = engine.stance
    other = "left" if stance == "right" else "right"
    if engine.mode == "walk" and len(reading) == READING and finite(reading[16:24]):
        load = {"left": sum(reading[16:20]), "right": sum(reading[20:24])}
        if load[other] > load[stance] + SUPPORT_MARGIN:  # the swing foot, landed early
            p = engine.swing_pos
            return other, [p[0], p[1], p[2]]
    return stance, engine.feet[stance]


class Commands:
    """What the engine is told, and when: ``commands`` (t [s], vx, vy [m/s], turn [rad/s]),
    and, with ``goal`` (x, y [m], yaw [rad] in the odometry frame), walking to that pose from
    ``goal_time`` [s] on (:meth:`~naogait.engine.core.WalkEngine.walk_to`)."""

    def __init__(self, commands, goal=None, goal_time=0.0):
        # type: (list[Any], Any, float) -> None
        self.commands = sorted([float(v) for v in cmd] for cmd in commands)
        self.goal = None if goal is None else [float(v) for v in goal]
        self.goal_time = float(goal_time)
        self.k = 0
        self.goal_sent = False

    def apply(self, engines, t):
        # type: (list[Any], float) -> list[str]
        """Tell ``engines`` what is due at time ``t`` [s]; the clipping warnings."""
        warn = []  # type: list[str]
        if self.goal is not None and not self.goal_sent and t >= self.goal_time - 1e-9:
            for e in engines:
                e.walk_to(*self.goal)
            self.goal_sent = True
        while self.k < len(self.commands) and self.commands[self.k][0] <= t + 1e-9:
            _, vx, vy, w = self.commands[self.k]
            for e in engines:
                said = e.command(vx, vy, w)
            warn += ["t = %.2f s: %s" % (t, m) for m in said]
            self.k += 1
        return warn


def pose(x, y, z, yaw):
    # type: (float, float, float, float) -> tuple[list[list[float]], list[float]]
    return legs.rz(yaw), [x, y, z]


class EngineRobot:
    """The engine tick of one robot (module docstring). ``body``: the robot's numbers
    (:mod:`naogait.engine.legs`, and ``foot_height`` [m], ``base`` (24) [rad] the posture of
    the joints the engine does not move, ``crouch`` (24) [rad]); ``gains``: ``gyro_pitch``,
    ``gyro_roll``, ``gyro_hip_roll`` [s]; ``latency``: ticks."""

    def __init__(self, engine, body, gains, latency):
        # type: (Any, dict[str, Any], dict[str, Any], int) -> None
        self.engine = engine
        self.body = body
        self.gains = dict(gains)
        self.latency = int(latency)
        self.estimator = Estimator(body, engine.com_offset, engine.dt)
        self.delay = []  # type: list[list[float] | None]
        self.gyro = [0.0, 0.0]
        self.last = None  # type: list[float] | None
        self.sent = None  # type: list[float] | None
        self.unreachable = 0
        #: each joint's largest move in one tick [rad]
        self.max_step = [v * engine.dt for v in body["max_velocity"]]

    def sense(self, reading):
        # type: (list[float]) -> list[float] | None
        """The estimate of ``reading``, and the one ``latency`` ticks old (None until then)."""
        side, sole = support_leg(self.engine, reading)
        self.delay.append(self.estimator(reading, side, sole))
        return self.delay.pop(0) if len(self.delay) > self.latency else None

    def skip(self, ticks):
        # type: (int) -> None
        """The engine's ``ticks`` that a late loop missed, with nothing measured (its clock
        keeps the wall clock's time)."""
        for _ in range(int(ticks)):
            self.engine.tick(None)

    def plan(self, meas):
        # type: (list[float] | None) -> dict[str, Any]
        return self.engine.tick(meas)

    def ik(self, out):
        # type: (dict[str, Any]) -> list[float]
        """The 24 targets of the engine's poses ``out`` before damping (the last ones if the
        pose is unreachable)."""
        b = self.body
        tor, lf, rf = out["torso"], out["left"], out["right"]
        h = b["foot_height"]
        left = out["support"] != "right"
        free_z = rf[2] if left else lf[2]
        grounded = math.exp(-max(free_z, 0.0) / legs.GROUNDED_HEIGHT)
        T_l, T_r = pose(lf[0], lf[1], lf[2] + h, lf[3]), pose(rf[0], rf[1], rf[2] + h, rf[3])
        sup, free = (T_l, T_r) if left else (T_r, T_l)
        try:
            q_l, q_r = legs.coupled_ik(
                pose(*tor),
                sup,
                free,
                "left" if left else "right",
                grounded,
                b,
            )
        except legs.Unreachable:
            self.unreachable += out["mode"] != "fallen"
            return list(self.last if self.last is not None else b["base"])
        q = list(b["base"])
        for side, ql in (("left", q_l), ("right", q_r)):
            for k, j in enumerate(b["legs"][side]):
                q[j] = ql[k]
        return self.clip(q)

    def clip(self, q):
        # type: (list[float]) -> list[float]
        """``q`` within the joints' ranges (conditional expressions: no calls, a third of
        ``max(lo, min(hi, x))``'s time in CPython)."""
        b = self.body
        return [
            lo if x < lo else hi if x > hi else x for lo, hi, x in zip(b["lower"], b["upper"], q)
        ]

    def finish(self, out, q, meas):
        # type: (dict[str, Any], list[float], list[float] | None) -> list[float]
        """The targets ``q`` (the IK's, 24, within the joints' ranges) with the gyro damping
        of the support legs (the filtered torso rate turns the support ankle pitch and roll
        and the hip roll against the body's rotation; half on each leg in double support),
        clipped; the crouch if the robot has fallen; each joint moved from the last targets
        sent by at most its maximum velocity over the tick (as ALMotion moves a joint toward
        a target)."""
        self.last = list(q)
        if out["mode"] == "fallen":
            return self.limit(self.body["crouch"])
        if meas is None:
            return self.limit(q)
        for i in range(2):
            self.gyro[i] += GYRO_FILTER * (meas[7 + i] - self.gyro[i])
        g, idx, q = self.gains, self.body["legs"], list(q)
        lo, hi = self.body["lower"], self.body["upper"]
        turns = ((4, g["gyro_pitch"] * self.gyro[1]), (5, g["gyro_roll"] * self.gyro[0]),
                 (1, g["gyro_hip_roll"] * self.gyro[0]))  # fmt: skip
        for side in ("left", "right"):
            w = 1.0 if out["support"] == side else 0.5 if out["support"] == "double" else 0.0
            for k, turn in turns:  # the damped joints, clipped to their ranges
                j = idx[side][k]
                v = q[j] + w * turn
                q[j] = lo[j] if v < lo[j] else hi[j] if v > hi[j] else v
        return self.limit(q)

    def limit(self, q):
        # type: (list[float]) -> list[float]
        """``q`` rate-limited from the targets sent last (``body["max_velocity"]`` [rad/s])."""
        if self.sent is not None:
            q = [
                x if -m <= x - p <= m else p + m if x > p else p - m
                for p, m, x in zip(self.sent, self.max_step, q)
            ]
        self.sent = list(q)
        return self.sent

    def tick(self, reading):
        # type: (list[float]) -> list[float]
        """One 10-ms tick on the robot: the 24 joint targets for ``reading``."""
        meas = self.sense(reading)
        out = self.plan(meas)
        return self.finish(out, self.ik(out), meas)

    def first(self):
        # type: () -> list[float]
        """The standing targets before the first tick (where the robot starts from)."""
        self.sent = self.ik(self.engine._out("double"))
        return list(self.sent)
