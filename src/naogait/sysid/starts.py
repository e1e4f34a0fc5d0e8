"""Where a joint's full fit starts, and whether its recording shows the torque limit at all
(:func:`fit_from_starts`, used by :func:`naogait.sysid.fit.fit_joint`; docs/sysid.md, "How
the fit works").

A saturating ramp makes the torque limit's valley non-convex, so the full fit starts from
several points and the smallest residual is kept; a servo the recording never saturates
(a light link whose no-load speed, limit over damping, exceeds what the excitation may
command) leaves its limit unpinned, and the fit says so rather than report a number the data
do not contain.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Final

import numpy as np

from naogait.model.profile import JointServo
from naogait.sysid.problem import NUMBERS, Problem, cost, parameters, solve

#: The latency search: per delay a fit of this many iterations, armature and friction held
#: (the numbers the data pin least would otherwise wander to a bound and pick the delay).
SCAN_ITERS: Final = 6
#: With the gain held, the full fit is also started from the nominal numbers (with that gain)
#: and from them with these torque limits (factors of the nominal), the best kept: a
#: saturating ramp makes the limit's valley non-convex (an ankle pitch started at the nominal
#: limit stops at +20 % with 1.30 mrad of residual, at 0.8 of it reaches the truth, +3 %,
#: 1.07 mrad: docs/sysid.md).
RESTARTS: Final = (0.8,)
#: With the torque limit fitted, short fits (:data:`SCAN_ITERS`) start from these limits
#: (factors of the nominal) and the best joins the full fits' starts: a ramp that saturates
#: makes the limit's valley non-convex (a right ankle roll at 0.81 of nominal, started at
#: the nominal, 0.8 or 1.3 of it, stops at +98 % with its residual sum 11 % over the
#: truth's; from 0.6 it finds the truth: docs/sysid.md).
LIMIT_STARTS: Final = (0.6, 1.3)
#: Is the torque limit shown at all? The fit is repeated with the limit held out of reach
#: (this factor of the nominal); unless that worsens the residual sum by :data:`SHOWN_CHI2`
#: times the noise variance (the residuals' mean square), the recording never saturated the
#: servo: the limit keeps its nominal value, unpinned (no sigma), and the other numbers are
#: the out-of-reach fit's (a servo whose no-load speed, limit over damping, exceeds the speed
#: the excitation may command, e.g. a strong ankle roll's 4.9 rad/s against the joint's 4.16).
LIMIT_OFF: Final = 2.0
SHOWN_CHI2: Final = 9.0


def fit_from_starts(
    prob: Problem,
    ticks: int,
    nom: JointServo,
    first: JointServo,
    held: tuple[str, ...],
    iters: int,
    scan: bool,
    test: bool,
) -> tuple[Any, Any, Any, bool]:
    """The full fit from each start (``first``; with the gain held the nominal numbers at that
    gain and :data:`RESTARTS`; with ``scan`` the best of the :data:`LIMIT_STARTS` short fits),
    the best kept; then, with ``test``, the torque limit's (:data:`LIMIT_OFF`): the residual
    function, the parameters, sysid's result and whether the recording shows the limit."""
    joint, fn = prob.joint, prob.residual_fn(ticks)
    tries = [first]
    if "kp" in held:  # the gain known (a one-foot fit): the others' valleys have minima
        at = replace(nom, kp=first.kp)
        if at != first:
            tries.append(at)
        tries += [replace(at, torque_limit=f * at.torque_limit) for f in RESTARTS]
    if scan:
        scans = [replace(first, torque_limit=f * nom.torque_limit) for f in LIMIT_STARTS]
        short = [solve(parameters(joint, nom, s, held), fn, SCAN_ITERS)[0] for s in scans]
        tries.append(servo_of(min(short, key=lambda p: cost(fn, p))))
    fits = [solve(parameters(joint, nom, s, held), fn, iters) for s in tries]
    best, res = min(fits, key=lambda fit: cost(fn, fit[0]))
    if not test:
        return fn, best, res, True
    # the limit out of reach: a held number is the model's (sysid applies no frozen one)
    off = replace(servo_of(best), torque_limit=LIMIT_OFF * nom.torque_limit)
    fn_off = prob.with_servo(off).residual_fn(ticks)
    p_off, res_off = solve(parameters(joint, nom, off, (*held, "torque_limit")), fn_off, iters)
    residuals, _, _ = fn(best.as_vector(), best)
    c_best = float(sum(np.sum(r**2) for r in residuals))  # cost(fn, best), one rollout
    if cost(fn_off, p_off) - c_best >= SHOWN_CHI2 * c_best / sum(r.size for r in residuals):
        return fn, best, res, True
    unshown = replace(servo_of(p_off), torque_limit=nom.torque_limit)  # unpinned: the nominal
    return fn, parameters(joint, nom, unshown, held), res_off, False


def servo_of(p: Any) -> JointServo:
    """A sysid parameter set's numbers."""
    return JointServo(**{k: float(p[k].value[0]) for k in NUMBERS})


__all__ = [
    "LIMIT_OFF",
    "LIMIT_STARTS",
    "RESTARTS",
    "SCAN_ITERS",
    "SHOWN_CHI2",
    "fit_from_starts",
    "servo_of",
]
