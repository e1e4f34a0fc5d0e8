"""naogait's worker processes: one way to start a pool of them and one way to stop it.

The optimiser (:mod:`naogait.optimize.executors`) and the engine's worlds
(:mod:`naogait.engine.shard`) run Python-heavy simulations in worker processes (threads would
hold the GIL). Workers are spawned (fresh interpreters: no state forked from the caller's)
and ignore Ctrl-C, which is the parent's to handle (it keeps what finished and exits 130).
"""

from __future__ import annotations

import signal
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context


def _quiet() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def spawn_pool(processes: int) -> ProcessPoolExecutor:
    """A pool of ``processes`` spawned workers that leave Ctrl-C to the parent."""
    return ProcessPoolExecutor(processes, mp_context=get_context("spawn"), initializer=_quiet)


def stop_pool(pool: ProcessPoolExecutor, abort: bool = False) -> None:
    """Stop ``pool``'s workers: after their running tasks, or at once (``abort``: an
    interrupted run, whose unfinished tasks are lost anyway)."""
    if abort:
        for proc in list(getattr(pool, "_processes", {}).values()):
            proc.terminate()
        pool.shutdown(wait=False, cancel_futures=True)
    else:
        pool.shutdown(cancel_futures=True)


__all__ = ["spawn_pool", "stop_pool"]
