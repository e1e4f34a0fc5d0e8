"""Where the optimiser's simulations run: one interface, two backends.

An executor measures a batch of gaits (:func:`naogait.optimize.measure.measure`) and returns
their metrics in order. ``local`` (default, no setup): this machine, ``threads`` worker
processes.
``ray``: a Ray cluster (``address``, e.g. ``ray://head:10001`` or ``auto``; without one naogait
starts a local Ray instance): the batch is split into chunks, one Ray task per chunk, each
simulating its walks one at a time. Simulations are deterministic and do not depend on the
thread count, so the same batch gives the same metrics on either backend (tested).
Multi-node use: docs/optimization.md, "On a cluster".
"""

from __future__ import annotations

import math
import socket
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Protocol

from naogait.errors import DependencyError, ParameterError
from naogait.gait.params import GaitParams
from naogait.optimize.measure import Metrics, TrialSet, measure
from naogait.sim.config import SimConfig
from naogait.workers import spawn_pool, stop_pool

BACKENDS = ("local", "ray")


class Executor(Protocol):
    """Measures batches of gaits."""

    name: str

    def measure(
        self, params: Sequence[GaitParams], cfg: SimConfig | None, trials: TrialSet | None
    ) -> list[Metrics]: ...

    def close(self, abort: bool = False) -> None: ...


class LocalExecutor:
    """This machine, ``threads`` worker processes (one: this process).

    Each worker process measures whole gaits (generation, IK, simulation, indices), so the
    per-walk Python work runs in parallel too; with threads in one process it would hold the
    GIL between the simulations (measured: 2.5 walks/s on 2 cores with threads against 4.4
    with processes, benchmarks/bench_optimize.py). The pool starts on the first batch
    (``spawn``: a fresh interpreter, no state forked from this one) and lives until
    :meth:`close`."""

    name = "local"

    def __init__(self, threads: int = 2) -> None:
        if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
            raise ParameterError("--threads", threads, "must be an integer >= 1")
        self.threads = threads
        self._pool: ProcessPoolExecutor | None = None

    def measure(
        self, params: Sequence[GaitParams], cfg: SimConfig | None, trials: TrialSet | None
    ) -> list[Metrics]:
        items = list(params)
        if self.threads == 1 or len(items) < 2:
            return measure(items, cfg, 1, trials)
        if self._pool is None:
            self._pool = spawn_pool(self.threads)
        chunks = _chunks(items, self.threads)
        futures = [self._pool.submit(_measure_chunk, ch, cfg, trials) for ch in chunks]
        return [m for f in futures for m in f.result()]

    def close(self, abort: bool = False) -> None:
        """Stop the worker processes: after their running batch, or at once (``abort``: an
        interrupted run, whose unfinished walks are lost anyway)."""
        if self._pool is not None:
            pool, self._pool = self._pool, None
            stop_pool(pool, abort)


def _chunks(items: list[GaitParams], workers: int) -> list[list[GaitParams]]:
    """About two chunks per worker, in order."""
    size = max(1, math.ceil(len(items) / (2 * workers)))
    return [items[a : a + size] for a in range(0, len(items), size)]


def _measure_chunk(
    params: list[GaitParams], cfg: SimConfig | None, trials: TrialSet | None
) -> list[Metrics]:
    return measure(params, cfg, 1, trials)


def _check_reachable(address: str, timeout_s: float = 5.0) -> None:
    """A one-line error for a cluster address nothing answers on (Ray itself retries for
    minutes): ``HOST:PORT`` or ``ray://HOST:PORT`` must accept a TCP connection within
    ``timeout_s`` [s]. ``auto`` and ``local`` are Ray's own and left to it."""
    if address in ("auto", "local"):
        return
    target = address.removeprefix("ray://")
    host, sep, port = target.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ParameterError(
            "--address", address, "expects HOST:PORT, ray://HOST:PORT, auto or local"
        )
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise ParameterError(
            "--address", address, f"cannot reach a Ray cluster there ({exc.strerror or exc})"
        ) from None


class RayExecutor:
    """A Ray cluster: one task per chunk of the batch (about two chunks per CPU)."""

    name = "ray"

    def __init__(self, address: str | None = None, cpus: int | None = None) -> None:
        try:
            import ray
        except ImportError:
            raise DependencyError("--backend ray (Ray)", "pip install 'naogait[ray]'") from None
        self.ray = ray
        self.started = not ray.is_initialized()
        if self.started and address:
            _check_reachable(address)
        if self.started:
            kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
            if address:
                kwargs["address"] = address
            elif cpus:
                kwargs["num_cpus"] = cpus
            try:
                ray.init(**kwargs)
            except (ConnectionError, ValueError, RuntimeError) as exc:
                raise ParameterError(
                    "--address", address, f"cannot reach a Ray cluster there ({exc})"
                ) from None
        self.remote = ray.remote(num_cpus=1)(_measure_chunk)
        self.cpus = max(1, int(ray.cluster_resources().get("CPU", 1)))

    def measure(
        self, params: Sequence[GaitParams], cfg: SimConfig | None, trials: TrialSet | None
    ) -> list[Metrics]:
        items = list(params)
        if not items:
            return []
        futures = [self.remote.remote(ch, cfg, trials) for ch in _chunks(items, self.cpus)]
        return [m for part in self.ray.get(futures) for m in part]

    def close(self, abort: bool = False) -> None:
        if self.started and self.ray.is_initialized():
            self.ray.shutdown()


def executor(backend: str = "local", threads: int = 2, address: str | None = None) -> Executor:
    """The executor of a backend name (one-line error naming the valid ones)."""
    if backend == "local":
        if address:
            raise ParameterError("--address", address, "is for --backend ray")
        return LocalExecutor(threads)
    if backend == "ray":
        return RayExecutor(address, threads if not address else None)
    raise ParameterError("--backend", backend, f"valid backends: {', '.join(BACKENDS)}")


__all__ = ["BACKENDS", "Executor", "LocalExecutor", "RayExecutor", "executor"]
