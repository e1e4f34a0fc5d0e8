"""The ``naogait`` command line: ``main(argv)`` is testable; the console script is
:func:`naogait.cli.entry.entry`.

User errors (bad arguments, unknown joints, out-of-range values, unreadable or malformed
files, unwritable outputs) print one line ``naogait: error: ...`` on stderr and exit with code
2, never a traceback. Ctrl-C prints one line and exits with 130.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

from naogait.cli import (
    analyze_cmd,
    compare_cmd,
    currents_cmd,
    demo_cmd,
    export_cmd,
    fk_cmd,
    gait_cmd,
    identify_cmd,
    joints_cmd,
    model_cmd,
    optimize_cmd,
    robustness_cmd,
    simulate_cmd,
    stand_cmd,
    walk_cmd,
    zmp_cmd,
)
from naogait.cli.common import Interrupted, Parser, fail
from naogait.errors import NaogaitError
from naogait.version import __version__

#: The verb modules, in the order ``naogait --help`` lists them.
VERBS = (
    demo_cmd,
    compare_cmd,
    model_cmd,
    fk_cmd,
    gait_cmd,
    joints_cmd,
    identify_cmd,
    zmp_cmd,
    simulate_cmd,
    walk_cmd,
    robustness_cmd,
    optimize_cmd,
    stand_cmd,
    export_cmd,
    analyze_cmd,
    currents_cmd,
)


def build_parser() -> Parser:
    parser = Parser(
        prog="naogait",
        description="Design, analyse, simulate, optimise and deploy Nao V5 walking gaits.",
    )
    parser.add_argument("--version", action="version", version=f"naogait {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    for module in VERBS:
        module.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default: sys.argv[1:]); returns the exit code."""
    try:
        args = build_parser().parse_args(argv)
        code: int = args.run(args)
        return code
    except Interrupted as exc:
        return fail(str(exc), 130)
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
        sys.stdout.flush()
