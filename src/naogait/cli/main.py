"""The ``naogait`` command line: ``main(argv)`` is testable; the console script is
:func:`naogait.cli.entry.entry`.

:data:`VERBS` is the one list of verbs: name, module and one-line help. Only the verb that
runs is imported (its module's ``add_arguments(parser)`` and ``run(args)``), so that
``naogait --help`` and the verbs that do not simulate start without loading MuJoCo, SciPy
or numba (``benchmarks/bench_cli_startup.py``).

User errors (bad arguments, unknown joints, out-of-range values, unreadable or malformed
files, unwritable outputs) print one line ``naogait: error: ...`` on stderr and exit with code
2, never a traceback. Ctrl-C (and SIGTERM) print one line and exit with 130.
"""

from __future__ import annotations

import importlib
import signal
import sys
import threading
from collections.abc import Sequence
from typing import Final

from naogait.cli.common import Interrupted, Parser, Terminated, fail
from naogait.errors import NaogaitError
from naogait.version import __version__

#: The verbs, in the order ``naogait --help`` lists them: (name, module, help).
VERBS: Final = (
    ("demo", "demo_cmd", "run the main job (what `make demo` runs)"),
    ("compare", "compare_cmd", "simulate and compare gaits; write report/index.html"),
    ("report", "report_cmd", "one gait's card: figures, parameters, limits, pushes, energy"),
    ("model", "model_cmd", "write the MJCF/URDF robot model, print its summary"),
    ("fk", "fk_cmd", "forward kinematics of a posture (support foot, hands, head)"),
    ("gait", "gait_cmd", "sample a gait or plan (preset or TOML file): plot, CSV"),
    ("joints", "joints_cmd", "joint trajectories of a gait (coupled 11-DOF IK)"),
    ("identify", "identify_cmd", "fit the cycloidal gait parameters to joint recordings"),
    (
        "sysid",
        "sysid_cmd",
        "fit one robot's servo numbers to its stand and one-foot recordings (a profile)",
    ),
    ("zmp", "zmp_cmd", "model ZMP, joint torques and ZMP margin of a gait"),
    ("simulate", "simulate_cmd", "simulate a gait in MuJoCo (FSR, ZMP, falls, energy)"),
    (
        "walk",
        "walk_cmd",
        "plan a walk to a pose or from a velocity, simulate it, report the pose reached",
    ),
    ("robustness", "robustness_cmd", "perturbed trials and push limits of a gait"),
    ("pushes", "pushes_cmd", "push benchmark of a gait against its capturability bounds"),
    ("optimize", "optimize_cmd", "optimise gait parameters with the simulation in the loop"),
    ("sensitivity", "sensitivity_cmd", "rank the chapter-7 candidates by their effect"),
    ("stand", "stand_cmd", "simulate standing still; report torso drift and tilt"),
    ("export", "export_cmd", "export a gait or the engine for NAOqi (V5) or LoLA (V6), checked"),
    ("analyze", "analyze_cmd", "analyse a real-robot recording (FSR ZMP, indices)"),
    ("currents", "currents_cmd", "joint currents of a real-robot log (Figs. 7.12-7.15)"),
)
#: build_parser(ALL) builds every verb's arguments (for tests and documentation checks).
ALL: Final = "*"


def build_parser(verb: str | None = ALL) -> Parser:
    """The parser; only ``verb``'s arguments are built (all of them with :data:`ALL`, none
    with None: ``naogait --help`` lists the verbs from :data:`VERBS`)."""
    parser = Parser(
        prog="naogait",
        description="Design, analyse, simulate, optimise and deploy Nao V5 walking gaits.",
    )
    parser.add_argument("--version", action="version", version=f"naogait {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    for name, module, text in VERBS:
        p = sub.add_parser(name, help=text, description=text)
        if verb == ALL or verb == name:
            mod = importlib.import_module(f"naogait.cli.{module}")
            mod.add_arguments(p)
            p.set_defaults(run=mod.run)
    return parser


def _verb(argv: Sequence[str]) -> str | None:
    """The verb a command line names (its first word that is not an option)."""
    names = {name for name, _, _ in VERBS}
    return next((a for a in argv if a in names), None)


def _terminate(signum: int, frame: object) -> None:
    raise Terminated


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default: sys.argv[1:]); returns the exit code. SIGTERM is
    handled like Ctrl-C (the verb stops its workers and keeps what it finished)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _terminate) if main_thread else None
    try:
        args = build_parser(_verb(argv)).parse_args(argv)
        code: int = args.run(args)
        return code
    except Interrupted as exc:
        return fail(str(exc), exc.code)
    except Terminated:
        return fail("terminated", 143)
    except KeyboardInterrupt:
        return fail("interrupted", 130)
    except NaogaitError as exc:
        return fail(str(exc))
    except BrokenPipeError:
        raise
    except OSError as exc:
        where = f": {exc.filename}" if exc.filename else ""
        return fail(f"{exc.strerror or exc}{where}")
    except MemoryError:
        return fail("out of memory: the problem is too large for this machine")
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
        sys.stdout.flush()
