"""The engine's worlds over worker processes (naogait.engine.shard.WorldPool): the walks of
a batch shared out are the batch's in one process, exactly and in the worlds' order, and an
error raised in a worker reaches the caller as itself."""

from __future__ import annotations

import numpy as np
import pytest

from naogait.engine.motion import straight
from naogait.engine.run import engine_model, engine_walk
from naogait.engine.shard import WorldPool
from naogait.errors import ParameterError
from naogait.sim.config import SimConfig
from naogait.sim.controls import add_push


def test_shared_out_worlds_walk_as_in_one_process() -> None:
    """Three worlds (two pushed differently) over two processes = one batch here (exactly:
    the worlds do not depend on one another); a bad duration is refused from the worker."""
    cfg = SimConfig()
    sim = engine_model(cfg)
    span = 2.0
    n = round(cfg.settle / cfg.timestep) + round(span / cfg.timestep) + 1
    extra = np.zeros((3, n, sim.mj.nu))
    k = round(cfg.settle / cfg.timestep) + round(1.2 / cfg.timestep)
    add_push(extra[1], sim, k, (2.5, 0.0), 0.1, cfg.timestep)
    add_push(extra[2], sim, k, (0.0, -1.5), 0.1, cfg.timestep)
    here = engine_walk(straight(0.15), span, cfg=cfg, worlds=3, extra=extra, sim=sim)
    with WorldPool(2) as pool:
        there = pool.walk(straight(0.15), span, cfg=cfg, worlds=3, extra=extra, sim=sim)
        with pytest.raises(ParameterError, match="duration"):
            pool.walk(straight(0.15), -1.0, cfg=cfg, worlds=2, sim=sim)
    assert there == here
    assert len({w.final_pose for w in here}) == 3  # the pushes made three different walks


def test_one_process_runs_here() -> None:
    with WorldPool(1) as pool:
        assert pool.walk(straight(0.1), 0.5, worlds=2) == engine_walk(straight(0.1), 0.5, worlds=2)
    with pytest.raises(ParameterError):
        WorldPool(0)
