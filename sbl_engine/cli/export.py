"""``sbl export MODEL --to FORMAT [--out FILE]``: a world model as YAML, JSON, ``.sbl`` or DOT.

::

    sbl export model.yaml --to dot --out model.dot
    sbl export model.sbl --to json | jq .rules

MODEL is read by its extension (``.yaml``/``.yml``, ``.json``, ``.sbl``). The
text goes to standard output, or with ``--out`` to FILE, written atomically
(an existing FILE is replaced whole or not at all); FILE's extension does not
matter, ``--to`` says the format. ``dot`` is a Graphviz graph of the rules
(:func:`sbl_rules.io.dumps_dot`); ``schemas`` lists the rules that are the same
up to a renaming of one feature (section VIII's feature abstraction,
:mod:`sbl_rules.roles`) and how many rules they save. Exit status 0 on success; 1 when MODEL cannot
be read or holds problems (printed as ``FILE:LINE:COL: message`` on standard
output) or FILE cannot be written; 2 on a usage error, such as an unknown
format or a MODEL with an unknown extension (on standard error).
"""

from __future__ import annotations

import argparse
import sys

from sbl_rules import WorldModel
from sbl_rules.io import UnknownFormatError, dumps, dumps_dot, format_of
from sbl_rules.roles import schemas_text

from .files import read_model, write_text

__all__ = ["TARGETS", "export_text", "register", "run"]

TARGETS: tuple[str, ...] = ("yaml", "json", "sbl", "dot", "schemas")
"""The formats ``--to`` accepts (``schemas``: the model's feature schemas, :func:`sbl_rules.roles.schemas_text`)."""


def export_text(model: WorldModel, target: str) -> str:
    """The text of ``model`` in ``target``, one of :data:`TARGETS`."""
    if target == "dot":
        return dumps_dot(model)
    if target == "schemas":
        return schemas_text(model.rules)
    return dumps(model, target)  # type: ignore[arg-type]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``export`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "export",
        help="write a world model as yaml, json, sbl, a Graphviz dot graph or its feature schemas",
        description="Write a world model as YAML, JSON, the notation (.sbl) or a Graphviz DOT graph, "
        "to standard output or atomically to a file.",
    )
    parser.add_argument("model", metavar="MODEL", help="the model to read (.yaml, .yml, .json or .sbl)")
    parser.add_argument("--to", required=True, choices=TARGETS, help="the output format")
    parser.add_argument("--out", metavar="FILE", help="write to FILE (replaced atomically) instead of standard output")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Read MODEL, print or write it in the ``--to`` format; the exit status."""
    try:
        format_of(args.model)
    except UnknownFormatError as error:
        print(f"sbl export: {error}", file=sys.stderr)
        return 2
    model = read_model(args.model)
    if model is None:
        return 1
    text = export_text(model, args.to)
    if args.out is None:
        sys.stdout.write(text)
        sys.stdout.flush()
        return 0
    return 0 if write_text(args.out, text) else 1
