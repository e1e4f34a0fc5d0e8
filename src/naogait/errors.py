"""The exceptions of naogait: one root, one subclass per domain, each carrying its data.

The CLI turns any :class:`NaogaitError` into a one-line message and exit code 2. Library users
can catch the root class or a specific subclass and read the structured attributes
(``joint``, ``value``, ``lower``, ``upper``, ``time``, ``step`` ...), never parse the message.

Domains: robot model (:class:`UnknownJointError`, :class:`JointLimitError`,
:class:`ModelDataError`), parameters and files (:class:`ParameterError`,
:class:`GaitFileError`, :class:`ProblemSizeError`), gaits and plans
(:class:`InfeasibleGaitError`, :class:`PlanError`), kinematics (:class:`UnreachableError`,
:class:`IKResidualError`), recordings (:class:`RecordingError`), export
(:class:`UnsafeTrajectoryError`), optimisation (:class:`ResultsFileError`) and the
environment (:class:`DependencyError`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence


def show(value: object) -> str:
    """A value as a user reads it: plain numbers (no ``np.float64(...)``), strings quoted."""
    if isinstance(value, bool):
        return str(value).lower()
    try:
        import numpy as np

        if isinstance(value, np.generic):
            value = value.item()
        if isinstance(value, np.ndarray):
            value = value.tolist()
    except ImportError:  # pragma: no cover - numpy is a dependency
        pass
    if isinstance(value, float):
        if not math.isfinite(value):
            return str(value)
        return f"{value:.6g}"
    if isinstance(value, tuple | list):
        return "(" + ", ".join(show(v) for v in value) + ")"
    if isinstance(value, str):
        return repr(value)
    return str(value)


def _rebuilt(
    kind: type[NaogaitError], args: tuple[object, ...], state: dict[str, object]
) -> NaogaitError:
    error = kind.__new__(kind)
    Exception.__init__(error, *args)
    error.__dict__.update(state)
    return error


class NaogaitError(Exception):
    """Root of every error raised on purpose by naogait.

    Every one pickles with its message and data (an error raised in a worker process reaches
    the caller as itself), whatever its subclass's constructor takes."""

    def __reduce__(self) -> tuple[object, ...]:
        return (_rebuilt, (type(self), self.args, dict(self.__dict__)))


def expect(value: object, types: type | tuple[type, ...], name: str) -> None:
    """Refuse an argument of the wrong type with a :class:`ParameterError` naming what was
    expected (the public API's functions check their arguments with it)."""
    if not isinstance(value, types):
        kinds = types if isinstance(types, tuple) else (types,)
        want = " or ".join(k.__name__ for k in kinds)
        raise ParameterError(name, type(value).__name__, f"must be a {want}")


def expect_choice(value: object, choices: Sequence[object], name: str) -> None:
    """Refuse a value that is not one of ``choices``."""
    if not isinstance(value, str | int | float) or value not in choices:
        raise ParameterError(name, value, f"must be one of {', '.join(map(repr, choices))}")


class UnknownJointError(NaogaitError, KeyError):
    """A joint name that is not one of the Nao V5 NAOqi joint names."""

    def __init__(self, joint: str, valid: Iterable[str]) -> None:
        self.joint = joint
        self.valid = tuple(valid)
        super().__init__(f"unknown joint {joint!r}; valid joints: {', '.join(self.valid)}")

    def __str__(self) -> str:  # KeyError would otherwise quote the message
        return str(self.args[0])


class JointLimitError(NaogaitError, ValueError):
    """A joint angle [rad] outside the joint's range [lower, upper] [rad].

    ``time`` [s] is set when the angle comes from a trajectory sample.
    """

    def __init__(
        self,
        joint: str,
        value: float,
        lower: float,
        upper: float,
        time: float | None = None,
    ) -> None:
        self.joint = joint
        self.value = float(value)
        self.lower = float(lower)
        self.upper = float(upper)
        self.time = time
        at = "" if time is None else f" at t = {time:.3f} s"
        super().__init__(
            f"{joint} = {self.value:.6g} rad{at} is outside its range "
            f"[{self.lower:.6g}, {self.upper:.6g}] rad"
        )


class ParameterError(NaogaitError, ValueError):
    """A configuration or function parameter with an invalid value.

    Attributes:
        name: the parameter.
        value: its value (SI units inside naogait).
        reason: what is wrong, and what would be valid.
        shown: the value as the user wrote it (e.g. ``"-38.5 mm"`` from a gait file in thesis
            units); the message uses it instead of ``value`` when given.
    """

    def __init__(self, name: str, value: object, reason: str, shown: str | None = None) -> None:
        self.name = name
        self.value = value
        self.reason = reason
        self.shown = shown
        super().__init__(f"{name} = {shown if shown is not None else show(value)}: {reason}")

    def with_shown(self, shown: str) -> ParameterError:
        """The same error, the value shown as ``shown`` (same class and attributes)."""
        err = type(self).__new__(type(self))
        err.__dict__.update(self.__dict__)
        err.shown = shown
        Exception.__init__(err, f"{self.name} = {shown}: {self.reason}")
        return err


