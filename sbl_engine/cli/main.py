"""The ``sbl`` command: one sub-command a module, errors without tracebacks.

Each module in :data:`COMMANDS` defines ``register(subparsers)``, which adds
its parser and sets ``handler`` to a function taking the parsed arguments and
returning the exit status. Any :class:`~sbl_rules.SblError` that escapes a
handler is printed as one line per problem on standard error with status 2,
named after its sub-command (``sbl learn: no world named ...``) unless it is
located in a file (``FILE:LINE:COL: message``); an :class:`OSError` (an
output that cannot be written) is printed the same way with status 1. A
usage error is one line too, the message and then the usage:
``sbl learn: error: argument --seed: ... (usage: sbl learn [-h] ...)``.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from sbl_rules import LocatedError, SblError, __version__

__all__ = ["COMMANDS", "build_parser", "main"]

COMMANDS: tuple[str, ...] = (
    "demo",
    "learn",
    "plan",
    "settings",
    "experiments",
    "check",
    "prove",
    "convert",
    "fmt",
    "export",
    "world",
    "bench",
)
"""Sub-command modules of :mod:`sbl_engine.cli`, in the order ``--help`` lists them: the main job first."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line: the message, then the usage.

    argparse makes every sub-command's parser of its parent's class, so all of
    ``sbl`` reports this way; each parser records itself in the parsed
    arguments (``sbl_parser``), so that :func:`main` can name the sub-command
    an error comes from.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.set_defaults(sbl_parser=self)

    def error(self, message: str) -> NoReturn:
        """Print ``PROG: error: MESSAGE (usage: ...)`` on one line and exit with status 2."""
        usage = " ".join(self.format_usage().split())
        self.exit(2, f"{self.prog}: error: {message} ({usage})\n")


def _named(prog: str, message: str) -> str:
    return message if message.startswith(("sbl ", "sbl:")) else f"{prog}: {message}"


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every sub-command registered."""
    parser = _Parser(
        prog="sbl",
        description="Surprise-Based Learning: author, check, learn and plan with world models of prediction rules.",
    )
    parser.add_argument("--version", action="version", version=f"sbl {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMANDS:
        importlib.import_module(f"sbl_engine.cli.{name}").register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``sbl`` command line and return its exit status."""
    parser = build_parser()
    args, unknown = parser.parse_known_args(argv)
    command: argparse.ArgumentParser = args.sbl_parser
    if unknown:
        command.error(f"unrecognized arguments: {' '.join(unknown)}")
    try:
        status = args.handler(args)
    except LocatedError as error:
        print(str(error), file=sys.stderr)
        return 2
    except SblError as error:
        print(_named(command.prog, str(error)), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sbl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 1
    except OSError as error:
        where = f"{error.filename}: {error.strerror}" if error.filename and error.strerror else str(error)
        print(_named(command.prog, where), file=sys.stderr)
        return 1
    return int(status or 0)
