"""Argument types shared by the sub-commands, so that each refuses bad input the same way."""

from __future__ import annotations

import argparse

__all__ = ["EXPLORE_BY", "REASONS", "UNTIL", "add_explore_by", "add_reasons", "count", "positive", "share"]

UNTIL = ("plan", "seen")
"""``--until``'s choices (``sbl learn``, ``sbl plan``): the goal is reached only by a plan, or when first seen."""

EXPLORE_BY = ("effect", "action")
"""``--explore-by``'s choices, the default first: ``Agent(explore_by=...)`` (:mod:`sbl_engine.learner.effects`)."""


def add_explore_by(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add ``--explore-by`` (``sbl learn``, ``sbl plan``); ``resumed`` ends its help."""
    parser.add_argument(
        "--explore-by",
        choices=EXPLORE_BY,
        default=EXPLORE_BY[0],
        help="what exploration draws equally often while a goal stands: every group of actions with alike "
        "learned effects (default) or every action, as the paper's robot" + resumed,
    )


REASONS = ("evidence", "separating", "first")
"""``--reasons``' choices, the default first: ``Agent(reasons=...)`` (:mod:`sbl_engine.learner.evidence`)."""


def add_reasons(parser: argparse.ArgumentParser, resumed: str = "") -> None:
    """Add ``--reasons`` (``sbl learn``, ``sbl plan``); ``resumed`` ends its help."""
    parser.add_argument(
        "--reasons",
        choices=REASONS,
        default=REASONS[0],
        help="how splitting and refinement choose their reason: the one the remembered instances support best "
        "(default); the same, but a surprise it does not separate from the rule's successes is left "
        "unexplained (separating); or the first in priority order, as the paper's learner (first)" + resumed,
    )


def count(text: str) -> int:
    """A whole number, 0 or more (``--seed``, ``--max-actions``, ``--goal-after``).

    Raises:
        argparse.ArgumentTypeError: anything else; argparse turns it into exit 2.
    """
    return _at_least(text, 0)


def positive(text: str) -> int:
    """A whole number, 1 or more (``sbl learn --combinations``; ``sbl experiments --seeds``, ``--workers``, ...).

    Raises:
        argparse.ArgumentTypeError: anything else; argparse turns it into exit 2.
    """
    return _at_least(text, 1)


def share(text: str) -> float:
    """A number from 0 to 1 (``sbl learn --support``).

    Raises:
        argparse.ArgumentTypeError: anything else; argparse turns it into exit 2.
    """
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"expected a number from 0 to 1, not {text!r}")
    return value


def _at_least(text: str, lowest: int) -> int:
    try:
        value = int(text)
    except ValueError:
        value = lowest - 1
    if value < lowest:
        raise argparse.ArgumentTypeError(f"expected a whole number {lowest} or more, not {text!r}")
    return value
