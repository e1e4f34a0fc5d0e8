"""The online walk engine's core: one robot, one tick every cycle (10 ms on the V5's DCM,
12 ms on the V6's LoLA), plain Python.

Like the balance controller (:mod:`naogait.control.core`) this is robot code: plain Python
that runs on the Nao's Python 2.7 and on Python 3, no numpy. It turns a velocity command and
what the robot measured into the poses of the torso and the two soles for the next tick, in
its odometry frame (the floor, x forward and y left of where it started); the inverse
kinematics and the servos are the caller's (:mod:`naogait.engine.motion`).

How it walks — the pattern (a LIPM pulled toward the measured CoM), footsteps from the capture
point every tick, the stance ZMP tracking the step's nominal capture point path (DCM
tracking), catching, the swing foot re-targeted with C1 continuity, the support exchange from
the FSRs, the modes — is in docs/engine.md; the step geometry is
:mod:`naogait.engine.steps`.
"""

import math

from .pattern import dcm_zmp, lipm_step
from .steps import (
    MIN_SEPARATION,
    clip,
    clip_command,
    hermite,
    nominal_step,
    rot,
    speed_fix,
    step_time,
    wrap,
)

GRAVITY = 9.81
#: The Nao V5's cycle [s] (the DCM's 10 ms): the default tick; the per-tick rates below are
#: this cycle's (a robot of another cycle takes them over the same time).
CYCLE = 0.01
STAND, START, WALK, STOP, FALLEN = "stand", "start", "walk", "stop", "fallen"
#: Walking to a pose: the command per unit of its error [1/s], and the error [m, rad] at
#: which the pose is reached.
GOAL_GAIN = 0.5
#: ... at most this share of each of the engine's speeds.
GOAL_SPEED = 0.5
GOAL_TOLERANCE = (0.02, 0.05)
#: ... and farther than this [m] from it (and ahead), the engine turns toward the pose as it
#: walks, and into the pose's yaw only nearer (it steps sideways slowly: docs/engine.md).
GOAL_FACE = 0.1
#: A clipped foothold that misses the wanted one by more than this [m] shortens the step.
CATCH_MISS = 0.01
#: DCM tracking within the step: the ZMP leaves the stance sole's centroid by this gain
#: (forward, sideways in the sole's frame) times the capture point's error from the step's
#: nominal one (the error then decays at omega (gain - 1)), at most ``ZMP_REACH`` [m] (well
#: inside the sole: +-7.5 cm, +-4.4 cm about its centroid). docs/engine.md, "DCM tracking".
DCM_GAIN = (1.2, 1.5)
ZMP_REACH = (0.05, 0.015)
#: How fast the engine learns the slow difference between measured and planned CoM, per tick
#: (a 1-s time constant).
BIAS_RATE = 0.01
#: ... and standing, at once: standing, every difference is taken as bias and the pattern
#: holds the capture point between the feet on its own (a feedback that chased a calibration
#: error would walk the pattern away by feedback / BIAS_RATE times it; with a 0.1-s time
#: constant, a robot stopped from 0.2 m/s learnt half its forward lean and fell 1.5 s later).
STAND_BIAS_RATE = 1.0
#: The swing foot's horizontal motion ends at this fraction of the step (its descent at 1).
HORIZONTAL = 0.8
#: The swing foot is down at this fraction of the step (its last tick), and pressed this far
#: [m] at its end. Landing at 0.9 of the step gave the robot a double support the pattern's
#: instant exchange does not have (docs/engine.md, "The landing": survival at 0.2 m/s 66 % ->
#: 88 % over 200 perturbed trials with 0.98).
DOWN = 0.98
PRESS = 0.004
#: From this fraction of a step on, a swing foot the FSRs feel on the floor has landed.
EARLY = 1.0
#: Standing, the capture point is steered to between the feet over this horizon [s]; a weight
#: shift's last ticks keep at least this one.
STAND_HORIZON = 0.3
HORIZON_MIN = 0.02
#: A stop begins on feet side by side only if the capture point is within this much [m] of
#: their middle along the heading and the CoM slower along it than ``STOP_SPEED`` [m/s] (the
#: double support's ZMP can catch that much, on servos that yield); otherwise the engine
#: steps on (in place: the capture point places the step).
STOP_REACH = 0.02
STOP_SPEED = 0.08
#: A step shortened below this share of its planned time caught the robot.
CAUGHT = 0.85
_SIDES = ("left", "right")


