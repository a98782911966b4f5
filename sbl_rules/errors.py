"""The exception hierarchy of sbl: one root, located problems for file input.

Every error a user can cause derives from :class:`SblError`, so a command-line
front end catches one type and prints it without a traceback.
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = [
    "ClauseDepthError",
    "ClauseKindError",
    "LocatedError",
    "ModelError",
    "ModelFileError",
    "NotationError",
    "Problem",
    "SblError",
]


class SblError(Exception):
    """Root of every error raised by sbl on bad input or a violated invariant."""


class Problem(NamedTuple):
    """One located problem in an input: ``SOURCE:LINE:COL: message``.

    Lines and columns count from 1, as editors show them.
    """

    source: str
    line: int
    column: int
    message: str

    def __str__(self) -> str:
        return f"{self.source}:{self.line}:{self.column}: {self.message}"


class LocatedError(SblError, ValueError):
    """One or more located problems found in one input, reported all at once."""

    def __init__(self, problems: list[Problem] | tuple[Problem, ...]) -> None:
        if not problems:
            raise ValueError("a LocatedError needs at least one problem")
        self.problems: tuple[Problem, ...] = tuple(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class NotationError(LocatedError):
    """A syntax error in the paper's notation (a clause, a rule or a ``.sbl`` file)."""


class ModelFileError(LocatedError):
    """A model or world file that cannot be loaded: syntax, structure or content."""


class ModelError(SblError, ValueError):
    """A world model, rule or observation that breaks an invariant of the language."""


class ClauseKindError(SblError, TypeError):
    """A clause that mixes condition atoms with prediction atoms."""


class ClauseDepthError(SblError, ValueError):
    """A clause nested deeper than :data:`sbl_rules.ast.MAX_DEPTH`."""