class InfeasibleGaitError(ParameterError):
    """A gait whose parameters are valid one by one but that the robot cannot perform (legs
    out of reach, a sole below the floor): ``name`` is the parameter to change, ``time`` [s]
    the first sample concerned."""

    def __init__(
        self, name: str, value: object, reason: str, time: float, shown: str | None = None
    ) -> None:
        self.time = time
        super().__init__(name, value, reason, shown)


class GaitFileError(NaogaitError):
    """A gait or configuration file that cannot be used: ``path`` and ``reason``."""

    def __init__(self, path: str, reason: str) -> None:
        self.path, self.reason = path, reason
        super().__init__(f"{path}: {reason}")


class ProblemSizeError(ParameterError):
    """A problem too large to compute (samples, steps, trials): ``limit`` is the bound."""

    def __init__(self, name: str, value: object, limit: object, reason: str) -> None:
        self.limit = limit
        super().__init__(name, value, reason)


class PlanError(NaogaitError, ValueError):
    """A footstep plan that breaks a limit: ``step`` (1-based, 0 for the whole plan),
    ``quantity``, ``value`` and ``limit`` in the units named by ``unit``."""

    def __init__(
        self,
        step: int,
        quantity: str,
        value: float,
        limit: float,
        unit: str,
        why: str = "",
        *,
        below: bool = False,
    ) -> None:
        self.step, self.quantity = step, quantity
        self.value, self.limit, self.unit = float(value), float(limit), unit
        where = f"step {step}" if step else "plan"
        extra = f" ({why})" if why else ""
        relation = "below its minimum" if below else "beyond its limit"
        u = f" {unit}" if unit else ""
        super().__init__(
            f"{where}: {quantity} {self.value:.4g}{u} is {relation} {self.limit:.4g}{u}{extra}"
        )


class UnreachableError(NaogaitError, ValueError):
    """A leg target out of reach: ``time`` [s] of the first bad sample, ``excess`` [m] beyond
    the stretched (or under the folded) leg, ``side``."""

    def __init__(self, side: str, time: float, excess: float, reach: float, folded: bool) -> None:
        self.side, self.time, self.excess = side, time, excess
        what = "closer than the folded" if folded else "beyond the stretched"
        super().__init__(
            f"{side} leg target at t = {time:.3f} s is {excess * 1e3:.3f} mm {what} leg "
            f"({reach * 1e3:.1f} mm hip-to-ankle)"
        )


class IKResidualError(NaogaitError):
    """The coupled inverse kinematics leaves the swing foot's orientation off by more than the
    tolerance: ``time`` [s] of the worst sample, ``error`` and ``tolerance`` [rad]."""

    def __init__(self, time: float, error: float, tolerance: float) -> None:
        self.time, self.error, self.tolerance = time, error, tolerance
        super().__init__(
            f"the coupled IK misses the swing-foot orientation by {math.degrees(error):.2f} deg "
            f"at t = {time:.2f} s (tolerance {math.degrees(tolerance):.2f} deg): the HipYawPitch "
            "coupling cannot realise this foot motion (reduce the foot/pelvis rotations)"
        )


class RecordingError(NaogaitError):
    """A recording (CSV) that cannot be used: ``path`` and ``reason``."""

    def __init__(self, path: str, reason: str) -> None:
        self.path, self.reason = path, reason
        super().__init__(f"recording {path}: {reason}")


class UnsafeTrajectoryError(NaogaitError):
    """A trajectory that breaks a safety rule for the real robot: ``violations`` lists them
    (the message names the first)."""

    def __init__(self, what: str, violations: Sequence[object], forceable: bool = True) -> None:
        self.violations = tuple(violations)
        self.forceable = forceable
        hint = "--force to export anyway" if forceable else "not exported even with --force"
        super().__init__(
            f"refused to export {what}: {violations[0]} ({len(violations)} violation(s); {hint})"
        )


class ResultsFileError(NaogaitError):
    """An optimisation results file that cannot be used: ``path`` and ``reason``."""

    def __init__(self, path: str, reason: str) -> None:
        self.path, self.reason = path, reason
        super().__init__(f"results file {path}: {reason}")


class DependencyError(NaogaitError):
    """An optional dependency or system facility that is missing: ``what`` and how to get it."""

    def __init__(self, what: str, how: str) -> None:
        self.what, self.how = what, how
        super().__init__(f"{what} is not available: {how}")


class ModelDataError(NaogaitError):
    """The robot's packaged data are inconsistent (a bug in naogait, not a user error)."""
