"""The ``naogait`` console script: :func:`naogait.cli.main.main` behind an import guard.

naogait imports MuJoCo, which initialises the OpenGL backend named by ``MUJOCO_GL`` when it is
imported; a backend that is named but not installed makes that import fail. The guard turns
such an environment error into the CLI's one-line message (exit 2) instead of a traceback.
"""

from __future__ import annotations

import os
import sys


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
    sys.exit(main())
