"""``sbl check FILE...``: validate world-model, world and settings files, every problem located.

::

    sbl check models/box.yaml models/box.json rules.sbl worlds/box.yaml mine-settings.yaml

The extension says how a file is written (``.yaml``/``.yml``, ``.json``,
``.sbl``); its content says what it is. A YAML or JSON file whose top-level
mapping has ``sbl: world-model`` is a world-model file; one with
``kind: world`` is a world file (a simulated box, ``docs/robot.md``); one with
``kind: settings`` a settings file (``sbl settings``; an unknown or misspelt key
is an error); a ``.sbl`` file is always a world model. Anything else is reported
as neither, naming the tags.

Prints one line per problem, ``FILE:LINE:COL: message``, and ``FILE: ok`` for
each valid file (nothing with ``-q``), all on standard output. Exit status 0
when every file is valid, 1 when any problem was found (a missing file, a
directory, an unknown extension or binary junk count as problems too), 2 on a
usage error. This output is a stable contract: scripts read it.

Each model that loads is then given to every function in :data:`CHECKERS`,
which may be extended (proving that each complementary pair is
complementary, for one). World files are read by
:func:`sbl_engine.robot.worldfile.world_from_located`, imported only when a
world file is met, so checking models never loads the simulator (pymunk, OpenCV).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import Literal

from sbl_rules import LocatedError, Problem, SblError, WorldModel
from sbl_rules.errors import ModelFileError
from sbl_rules.io import (
    Locator,
    UnknownFormatError,
    format_of,
    load_located,
    loads,
    model_from_located,
    read_text,
    rule_positions,
)

__all__ = ["CHECKERS", "Checker", "FileKind", "check_file", "file_kind", "prove_pairs", "register", "run"]

Checker = Callable[[WorldModel, str], list[Problem]]
"""A per-model verifier: ``(model, source) -> problems`` (empty when the model passes)."""

FileKind = Literal["model", "world", "settings"]
"""What a file holds: a world model of rules, a world for the simulated robot, or settings."""

_MODEL_TAG = "sbl: world-model"
_WORLD_TAG = "kind: world"
_SETTINGS_TAG = "kind: settings"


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
        help="validate world-model files (.yaml, .yml, .json, .sbl), world files and settings files",
        description="Validate world-model files, world files and settings files, told apart by their content "
        f"({_MODEL_TAG}, {_WORLD_TAG} or {_SETTINGS_TAG}): print FILE:LINE:COL: message for each problem and "
        "FILE: ok for each valid file; exit 0 when all are valid, 1 otherwise.",
    )
    parser.add_argument("files", nargs="+", metavar="FILE", help="a world-model, world or settings file")
    parser.add_argument("-q", "--quiet", action="store_true", help="print problems only, no 'FILE: ok' lines")
    parser.set_defaults(handler=run)


def file_kind(data: object, locator: Locator) -> FileKind:
    """Whether located ``data`` is a world-model, world or settings file, by its top-level tag.

    A mapping with an ``sbl`` key is a model (whatever its value: the model
    reader says what is wrong with it), one with ``kind: settings`` settings, one with
    another ``kind`` a world.

    Raises:
        ModelFileError: the data is neither, located at its top.
    """
    if isinstance(data, dict) and "sbl" in data:
        return "model"
    if isinstance(data, dict) and data.get("kind") == "settings":
        return "settings"
    if isinstance(data, dict) and "kind" in data:
        return "world"
    if isinstance(data, dict):
        message = f"neither a world-model file ({_MODEL_TAG}) nor a world file ({_WORLD_TAG}): it has neither key"
    else:
        found = "a list" if isinstance(data, tuple) else f"the value {data!r}"[:60]
        message = (
            f"a world-model file holds a mapping ({_MODEL_TAG}, version: 1, ...), "
            f"and so does a world file ({_WORLD_TAG}, ...), not {found}"
        )
    raise ModelFileError([*locator.problems, locator.problem((), message)])


def _load(path: str) -> WorldModel | None:
    """The model in the file ``path``, or ``None`` for a valid world or settings file.

    Raises:
        LocatedError: the file cannot be read, is neither kind, or is not valid.
        UnknownFormatError: the extension names no format.
    """
    text = read_text(path)
    syntax = format_of(path)
    if syntax == "sbl":
        return loads(text, syntax, source=path)
    data, locator = load_located(text, path, syntax=syntax)
    kind = file_kind(data, locator)
    if kind == "model":
        return model_from_located(data, locator)
    if kind == "settings":
        from sbl_engine.settings import settings_from_located

        settings_from_located(data, locator)
        return None
    from sbl_engine.robot.worldfile import world_from_located

    world_from_located(data, locator)
    return None


def check_file(path: str) -> list[Problem]:
    """Every problem of the file ``path``: reading it, then each checker's when it holds a model."""
    try:
        model = _load(path)
    except LocatedError as error:
        return list(error.problems)
    except UnknownFormatError as error:
        return [Problem(path, 1, 1, str(error).removeprefix(f"{path}: "))]
    except SblError as error:
        return [Problem(path, 1, 1, str(error))]
    if model is None:
        return []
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
