"""Compile naogait's numba kernels into their on-disk cache (``python -m naogait.warmup``).

The kernels (``dynamics/kernel.py``, ``sim/fsr.py``, ``sim/sensing.py``,
``engine/legs_kernel.py``) are compiled on
first use and cached beside their modules (``cache=True``); ``make`` runs this once after
installing so that the first simulation of every later process (a verb, a test worker)
loads them instead of compiling them. Prints what it did and how long it took.
"""

from __future__ import annotations

import time


def main() -> None:
    t0 = time.perf_counter()
    from naogait.pipeline import run

    run("elementary")  # Newton-Euler kernel, rigid-plate FSRs
    from naogait.control.config import ControllerConfig
    from naogait.sim.config import SimConfig

    run("elementary", SimConfig(controller=ControllerConfig()))  # the sensors of the simulator loop
    from naogait.engine.motion import EngineMotion, straight

    EngineMotion(straight(0.0), 0.1)  # the engine's IK of many worlds
    print(f"naogait: numba kernels compiled and cached in {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
