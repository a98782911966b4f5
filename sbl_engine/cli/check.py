"""``sbl check FILE...``: validate world-model files, every problem located.

::

    sbl check models/box.yaml models/box.json rules.sbl

Reads each file by its extension (``.yaml``/``.yml``, ``.json``, ``.sbl``).
Prints one line per problem, ``FILE:LINE:COL: message``, and ``FILE: ok`` for
each valid file (nothing with ``-q``), all on standard output. Exit status 0
when every file is valid, 1 when any problem was found (a missing file, a
directory, an unknown extension or binary junk count as problems too), 2 on a
usage error. This output is a stable contract: scripts read it.

Each model that loads is then given to every function in :data:`CHECKERS`,
which later issues extend (proving that each complementary pair is
complementary, for one).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

from sbl_rules import LocatedError, Problem, SblError, WorldModel
from sbl_rules.io import UnknownFormatError, format_of, load_model, read_text, rule_positions

__all__ = ["CHECKERS", "Checker", "check_file", "prove_pairs", "register", "run"]

Checker = Callable[[WorldModel, str], list[Problem]]
"""A per-model verifier: ``(model, source) -> problems`` (empty when the model passes)."""


def prove_pairs(model: WorldModel, source: str) -> list[Problem]:
    """The prover's check: every complementary pair and abstract rule, located at its rule."""
    from sbl_engine.prover import model_problems

    positions: dict[str, tuple[int, int]] = {}
    if model.pairs() or any(rule.abstract for rule in model.rules):
        positions = rule_positions(read_text(source), format_of(source), source)
    return model_problems(model, source, positions.get)


CHECKERS: list[Checker] = [prove_pairs]
"""The verifiers run on every model that loads, in order; append to add one."""


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add ``check`` to the ``sbl`` parser."""
    parser = subparsers.add_parser(
        "check",
        help="validate world-model files (.yaml, .yml, .json, .sbl)",
        description="Validate world-model files: print FILE:LINE:COL: message for each problem and "
        "FILE: ok for each valid file; exit 0 when all are valid, 1 otherwise.",
    )
    parser.add_argument("files", nargs="+", metavar="FILE", help="a world-model file")
    parser.add_argument("-q", "--quiet", action="store_true", help="print problems only, no 'FILE: ok' lines")
    parser.set_defaults(handler=run)


def check_file(path: str) -> list[Problem]:
    """Every problem of the model file ``path``: reading it, then each checker's."""
    try:
        model = load_model(path)
    except LocatedError as error:
        return list(error.problems)
    except UnknownFormatError as error:
        return [Problem(path, 1, 1, str(error).removeprefix(f"{path}: "))]
    except SblError as error:
        return [Problem(path, 1, 1, str(error))]
    problems: list[Problem] = []
    for checker in CHECKERS:
        problems.extend(checker(model, path))
    return problems


def run(args: argparse.Namespace) -> int:
    """Check every file; the exit status."""
    status = 0
    for path in args.files:
        problems = check_file(path)
        for problem in problems:
            print(problem, flush=True)
        if problems:
            status = 1
        elif not args.quiet:
            print(f"{path}: ok", flush=True)
    return status
