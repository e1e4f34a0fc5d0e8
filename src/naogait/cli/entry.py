"""The ``naogait`` console script: :func:`naogait.cli.main.main` behind an import guard.

naogait imports MuJoCo, which initialises the OpenGL backend named by ``MUJOCO_GL`` when it is
imported; a backend that is named but not installed makes that import fail. The guard turns
such an environment error into the CLI's one-line message (exit 2) instead of a traceback. A
closed output pipe (``naogait ... --json | head``) ends the program quietly.
"""

from __future__ import annotations

import os
import sys


def _quiet_stdout() -> None:
    """After a broken pipe: point stdout at /dev/null so that Python's final flush is silent."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())


def entry() -> None:
    """Console-script entry point."""
    try:
        from naogait.cli.main import main
    except Exception as exc:  # the environment cannot load naogait's libraries
        backend = os.environ.get("MUJOCO_GL")
        hint = f"; MUJOCO_GL={backend}: unset it or install that OpenGL backend" if backend else ""
        print(
            f"naogait: error: cannot load its libraries ({type(exc).__name__}: {exc}){hint}",
            file=sys.stderr,
        )
        sys.exit(2)
    except KeyboardInterrupt:
        print("naogait: error: interrupted", file=sys.stderr)
        sys.exit(130)
    try:
        code = main()
    except BrokenPipeError:
        _quiet_stdout()
        sys.exit(0)
    sys.exit(code)
