"""naogait's errors pickle as themselves (an error raised in a worker process, the engine's
:class:`~naogait.engine.shard.WorldPool` or the optimiser's, reaches the caller with its
message and data; before, one whose constructor takes several arguments broke the pool)."""

from __future__ import annotations

import pickle

import pytest

from naogait import errors as E

CASES = [
    E.UnknownJointError("LFoot", ["LKneePitch"]),
    E.JointLimitError("LKneePitch", 2.5, -0.09, 2.11, time=1.2),
    E.ParameterError("duration", -1.0, "must be > 0"),
    E.InfeasibleGaitError("step_length", 0.2, "too long", 0.5),
    E.GaitFileError("gait.toml", "unknown key 'x'"),
    E.ProblemSizeError("trials", 10**7, 10**5, "too many"),
    E.PlanError(3, "step length", 0.12, 0.08, "m", "forward", below=False),
    E.UnreachableError("left", 0.3, 0.01, 0.2, False),
    E.IKResidualError(0.1, 1e-3, 1e-6),
    E.RecordingError("rec.csv", "time goes backwards at row 3"),
    E.UnsafeTrajectoryError("walk", ["LKneePitch too fast"]),
    E.ResultsFileError("runs.json", "not JSON"),
    E.DependencyError("ray", "pip install naogait[optimize]"),
    E.ModelDataError("the masses do not add up"),
]


@pytest.mark.parametrize("error", CASES, ids=lambda e: type(e).__name__)
def test_an_error_pickles_as_itself(error: E.NaogaitError) -> None:
    """The same class, message and attributes (exactly)."""
    back = pickle.loads(pickle.dumps(error))
    assert type(back) is type(error)
    assert str(back) == str(error)
    assert vars(back) == vars(error)


def test_every_error_class_is_covered() -> None:
    """A new error class gets a case here (so its pickling is tested)."""
    classes = {v for v in vars(E).values() if isinstance(v, type) and issubclass(v, E.NaogaitError)}
    assert classes - {E.NaogaitError} == {type(e) for e in CASES}
