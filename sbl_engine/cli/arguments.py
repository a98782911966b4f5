"""Arguments shared by the sub-commands, so that each takes them, and refuses bad input, the same way."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sbl_engine.settings import Settings

__all__ = [
    "add_settings",
    "count",
    "creation_priority",
    "positive",
    "print_creation_priority",
    "read_settings",
]


def add_settings(parser: argparse.ArgumentParser | argparse._ArgumentGroup) -> None:
    """Add ``--settings FILE`` (``sbl learn``, ``sbl plan``, ``sbl experiments``); :func:`read_settings` reads it."""
    parser.add_argument(
        "--settings",
        metavar="FILE",
        help="the learner's and the planner's settings, any subset (YAML or JSON; sbl settings prints them all)",
    )


def read_settings(args: argparse.Namespace) -> Settings | None:
    """The settings file of ``--settings``, validated; ``None`` without it.

    Raises:
        sbl_rules.ModelFileError: the file cannot be read or is not valid settings (``FILE:LINE:COL``).
    """
    from sbl_engine.settings import load_settings

    return load_settings(args.settings) if args.settings is not None else None


def creation_priority(agent: Any) -> dict[str, str]:
    """Each action's creation order of operators as the agent ended with it (with ``beyond.priority_learning``)."""
    return {action: " ".join(op.symbol for op in agent.creation_priority(action)) for action in agent.actions}


def print_creation_priority(summary: dict[str, Any]) -> None:
    """Print the summary's ``creation_priority`` (when ``beyond.priority_learning`` put it there) as one line."""
    if "creation_priority" in summary:
        orders = summary["creation_priority"].items()
        print("creation priority learned: " + "; ".join(f"{action} {order}" for action, order in orders))


def count(text: str) -> int:
    """A whole number, 0 or more (``--seed``, ``--max-actions``, ``--goal-after``).

    Raises:
        argparse.ArgumentTypeError: anything else; argparse turns it into exit 2.
    """
    return _at_least(text, 0)


def positive(text: str) -> int:
    """A whole number, 1 or more (``sbl experiments --seeds``, ``--workers``, ...).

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