class WalkEngine:
    """One robot's engine (module docstring).

    ``params``: a dict of floats (``naogait.engine.params.EngineParams`` as a dict);
    ``limits``: ``forward``, ``backward``, ``separation`` [m] and ``turn`` [rad] of a step;
    ``centroid``: the left sole's centroid (x, y) [m] in its sole frame (the right mirrored);
    ``com_offset``: the CoM (x, y, z) [m] in the torso frame of the walking posture;
    ``cycle``: the tick's period [s] (the robot's)."""

    def __init__(self, params, limits, centroid, com_offset, cycle=CYCLE):
        # type: (dict[str, float], dict[str, float], tuple[float, float], tuple[float, float, float], float) -> None
        self.dt = float(cycle)
        self.p = dict(params)
        # the per-tick rates (feedback; learnt bias walking, standing) at this cycle: the same
        # rates per second on a robot of another cycle
        self.rates = [self.p["feedback"], BIAS_RATE, STAND_BIAS_RATE]
        if self.dt != CYCLE:
            self.rates = [1.0 - (1.0 - r) ** (self.dt / CYCLE) for r in self.rates]
        self.lim = dict(limits)
        self.lag = int(round(self.p.get("compare_delay", 0.0) / self.dt))
        self.centroid = (float(centroid[0]), float(centroid[1]))
        self.com_offset = tuple(float(v) for v in com_offset)
        z_com = self.p["torso_height"] + self.com_offset[2]
        self.omega = math.sqrt(GRAVITY / z_com)
        self.reset()

    # --- state -------------------------------------------------------------------------------
    def reset(self, left=None, right=None):
        # type: (list[float] | None, list[float] | None) -> None
        """Standing, the soles at ``left``/``right`` (x, y, yaw) (default ±width/2)."""
        w = self.p["width"] / 2.0
        self.feet = {
            "left": list(left) if left is not None else [0.0, w, 0.0],
            "right": list(right) if right is not None else [0.0, -w, 0.0],
        }
        self.mode = STAND
        self.stance = "right"
        self.swing_pos = list(self.feet["left"])
        self.swing_vel = [0.0, 0.0, 0.0]
        self.swing_z = 0.0
        self.t_step = 0.0
        self.T = self.T0 = self.p["step_time"]  # this step's time, and as planned [s]
        mid = self._between()
        self.c = [mid[0], mid[1]]
        self.v = [0.0, 0.0]
        self.zmp = [mid[0], mid[1]]
        self.cmd = [0.0, 0.0, 0.0]
        self.goal = None  # type: list[float] | None
        self.phase_t = 0.0
        self.time = 0.0
        self.steps = []  # type: list[tuple[str, float, float, float]]
        self.exchanges = []  # type: list[float]
        self.catching = False
        self.target = (mid[0], mid[1])
        self.bias = [0.0, 0.0, 0.0, 0.0]
        self.measured = False
        self.hist = []  # type: list[tuple[list[float], list[float]]] # the pattern's (c, v)
        self.speed_fix = [0.0, 0.0]
        self.caught = False
        self._step_key = None  # type: tuple[object, ...] | None
        self._step = None  # type: tuple[list[float], tuple[float, float], tuple[float, float]] | None
        self._nominal_key = None  # type: tuple[object, ...] | None
        self._nominal_dcm = None  # type: tuple[tuple[float, float], tuple[float, float]] | None

    def command(self, vx, vy, turn):
        # type: (float, float, float) -> list[str]
        """Set the velocity command (vx, vy [m/s], turn [rad/s]) in the body frame, clipped to
        the engine's speeds and to what the step limits allow; returns a warning per clipped
        value (non-finite values are 0) (:func:`naogait.engine.steps.clip_command`)."""
        self.cmd, warn = clip_command([vx, vy, turn], self.p, self.lim)
        return warn

    def walk_to(self, x, y, yaw):
        # type: (float, float, float) -> None
        """Walk to the pose (x, y [m], yaw [rad]) of the feet's middle in the odometry frame,
        like NAOqi's moveTo: every tick the command is the pose's error in the body frame
        times :data:`GOAL_GAIN` (at most :data:`GOAL_SPEED` of each speed), until it is within
        :data:`GOAL_TOLERANCE`, where the engine stops."""
        self.goal = [float(x), float(y), float(yaw)]
        self.p_goal = dict(self.p)  # walking to a pose: at most GOAL_SPEED of each speed
        for k in ("max_vx", "max_vx_back", "max_vy", "max_turn"):
            self.p_goal[k] = GOAL_SPEED * self.p[k]

    def _goal_command(self):
        # type: () -> None
        goal, a, b = self.goal or [0.0, 0.0, 0.0], self.feet["left"], self.feet["right"]
        heading = math.atan2(math.sin(a[2]) + math.sin(b[2]), math.cos(a[2]) + math.cos(b[2]))
        ex, ey = rot(-heading, goal[0] - (a[0] + b[0]) / 2.0, goal[1] - (a[1] + b[1]) / 2.0)
        eyaw = wrap(goal[2] - heading)
        dist = math.hypot(ex, ey)
        if dist < GOAL_TOLERANCE[0] and abs(eyaw) < GOAL_TOLERANCE[1]:
            self.goal = None
            ex = ey = eyaw = 0.0
        elif dist > GOAL_FACE and ex > 0.0:  # far and ahead: turn toward it as it walks
            eyaw = math.atan2(ey, ex)
        want = [GOAL_GAIN * ex, GOAL_GAIN * ey, GOAL_GAIN * eyaw]
        self.cmd, _ = clip_command(want, self.p_goal, self.lim)

    # --- geometry ----------------------------------------------------------------------------
    def _point(self, side, pose):
        # type: (str, list[float]) -> tuple[float, float]
        """The ZMP point (the sole centroid) of a sole at ``pose``."""
        cx, cy = self.centroid[0], self.centroid[1] if side == "left" else -self.centroid[1]
        dx, dy = rot(pose[2], cx, cy)
        return pose[0] + dx, pose[1] + dy

    def _between(self):
        # type: () -> tuple[float, float]
        a = self._point("left", self.feet["left"])
        b = self._point("right", self.feet["right"])
        return (a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0

    def _pattern(self, dt):
        # type: (float) -> None
        """The LIPM over ``dt`` with the ZMP fixed at self.zmp (exact)."""
        self.c, self.v = lipm_step(self.c, self.v, self.zmp, self.omega, dt)

    def _nominal(self, swing, st):
        # type: (str, list[float]) -> list[float]
        """Where the command (and the learnt speed correction, except while walking to a pose)
        puts the ``swing`` sole from the other sole at ``st``
        (:func:`naogait.engine.steps.nominal_step`)."""
        v = [self.cmd[0] + self.speed_fix[0], self.cmd[1] + self.speed_fix[1], self.cmd[2]]
        if self.goal is not None:  # walking to a pose: its own loop closes on the position
            v = list(self.cmd)
        T = step_time(self.cmd, self.p)
        return nominal_step(swing, st, v, T, self.p["width"], self.lim)

    def _offset(self, stance, pose):
        # type: (str, list[float]) -> tuple[float, float]
        """The DCM offset b at the start of a step on the ``stance`` sole at ``pose`` such that
        the command's next two steps repeat (b = (L1 e^(wT) + L2) / (e^(2wT) - 1) with L1, L2
        the ZMP points' steps), in the world."""
        e = math.exp(self.omega * step_time(self.cmd, self.p))
        other = "left" if stance == "right" else "right"
        f1 = self._nominal(other, pose)
        f2 = self._nominal(stance, f1)
        z0, z1, z2 = self._point(stance, pose), self._point(other, f1), self._point(stance, f2)
        return (
            ((z1[0] - z0[0]) * e + z2[0] - z1[0]) / (e * e - 1.0),
            ((z1[1] - z0[1]) * e + z2[1] - z1[1]) / (e * e - 1.0),
        )

    def _foothold(self):
        # type: () -> tuple[list[float], float]
        """The swing sole's landing pose from the pattern's capture point (module docstring),
        clipped to the step limits, and how far the clipping moved it [m]."""
        swing = "left" if self.stance == "right" else "right"
        st = self.feet[self.stance]
        w = self.omega
        left_t = max(self.T - self.t_step, 0.0)
        # the nominal step and its DCM offset change only with the stance sole and the command
        c, f = self.cmd, self.speed_fix
        key = (swing, st[0], st[1], st[2], c[0], c[1], c[2], f[0], f[1], self.goal is None)
        step = self._step
        if step is None or key != self._step_key:
            nominal = self._nominal(swing, st)
            zero = self._point(swing, [0.0, 0.0, nominal[2]])
            step = (nominal, self._offset(swing, nominal), zero)
            self._step_key, self._step = key, step
        nominal, (bx, by), zero = step
        xi = [self.c[i] + self.v[i] / w for i in range(2)]
        grow = math.exp(w * left_t)
        xi_T = [self.zmp[i] + (xi[i] - self.zmp[i]) * grow for i in range(2)]
        zx, zy = xi_T[0] - bx, xi_T[1] - by  # the wanted ZMP point of the next stance
        want = [zx - zero[0], zy - zero[1]]
        # clip in the stance sole's frame
        rx, ry = rot(-st[2], want[0] - st[0], want[1] - st[1])
        out_sign = 1.0 if swing == "left" else -1.0
        rx_c = clip(rx, -self.lim["backward"], self.lim["forward"])
        ry_c = out_sign * clip(out_sign * ry, MIN_SEPARATION, self.lim["separation"])
        miss = math.hypot(rx - rx_c, ry - ry_c)
        gx, gy = rot(st[2], rx_c, ry_c)
        return [st[0] + gx, st[1] + gy, nominal[2]], miss

    # --- the tick ------------------------------------------------------------------------------
    def tick(self, meas=None):
        # type: (list[float] | None) -> dict[str, object]
        """One tick (``dt`` [s]). ``meas``: the measured (cx, cy, vx, vy) of the CoM in the odometry
        frame, the loads of the left and right foot [N] and the torso's tilt [rad], or None
        (nothing measured yet). Returns the poses for the next tick (module docstring):
        ``torso`` (x, y, z, yaw), ``left``/``right`` soles (x, y, z, yaw), ``support``
        ("left", "right" or "double"), ``mode``."""
        p = self.p
        dt = self.dt
        self.time += dt
        if meas is not None:
            if meas[6] > p["fall_tilt"]:
                self.mode = FALLEN
            # the slow part of the difference (the servos' sag, the joints' calibration, the
            # estimate's bias) is learnt, the fast part (a push, a slip) pulls the pattern with
            # the robot; standing, the difference is taken as bias at once (STAND_BIAS_RATE)
            k, beta = self.rates[0], self.rates[2 if self.mode == STAND else 1]
            if not self.measured:
                self.measured = True
                self.bias = [meas[0] - self.c[0], meas[1] - self.c[1], 0.0, 0.0]
            # compared with the pattern of ``compare_delay`` ago (0: the current one, no copy)
            rc, rv = self.c, self.v
            if self.lag:
                self.hist.append((list(self.c), list(self.v)))
                del self.hist[: -(self.lag + 1)]
                rc, rv = self.hist[0]
            for i in range(2):
                self.bias[i] += beta * (meas[i] - rc[i] - self.bias[i])
                self.bias[2 + i] += beta * (meas[2 + i] - rv[i] - self.bias[2 + i])
                self.c[i] += k * (meas[i] - self.bias[i] - rc[i])
                self.v[i] += k * (meas[2 + i] - self.bias[2 + i] - rv[i])
        if self.goal is not None:
            self._goal_command()
        moving = abs(self.cmd[0]) + abs(self.cmd[1]) + abs(self.cmd[2]) > 1e-6
        if self.mode == FALLEN:
            return self._out("double")
        if self.mode == STAND and moving:
            self._start()
        if self.mode in (START, STOP, STAND):
            return self._double(dt, moving)
        return self._walk(dt, meas, moving)

    def _start(self):
        # type: () -> None
        """Choose the first swing foot (toward the command) and the weight shift's ZMP."""
        swing = "left" if (self.cmd[1] > 0 or (self.cmd[1] == 0 and self.cmd[2] >= 0)) else "right"
        self.stance = "right" if swing == "left" else "left"
        self.mode, self.phase_t = START, 0.0
        st = self._point(self.stance, self.feet[self.stance])
        bx, by = self._offset(self.stance, self.feet[self.stance])
        target = (st[0] + bx, st[1] + by)  # the ICP where the first step wants it
        self.target = target
        self.zmp = self._dcm_zmp(target, p_time=self.p["start_time"])

    def _dcm_zmp(self, target, p_time):
        # type: (tuple[float, float], float) -> list[float]
        """The constant ZMP that brings the capture point to ``target`` in ``p_time`` [s],
        kept within the two soles' box."""
        a = self._point("left", self.feet["left"])
        b = self._point("right", self.feet["right"])
        return dcm_zmp(self.c, self.v, self.omega, target, p_time, (a, b))

    def _double(self, dt, moving):
        # type: (float, bool) -> dict[str, object]
        """Both feet down: the ZMP is chosen every tick (clipped to the soles' box) so that the
        capture point reaches its target when the phase ends (standing: a 0.3-s horizon), so a
        measured state that differs from the plan is steered back instead of diverging."""
        self.phase_t += dt
        if self.mode == START:
            left = self.p["start_time"] - self.phase_t
            self.zmp = self._dcm_zmp(self.target, max(left, HORIZON_MIN))
        elif self.mode == STOP:
            left = self.p["stop_time"] - self.phase_t
            self.zmp = self._dcm_zmp(self._between(), max(left, HORIZON_MIN))
        else:
            self.zmp = self._dcm_zmp(self._between(), STAND_HORIZON)
        self._pattern(dt)
        if self.mode == START and self.phase_t >= self.p["start_time"]:
            self.mode, self.t_step = WALK, 0.0
            self.T = self.T0 = step_time(self.cmd, self.p)
            swing = "left" if self.stance == "right" else "right"
            self.swing_pos, self.swing_vel, self.swing_z = list(self.feet[swing]), [0.0] * 3, 0.0
            self.zmp = list(self._point(self.stance, self.feet[self.stance]))
        elif self.mode == STOP and self.phase_t >= self.p["stop_time"]:
            self.mode = STAND
        return self._out("double")

    def _walk(self, dt, meas, moving):
        # type: (float, list[float] | None, bool) -> dict[str, object]
        p = self.p
        swing = "left" if self.stance == "right" else "right"
        if self.t_step >= HORIZONTAL * self.T:  # the foot goes down where it is
            target, miss = list(self.swing_pos), 0.0
        else:
            target, miss = self._foothold()
        # not on the step's first tick: its foothold is predicted before the DCM tracking
        # moves the ZMP, and misses by centimetres that the tracking takes back
        self.catching = miss > CATCH_MISS and self.t_step > 0.0
        self.caught = self.caught or self.T < CAUGHT * self.T0
        if self.catching:  # shorten the step: the capture point grows less before the landing
            self.T = max(p["min_step_time"], self.T - 2.0 * dt)
        self.t_step += dt
        self._swing(target, dt)
        self._track()
        self._pattern(dt)
        load = 0.0 if meas is None else meas[4 if swing == "left" else 5]
        landed = self.t_step >= EARLY * self.T and load >= p["contact_load"]
        if landed or self.t_step >= self.T + p["max_late"]:
            self._exchange(swing, moving)
        return self._out(self.stance)

    def _track(self):
        # type: () -> None
        """The stance ZMP for this tick (:data:`DCM_GAIN`): the capture point's nominal path
        on this step is z0 + b e^(w t) (z0 the sole's centroid, b the offset of walking that
        repeats the command's steps, :meth:`_offset`); the ZMP moves from z0 by the gain
        times the error from it, clipped to :data:`ZMP_REACH`, so that the error decays
        instead of being left to the next foothold."""
        st, c, f = self.feet[self.stance], self.cmd, self.speed_fix
        key = (self.stance, st[0], st[1], st[2], c[0], c[1], c[2], f[0], f[1], self.goal is None)
        nominal = self._nominal_dcm
        if nominal is None or key != self._nominal_key:  # once per step and command
            nominal = (self._point(self.stance, st), self._offset(self.stance, st))
            self._nominal_key, self._nominal_dcm = key, nominal
        z0, b = nominal
        # the nominal at the end of the tick this ZMP acts over, held at the step's planned
        # end while a late landing waits (measured better than at the state's own time:
        # docs/engine.md, "DCM tracking")
        g = math.exp(self.omega * min(self.t_step, self.T))
        xi = [self.c[i] + self.v[i] / self.omega for i in range(2)]
        ex, ey = rot(-st[2], xi[0] - z0[0] - b[0] * g, xi[1] - z0[1] - b[1] * g)
        dx = clip(DCM_GAIN[0] * ex, -ZMP_REACH[0], ZMP_REACH[0])
        dy = clip(DCM_GAIN[1] * ey, -ZMP_REACH[1], ZMP_REACH[1])
        gx, gy = rot(st[2], dx, dy)
        self.zmp = [z0[0] + gx, z0[1] + gy]

    def _swing(self, target, dt):
        # type: (list[float], float) -> None
        """Move the swing sole one tick toward ``target`` (module docstring)."""
        # the foot is over its landing point at 80 % of the step, then goes down onto it (a foot
        # that touches early, on sagging servos, lands where it was meant to)
        left_t = max(HORIZONTAL * self.T - (self.t_step - dt), dt)
        goal = list(target)
        goal[2] = self.swing_pos[2] + wrap(goal[2] - self.swing_pos[2])
        self.swing_pos, self.swing_vel = hermite(self.swing_pos, self.swing_vel, goal, left_t, dt)
        # the cycloidal lift, on the floor at DOWN of the step, then pressed PRESS [m] into it
        # (sagging servos hold a foot above its target) until the FSRs feel it
        tau = min(self.t_step / (DOWN * self.T), 1.0)
        self.swing_z = self.p["lift"] * (1.0 - math.cos(2.0 * math.pi * tau)) / 2.0
        if self.t_step >= DOWN * self.T:
            self.swing_z = -PRESS * min((self.t_step - DOWN * self.T) / ((1 - DOWN) * self.T), 1.0)

    def _exchange(self, swing, moving):
        # type: (str, bool) -> None
        """The swing foot has landed where it is: it becomes the stance foot."""
        self.feet[swing] = [self.swing_pos[0], self.swing_pos[1], wrap(self.swing_pos[2])]
        self.steps.append((swing, self.feet[swing][0], self.feet[swing][1], self.feet[swing][2]))
        self.exchanges.append(self.time)
        self.speed_fix = speed_fix(
            self.speed_fix, self.cmd, self.steps, self.exchanges, self.caught
        )
        self.caught = False
        old = self.stance
        self.stance = swing
        self.swing_pos, self.swing_vel, self.swing_z = list(self.feet[old]), [0.0] * 3, 0.0
        self.t_step = 0.0
        self.T = self.T0 = step_time(self.cmd, self.p)
        self.zmp = list(self._point(self.stance, self.feet[self.stance]))
        if not moving and self._closed() and self._capturable():
            self.mode, self.phase_t = STOP, 0.0
            self.zmp = self._dcm_zmp(self._between(), p_time=self.p["stop_time"])

    def _closed(self):
        # type: () -> bool
        """Are the feet side by side (the last step of a stop)?"""
        a, b = self.feet["left"], self.feet["right"]
        dx, _ = rot(-a[2], b[0] - a[0], b[1] - a[1])
        return abs(dx) < 0.015 and abs(wrap(a[2] - b[2])) < 0.05

    def _capturable(self):
        # type: () -> bool
        """Can both feet stop the robot: the capture point within :data:`STOP_REACH` of the
        feet's middle along the heading, the CoM slower along it than :data:`STOP_SPEED`?"""
        mid, a = self._between(), self.feet[self.stance]
        xi = [self.c[i] + self.v[i] / self.omega for i in range(2)]
        dx, _ = rot(-a[2], xi[0] - mid[0], xi[1] - mid[1])
        vx, _ = rot(-a[2], self.v[0], self.v[1])
        return abs(dx) < STOP_REACH and abs(vx) < STOP_SPEED

    def _out(self, support):
        # type: (str) -> dict[str, object]
        feet = {s: list(self.feet[s]) + [0.0] for s in _SIDES}
        if self.mode == WALK:
            swing = "left" if self.stance == "right" else "right"
            x, y, yaw = self.swing_pos
            feet[swing] = [x, y, yaw, self.swing_z]
        yaw = math.atan2(
            math.sin(feet["left"][2]) + math.sin(feet["right"][2]),
            math.cos(feet["left"][2]) + math.cos(feet["right"][2]),
        )
        ox, oy = rot(yaw, self.com_offset[0], self.com_offset[1])
        torso = [self.c[0] - ox, self.c[1] - oy, self.p["torso_height"], yaw]
        return {
            "torso": torso,
            "left": [feet["left"][0], feet["left"][1], feet["left"][3], feet["left"][2]],
            "right": [feet["right"][0], feet["right"][1], feet["right"][3], feet["right"][2]],
            "support": support,
            "mode": self.mode,
        }
