"""The ``naogait`` command line: ``main(argv)`` is testable; the console script is
:func:`naogait.cli.entry.entry`.

User errors (bad arguments, unknown joints, out-of-range values, unwritable outputs) print one
line ``naogait: error: ...`` on stderr and exit with code 2, never a traceback.
"""

from __future__ import annotations

from collections.abc import Sequence

from naogait import __version__
from naogait.cli import (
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
    simulate_cmd,
    stand_cmd,
    zmp_cmd,
)
from naogait.cli.common import Parser, fail
from naogait.errors import NaogaitError


def build_parser() -> Parser:
    parser = Parser(
        prog="naogait",
        description="Design, analyse, simulate, optimise and deploy Nao V5 walking gaits.",
    )
    parser.add_argument("--version", action="version", version=f"naogait {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    for module in (
        compare_cmd,
        currents_cmd,
        demo_cmd,
        export_cmd,
        model_cmd,
        fk_cmd,
        gait_cmd,
        joints_cmd,
        identify_cmd,
        optimize_cmd,
        simulate_cmd,
        zmp_cmd,
        stand_cmd,
    ):
        module.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default: sys.argv[1:]); returns the exit code."""
    try:
        args = build_parser().parse_args(argv)
        code: int = args.run(args)
        return code
    except NaogaitError as exc:
        return fail(str(exc))
    except OSError as exc:
        return fail(f"{exc.strerror or exc}: {exc.filename}" if exc.filename else str(exc))
