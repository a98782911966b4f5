"""Argument types shared by the sub-commands, so that each refuses bad input the same way."""

from __future__ import annotations

import argparse

__all__ = ["UNTIL", "count", "positive"]

UNTIL = ("plan", "seen")
"""``--until``'s choices (``sbl learn``, ``sbl plan``): the goal is reached only by a plan, or when first seen."""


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


def _at_least(text: str, lowest: int) -> int:
    try:
        value = int(text)
    except ValueError:
        value = lowest - 1
    if value < lowest:
        raise argparse.ArgumentTypeError(f"expected a whole number {lowest} or more, not {text!r}")
    return value
