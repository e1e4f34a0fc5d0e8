"""The walk engine's step geometry (robot code, like :mod:`naogait.engine.core`: plain Python
for the Nao's Python 2.7 and Python 3, no numpy): the steps a command asks for, the speed the
steps made, the swing foot's re-targeted motion. Lengths in m, angles in rad, times in s."""

import math

#: The soles' separation below which they would touch (centre to centre) [m].
MIN_SEPARATION = 0.085
#: A closing step of a sideways walk keeps this much [m] above :data:`MIN_SEPARATION`.
SEPARATION_MARGIN = 0.003
#: The share of the speed the last stride missed that is added to the planned command, per
#: step, and the most that may be added [m/s].
SPEED_GAIN = 0.3
SPEED_FIX_MAX = 0.05
#: From this sideways command on [m/s] a step lasts ``side_step_time``; slower, its time goes
#: linearly from ``step_time`` (at 0) to it (docs/engine.md, "Sideways steps").
SIDE_FULL = 0.04


def rot(yaw, x, y):
    # type: (float, float, float) -> tuple[float, float]
    """(x, y) turned by ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    return c * x - s * y, s * x + c * y


def wrap(a):
    # type: (float) -> float
    """An angle in [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def clip(x, lo, hi):
    # type: (float, float, float) -> float
    return max(lo, min(hi, x))


def step_time(cmd, p):
    # type: (list[float], dict[str, float]) -> float
    """The time [s] of a step planned for the command ``cmd`` (vx, vy [m/s], turn [rad/s]):
    ``step_time``, going linearly to ``side_step_time`` as the sideways speed goes to
    :data:`SIDE_FULL`."""
    share = min(abs(cmd[1]) / SIDE_FULL, 1.0)
    return p["step_time"] + share * (p["side_step_time"] - p["step_time"])


def clip_command(cmd, p, limits):
    # type: (list[float], dict[str, float], dict[str, float]) -> tuple[list[float], list[str]]
    """A command (vx, vy [m/s], turn [rad/s]) clipped to the engine's speeds ``p`` and to what
    the step ``limits`` allow (a step forward or back at most the forward or backward limit in
    ``step_time``; a sideways stride, of ``side_step_time`` steps, opens the stance to the
    widest separation and closes it to the narrowest; a turning stride turns by twice the turn
    limit), then scaled into the ellipsoid of the three maxima, and a warning per clipped
    value; a non-finite value is 0."""
    T = p["step_time"]
    side = p["side_step_time"]
    vy_max = (limits["separation"] - MIN_SEPARATION - SEPARATION_MARGIN) / (2 * side)
    vy_max = min(p["max_vy"], vy_max)
    turn_max = min(p["max_turn"], limits["turn"] / T)
    vx_max = min(p["max_vx"], limits["forward"] / T)
    vx_back = min(p["max_vx_back"], limits["backward"] / T)
    warn = []
    out = []
    for name, v, lo, hi in (
        ("vx", cmd[0], -vx_back, vx_max),
        ("vy", cmd[1], -vy_max, vy_max),
        ("turn", cmd[2], -turn_max, turn_max),
    ):
        v = float(v)
        if v != v or abs(v) == float("inf"):  # (math.isfinite is not in Python 2.7)
            warn.append("%s is not a number: 0 used" % name)
            v = 0.0
        elif v < lo or v > hi:
            warn.append("%s = %.4g clipped to [%.4g, %.4g]" % (name, v, lo, hi))
            v = clip(v, lo, hi)
        out.append(v)
    # together (a diagonal, a curve): within the ellipsoid of the three maxima
    maxima = (vx_max if out[0] >= 0 else vx_back, vy_max, turn_max)
    norm = math.sqrt(sum((out[i] / maxima[i]) ** 2 for i in range(3) if maxima[i] > 0))
    if norm > 1.0 + 1e-9:
        out = [v / norm for v in out]
        warn.append("the command together is %.3g of what the steps allow: scaled down" % norm)
    return out, warn


def nominal_step(swing, st, velocity, step_time, width, limits):
    # type: (str, list[float], list[float], float, float, dict[str, float]) -> list[float]
    """The pose (x, y, yaw) the command ``velocity`` (vx, vy [m/s], turn [rad/s]) puts the
    ``swing`` sole at from the other sole at ``st``: sideways, the step toward the command
    opens the stance by the stride's width and the next closes it to the narrowest allowed;
    turning, the sole on the turn's side turns by the stride's yaw (up to the turn limit) and
    the other comes parallel, taking what is left (B-Human's rule); never farther ahead or
    back than the step limits."""
    sgn = 1.0 if swing == "left" else -1.0
    vx, vy, w = velocity
    d = abs(vy) * step_time
    close = max(MIN_SEPARATION + SEPARATION_MARGIN, width - d)
    sep = min(close + 2.0 * d, limits["separation"]) if sgn * vy > 0 else close
    two = 2.0 * abs(w) * step_time
    turns = min(two, limits["turn"]) if sgn * w > 0 else max(0.0, two - limits["turn"])
    turns = min(turns, limits["turn"]) * (1.0 if w > 0 else -1.0)
    ahead = clip(vx * step_time, -limits["backward"], limits["forward"])
    dx, dy = rot(st[2] + turns / 2.0, ahead, sgn * sep)
    return [st[0] + dx, st[1] + dy, st[2] + turns]


def speed_fix(fix, cmd, steps, exchanges, caught):
    # type: (list[float], list[float], list[tuple[str, float, float, float]], list[float], bool) -> list[float]
    """The correction [m/s] (x, y, body frame) of the command the steps are planned with,
    after a step: the speed the last stride of one foot made (in its heading) against the
    command ``cmd``, a share :data:`SPEED_GAIN` of the difference added (the robot's sag and
    calibration shorten every step the capture point asks for); halved after a step that
    was ``caught`` (no wind-up while the robot is at its limits); 0 standing."""
    if len(steps) < 3 or abs(cmd[0]) + abs(cmd[1]) < 1e-6:
        return [0.0, 0.0]
    if caught:
        return [0.5 * v for v in fix]
    a, b = steps[-3], steps[-1]
    dt = exchanges[-1] - exchanges[-3]
    made = rot(-b[3], (b[1] - a[1]) / dt, (b[2] - a[2]) / dt)
    return [
        clip(fix[i] + SPEED_GAIN * (cmd[i] - made[i]), -SPEED_FIX_MAX, SPEED_FIX_MAX)
        for i in range(2)
    ]


def hermite(pos, vel, goal, left_t, dt):
    # type: (list[float], list[float], list[float], float, float) -> tuple[list[float], list[float]]
    """One tick ``dt`` along the cubic Hermite from ``pos`` with ``vel`` to ``goal`` with zero
    velocity in ``left_t`` [s] (C1 whenever the goal moves): the new position and velocity."""
    s = min(dt / left_t, 1.0)
    h00, h10, h01 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2
    d00, d10, d01 = (6 * s**2 - 6 * s) / left_t, 3 * s**2 - 4 * s + 1, (6 * s - 6 * s**2) / left_t
    new_pos = [h00 * pos[i] + h10 * left_t * vel[i] + h01 * goal[i] for i in range(len(pos))]
    new_vel = [d00 * pos[i] + d10 * vel[i] + d01 * goal[i] for i in range(len(pos))]
    return new_pos, new_vel
