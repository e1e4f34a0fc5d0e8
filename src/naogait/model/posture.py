"""Named postures of the Nao, as NAOqi joint-angle vectors [rad] of shape (24,).

``zero`` is NAOqi's zero posture (legs straight, arms stretched forward), with the elbow
rolls moved to the edge of their range (+-2 deg) since 0 lies just outside it.
``walk_init`` is naogait's initial walking posture: knees bent so that the torso is upright
over flat feet (hip pitch + knee + ankle pitch = 0), arms hanging beside the body. It is close
to NAOqi's StandInit (which leans the torso slightly) and is the default standing posture of
the simulation tests.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Final

import numpy as np

from naogait.errors import ParameterError
from naogait.model import constants as c


def from_dict(angles: dict[str, float], base: np.ndarray | None = None) -> np.ndarray:
    """A (24,) NAOqi vector [rad] from joint names; missing joints come from ``base`` (zeros).

    Unknown names raise :class:`~naogait.errors.UnknownJointError`.
    """
    q = np.zeros(c.N_JOINTS) if base is None else np.array(base, dtype=float)
    for name, value in angles.items():
        q[c.joint_index(name)] = value
    return q


_WALK_INIT = {
    "LHipPitch": -0.40,
    "LKneePitch": 0.80,
    "LAnklePitch": -0.40,
    "RHipPitch": -0.40,
    "RKneePitch": 0.80,
    "RAnklePitch": -0.40,
    "LShoulderPitch": 1.45,
    "LShoulderRoll": 0.15,
    "LElbowYaw": -1.2,
    "LElbowRoll": -0.5,
    "RShoulderPitch": 1.45,
    "RShoulderRoll": -0.15,
    "RElbowYaw": 1.2,
    "RElbowRoll": 0.5,
}

POSTURES: Final = MappingProxyType(
    {
        # NAOqi's zero posture has ElbowRoll = 0, just outside the elbows' range: clip to it.
        "zero": np.clip(from_dict({}), c.LOWER, c.UPPER),
        "walk_init": from_dict(_WALK_INIT),
    }
)
for _q in POSTURES.values():
    _q.setflags(write=False)


def posture(name: str) -> np.ndarray:
    """A named posture (see :data:`POSTURES`)."""
    try:
        return POSTURES[name]
    except KeyError:
        raise ParameterError("posture", name, f"valid postures: {', '.join(POSTURES)}") from None
