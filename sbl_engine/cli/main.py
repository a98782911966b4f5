"""The ``sbl`` command: one sub-command a module, errors without tracebacks.

Each module in :data:`COMMANDS` defines ``register(subparsers)``, which adds
its parser and sets ``handler`` to a function taking the parsed arguments and
returning the exit status. Any :class:`~sbl_rules.SblError` that escapes a
handler is printed as one line per problem on standard error with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from sbl_rules import SblError, __version__

__all__ = ["COMMANDS", "build_parser", "main"]

COMMANDS: tuple[str, ...] = (
    "check",
    "convert",
    "demo",
    "experiments",
    "export",
    "fmt",
    "learn",
    "plan",
    "prove",
    "world",
)
"""Sub-command modules of :mod:`sbl_engine.cli`, in the order ``--help`` lists them."""


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every sub-command registered."""
    parser = argparse.ArgumentParser(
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
    args = parser.parse_args(argv)
    try:
        status = args.handler(args)
    except SblError as error:
        print(str(error), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sbl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 1
    return int(status or 0)
