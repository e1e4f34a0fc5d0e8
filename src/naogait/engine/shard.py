"""The engine's worlds over worker processes: :class:`WorldPool`.

Every world of an engine batch runs its robot's code in Python each tick (the estimate, the
engine, the damping: :mod:`naogait.engine.motion`), and neither that Python nor MuJoCo's
``mujoco.batch`` rollout lets another thread run meanwhile (they hold the GIL: measured, a
rollout in a second thread and a Python loop take the sum of their times). So on a machine's
cores the worlds go to worker processes instead of threads: a batch's worlds are split into
one contiguous share per process, each share simulated by :func:`naogait.engine.run.engine_walk`
on one thread, the walks returned in the worlds' order. The worlds do not depend on one
another (tests/engine/test_pushes.py), so the walks are the ones the batch gives in one process
(tests/engine/test_shard.py). The processes are spawned once (``spawn``: fresh interpreters)
and serve every batch until :meth:`WorldPool.close`: starting them costs about 2 s, which a
run of many batches (``robustness --engine``, ``pushes --engine``) pays once.
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from itertools import pairwise
from types import TracebackType
from typing import Any

import mujoco
import numpy as np

from naogait.engine.motion import Command
from naogait.engine.params import EngineParams
from naogait.engine.run import EngineWalk, engine_walk
from naogait.errors import ParameterError
from naogait.sim.config import SimConfig
from naogait.sim.model import SimModel
from naogait.workers import spawn_pool, stop_pool


def _ready() -> bool:
    """A worker's first task: import the engine and load its compiled kernels."""
    from naogait.engine.motion import EngineMotion, straight

    EngineMotion(straight(0.0), 0.1)  # the IK kernel, from numba's cache
    return True


def _share(kwargs: dict[str, Any]) -> list[EngineWalk]:
    return engine_walk(threads=1, **kwargs)


class WorldPool:
    """``processes`` worker processes for engine batches (module docstring); a context
    manager. ``processes`` 1 runs every batch here, on one thread."""

    def __init__(self, processes: int) -> None:
        if isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
            raise ParameterError("processes", processes, "must be an integer >= 1")
        self.processes = processes
        self._pool: ProcessPoolExecutor | None = None

    def start(self) -> WorldPool:
        """Spawn the workers now (they load the engine while the caller works)."""
        if self._pool is None and self.processes > 1:
            self._pool = spawn_pool(self.processes)
            self._warm = [self._pool.submit(_ready) for _ in range(self.processes)]
        return self

    def __enter__(self) -> WorldPool:
        return self.start()

    def __exit__(
        self,
        kind: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close(abort=kind is not None)

    def walk(
        self,
        commands: Sequence[Command],
        duration: float,
        params: EngineParams | None = None,
        cfg: SimConfig | None = None,
        worlds: int = 1,
        models: Sequence[mujoco.MjModel] | None = None,
        extra: np.ndarray | None = None,
        offsets: np.ndarray | None = None,
        window: float = 2.0,
        sim: SimModel | None = None,
        goal: tuple[float, float, float] | None = None,
    ) -> list[EngineWalk]:
        """:func:`~naogait.engine.run.engine_walk` of the batch, its worlds shared out over the
        workers (the same walks, in the worlds' order)."""
        n = len(models) if models is not None else int(worlds)
        base: dict[str, Any] = dict(
            commands=commands, duration=duration, params=params, cfg=cfg, window=window, sim=sim,
            goal=goal,
        )  # fmt: skip
        if self.processes == 1 or n < 2:
            return engine_walk(worlds=n, models=models, extra=extra, offsets=offsets, **base)
        self.start()
        assert self._pool is not None
        cuts = np.linspace(0, n, min(self.processes, n) + 1).round().astype(int)
        futures = []
        for a, b in pairwise(cuts.tolist()):
            share = dict(base, worlds=b - a)
            share["models"] = None if models is None else list(models[a:b])
            share["extra"] = None if extra is None else extra[a:b]
            share["offsets"] = None if offsets is None else offsets[a:b]
            futures.append(self._pool.submit(_share, share))
        return [w for f in futures for w in f.result()]

    def close(self, abort: bool = False) -> None:
        """Stop the workers (at once with ``abort``: an interrupted run)."""
        if self._pool is not None:
            pool, self._pool = self._pool, None
            stop_pool(pool, abort)


__all__ = ["WorldPool"]
