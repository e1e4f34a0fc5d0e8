"""Executors: the same gaits give the same metrics on every backend (exact), bad backends fail
with one line. The Ray tests start a local Ray instance (about 10 s): slow."""

from __future__ import annotations

import pytest

from naogait.errors import ParameterError
from naogait.optimize.executors import BACKENDS, LocalExecutor, executor
from naogait.optimize.measure import TrialSet
from naogait.pipeline import resolve


def test_backend_names_are_checked() -> None:
    with pytest.raises(ParameterError, match="--threads"):
        LocalExecutor(0)
    assert BACKENDS == ("local", "ray")
    assert isinstance(executor("local", 2), LocalExecutor)
    with pytest.raises(ParameterError, match="valid backends: local, ray"):
        executor("dask")
    with pytest.raises(ParameterError, match="is for --backend ray"):
        executor("local", 2, "auto")


@pytest.mark.slow
def test_ray_gives_the_local_metrics_exactly() -> None:
    params = [resolve(n).params for n in ("aldebaran", "double-support", "optimized")]
    trials = TrialSet(2, seed=4)
    pool = LocalExecutor(2)
    try:
        local = pool.measure(params, None, trials)
    finally:
        pool.close()
    assert LocalExecutor(1).measure(params, None, trials) == local  # processes = in process
    run = executor("ray", 2)
    try:
        remote = run.measure(params, None, trials)
        assert run.measure([], None, None) == []
    finally:
        run.close()
    assert remote == local  # dataclass equality: every float identical


@pytest.mark.slow
def test_unreachable_ray_address_is_one_line() -> None:
    with pytest.raises(ParameterError, match="cannot reach a Ray cluster") as err:
        executor("ray", 2, "127.0.0.1:1")
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("address", ["nohost", "h:0", "h:99999", "ray://:10001"])
def test_malformed_ray_address(address: str) -> None:
    pytest.importorskip("ray")
    with pytest.raises(ParameterError, match="expects HOST:PORT"):
        executor("ray", 2, address)


def test_what_a_worker_process_receives_pickles() -> None:
    """The local backend sends settings to worker processes: they must survive pickle
    (read-only tables included) unchanged."""
    import pickle

    import naogait.optimize.executors  # noqa: F401  (registers the mappingproxy reducer)
    from naogait.control.config import ControllerConfig
    from naogait.sim.config import SimConfig

    for obj in (SimConfig(), SimConfig(controller=ControllerConfig()), TrialSet(3, seed=2)):
        assert pickle.loads(pickle.dumps(obj)) == obj
    params = resolve("aldebaran").params
    assert pickle.loads(pickle.dumps(params)) == params
