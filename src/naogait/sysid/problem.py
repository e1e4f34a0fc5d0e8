"""One joint's identification problem for :mod:`mujoco.sysid` (:mod:`naogait.sysid.fit`
runs it): its parameters with bounds around the nominal servo, the stand model's residual
over a recording's segment at a given latency, with the servo law's velocity term per
candidate model (a custom rollout), and the toolbox's solver, quiet."""

from __future__ import annotations

import contextlib
import io
import logging
from collections.abc import Callable
from dataclasses import replace
from types import MappingProxyType
from typing import Any, Final

import mujoco
import numpy as np

from naogait.errors import DependencyError
from naogait.model import constants as c
from naogait.model.actuation import ServoParams
from naogait.model.profile import RANGES, JointServo
from naogait.sysid.stand import (
    actuator_columns,
    delayed,
    initial_qpos,
    servo_controls,
    stand_spec,
)

#: The recordings' sample period (the DCM cycle) [s].
TICK: Final = 0.01
#: A joint's segment starts this long [s] before its command first moves and ends this long
#: after it last moves.
MARGIN: Final = (0.2, 0.5)
#: The bounds each fit searches within, as factors of the nominal value (friction: [N m]).
BOUNDS: Final = MappingProxyType(
    {
        "kp": (0.2, 3.0),
        "damping": (0.0, 5.0),
        "armature": (0.1, 10.0),
        "torque_limit": (0.2, 2.0),
    }
)
FRICTION_MAX: Final = 0.5
NUMBERS: Final = tuple(RANGES)


def nominal(joint: str, servo: ServoParams | None = None) -> JointServo:
    s = servo or ServoParams()
    return JointServo(
        s.joint_kp(joint), s.joint_damping(joint), s.joint_armature(joint),
        s.joint_frictionloss(joint), s.joint_torque_limit(joint),
    )  # fmt: skip


def modifier(joint: str, number: str) -> Callable[[Any, Any], None]:
    def apply(spec: Any, p: Any) -> None:
        v = float(p.value[0])
        if number == "kp":
            spec.actuator(joint).gainprm[0] = v
            spec.actuator(joint).biasprm[1] = -v
        elif number == "damping":
            spec.joint(joint).damping = [v, 0.0, 0.0]
        elif number == "armature":
            spec.joint(joint).armature = v
        elif number == "frictionloss":
            spec.joint(joint).frictionloss = v
        else:
            spec.actuator(joint).forcerange = [-v, v]

    return apply


def parameters(joint: str, nom: JointServo, start: JointServo | None = None,
                frozen: tuple[str, ...] = ()) -> Any:  # fmt: skip
    """sysid's parameters of ``joint``: bounds around the nominal numbers (:data:`BOUNDS`),
    starting at ``start`` (default: the nominal), the ``frozen`` ones held."""
    sysid = toolbox()

    params = sysid.ParameterDict()
    for k in NUMBERS:
        v0 = getattr(nom, k)
        if k == "frictionloss":
            lo, hi, v0 = 0.0, FRICTION_MAX, max(v0, 0.01)
        else:
            a, b = BOUNDS[k]
            lo, hi = a * v0, b * v0 if k != "damping" else max(b * v0, 1.0)
        p = sysid.Parameter(k, float(v0), lo, hi, frozen=k in frozen, modifier=modifier(joint, k))
        if start is not None:
            p.value[:] = min(max(getattr(start, k), lo), hi)
        params.add(p)
    return params


def rollout(**kw: Any) -> Any:
    """sysid's rollout with each candidate's own servo law (module docstring)."""
    sysid = toolbox()

    controls = []
    for model, ts in zip(kw["models"], kw["control_signal"], strict=True):
        controls.append(sysid.TimeSeries(ts.times, servo_controls(model, ts.times, ts.data)))
    return sysid.sysid_rollout(
        models=kw["models"],
        datas=kw["datas"],
        control_signal=controls,
        initial_states=kw["initial_states"],
        rollout_signal_mapping=kw["rollout_signal_mapping"],
        rollout_state_mapping=kw["rollout_state_mapping"],
        ctrl_mapping=kw["ctrl_mapping"],
    )


class Problem:
    """One joint's identification problem at one latency."""

    def __init__(self, joint: str, t: np.ndarray, q_cmd: np.ndarray, q_meas: np.ndarray,
                 servo: ServoParams | None) -> None:  # fmt: skip
        self.joint, self.t, self.q_cmd, self.q_meas = joint, t, q_cmd, q_meas
        self.servo = servo

    def with_servo(self, servo: JointServo) -> Problem:
        """The same problem with the joint's numbers ``servo`` in the model (held numbers are
        the model's: sysid applies no frozen one)."""
        base = self.servo or ServoParams()
        joints = MappingProxyType({**base.joints, self.joint: servo})
        return Problem(self.joint, self.t, self.q_cmd, self.q_meas, replace(base, joints=joints))

    def residual_fn(self, ticks: int) -> Any:
        sysid = toolbox()

        spec = stand_spec(self.servo, self.joint)
        model = spec.compile()
        cmd = delayed(self.q_cmd, ticks)
        joints, acts = actuator_columns(model)
        control = np.zeros((len(self.t), model.nu))
        control[:, acts] = cmd[:, joints]
        data = mujoco.MjData(model)
        rest = self.q_meas[: max(1, round(MARGIN[0] / TICK) - 1)].mean(axis=0)  # at rest: the
        state0 = sysid.create_initial_state(  # encoders' noise averaged out
            model, initial_qpos(model, rest), data.qvel, data.act
        )
        k = c.JOINT_INDEX[self.joint]
        sensors = sysid.TimeSeries.from_names(self.t, self.q_meas[:, [k]], model)
        seq = sysid.ModelSequences(self.joint, spec, "stand", state0,
                                   sysid.TimeSeries(self.t, control), sensors)  # fmt: skip
        return sysid.build_residual_fn(models_sequences=[seq], custom_rollout=rollout, n_threads=2)


def toolbox() -> Any:
    """``mujoco.sysid``, or a one-line :class:`DependencyError` (its extra is missing: the
    toolbox's ``__init__`` then hides its own import error)."""
    from mujoco import sysid

    if not hasattr(sysid, "optimize"):
        raise DependencyError(
            "MuJoCo's system-identification toolbox (mujoco.sysid)",
            "pip install 'naogait[sysid]' (or 'mujoco[sysid]')",
        )
    return sysid


def solve(params: Any, residual_fn: Any, iters: int) -> tuple[Any, Any]:
    sysid = toolbox()

    absl = logging.getLogger("absl")
    level = absl.level
    absl.setLevel(logging.ERROR)  # sysid logs its tables at INFO and bound hints at WARNING
    try:  # (its backend prints every iteration: its verbosity flag is shadowed by optimize's)
        with contextlib.redirect_stdout(io.StringIO()):
            return sysid.optimize(params, residual_fn, optimizer="mujoco", verbose=False,
                                  max_iters=iters)  # fmt: skip
    finally:
        absl.setLevel(level)


def cost(fn: Any, params: Any) -> float:
    residuals, _, _ = fn(params.as_vector(), params)
    return float(sum(np.sum(r**2) for r in residuals))


__all__ = [
    "BOUNDS",
    "MARGIN",
    "NUMBERS",
    "TICK",
    "Problem",
    "cost",
    "nominal",
    "parameters",
    "solve",
    "toolbox",
]
