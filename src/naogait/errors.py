"""The exceptions of naogait: one root, one subclass per domain, each carrying its data.

The CLI turns any :class:`NaogaitError` into a one-line message and exit code 2. Library users
can catch the root class or a specific subclass and read the structured attributes
(``joint``, ``value``, ``lower``, ``upper``, ``time`` ...), never parse the message.
"""

from __future__ import annotations

from collections.abc import Iterable


class NaogaitError(Exception):
    """Root of every error raised on purpose by naogait."""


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
    """A configuration or function parameter with an invalid value."""

    def __init__(self, name: str, value: object, reason: str) -> None:
        self.name = name
        self.value = value
        self.reason = reason
        super().__init__(f"{name} = {value!r}: {reason}")


class ModelDataError(NaogaitError):
    """The robot's packaged data are inconsistent (a bug in naogait, not a user error)."""
