"""``sbl fmt FILE...``: rewrite world-model files in their canonical form.

::

    sbl fmt models/*.yaml
    sbl fmt --check models/*.yaml

Each file is read and written back canonically in its own format (see
``docs/file-format.md``), atomically, and only when that changes it; a YAML
file keeps its leading comment lines (such as a ``yaml-language-server``
schema line), other comments are dropped. Prints ``FILE: reformatted`` for
each file rewritten. With ``--check`` nothing is written: it prints
``FILE: would reformat`` for each file that is not canonical. Problems are
printed as ``FILE:LINE:COL: message`` on standard output. Exit status 0 when
all is well, 1 when a file has problems or (with ``--check``) would change.
"""

from __future__ import annotations

import argparse

from sbl_rules import LocatedError, Problem, SblError
from sbl_rules.io import UnknownFormatError, dumps, format_of, loads, read_text
from sbl_rules.io.atomic import atomic_write

__all__ = ["canonical_text", "leading_comments", "register", "run"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``fmt`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "fmt",
        help="rewrite world-model files canonically",
        description="Rewrite world-model files in their canonical form (atomically, only when that changes "
        "them); with --check, only report the files that would change.",
    )
    parser.add_argument("files", nargs="+", metavar="FILE", help="a world-model file (.yaml, .yml, .json, .sbl)")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 when a file would change")
    parser.set_defaults(handler=run)


def leading_comments(text: str) -> str:
    """The comment lines (and blank lines among them) at the top of a YAML text."""
    kept: list[str] = []
    for line in text.splitlines(keepends=True):
        if line.lstrip().startswith("#") or (kept and not line.strip()):
            kept.append(line if line.endswith("\n") else line + "\n")
        else:
            break
    while kept and not kept[-1].strip():
        kept.pop()
    return "".join(kept)


def canonical_text(text: str, path: str) -> str:
    """The canonical form of the model file ``path`` whose text is ``text``.

    Raises:
        LocatedError: the text holds no valid model.
        UnknownFormatError: the extension names no format.
    """
    format = format_of(path)
    canonical = dumps(loads(text, format, source=path), format)
    return leading_comments(text) + canonical if format == "yaml" else canonical


def _unchanged(path: str, canonical: str) -> bool:
    with open(path, "rb") as stream:
        return stream.read() == canonical.encode("utf-8")


def _format_one(path: str, check: bool) -> tuple[list[Problem], bool]:
    try:
        text = read_text(path)
        canonical = canonical_text(text, path)
    except LocatedError as error:
        return list(error.problems), False
    except UnknownFormatError as error:
        return [Problem(path, 1, 1, str(error).removeprefix(f"{path}: "))], False
    except SblError as error:
        return [Problem(path, 1, 1, str(error))], False
    if canonical == text and _unchanged(path, canonical):
        return [], False
    if not check:
        try:
            atomic_write(path, canonical)
        except OSError as error:
            return [Problem(path, 1, 1, f"cannot write the file: {error.strerror or error}")], False
    return [], True


def run(args: argparse.Namespace) -> int:
    """Format (or check) every file; the exit status."""
    status = 0
    for path in args.files:
        problems, changed = _format_one(path, args.check)
        for problem in problems:
            print(problem, flush=True)
        if problems or (changed and args.check):
            status = 1
        if changed:
            print(f"{path}: {'would reformat' if args.check else 'reformatted'}", flush=True)
    return status
