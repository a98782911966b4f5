"""``sbl convert IN OUT``: convert a world model between YAML, JSON and ``.sbl``.

::

    sbl convert model.sbl model.yaml

The formats are chosen by extension (``.yaml``/``.yml``, ``.json``, ``.sbl``);
the conversion keeps every field, and the output is canonical and written
atomically (an existing OUT is replaced whole or not at all). Exit status 0 on
success; 1 when IN cannot be read or holds problems (printed as
``FILE:LINE:COL: message`` on standard output, OUT untouched); 2 on a usage
error such as an unknown extension (on standard error).
"""

from __future__ import annotations

import argparse
import sys

from sbl_rules.io import UnknownFormatError, dumps, format_of

from .files import read_model, write_text

__all__ = ["register", "run"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``convert`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "convert",
        help="convert a world model between .yaml, .json and .sbl",
        description="Convert a world model between YAML, JSON and the notation (.sbl), by extension.",
    )
    parser.add_argument("input", metavar="IN", help="the model to read")
    parser.add_argument("output", metavar="OUT", help="the file to write (replaced atomically)")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Read IN, write OUT; the exit status."""
    try:
        format_of(args.input)
        target = format_of(args.output)
    except UnknownFormatError as error:
        print(f"sbl convert: {error}", file=sys.stderr)
        return 2
    model = read_model(args.input)
    if model is None:
        return 1
    return 0 if write_text(args.output, dumps(model, target)) else 1
