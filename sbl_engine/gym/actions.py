"""Action labels of a Gymnasium environment with a discrete action space.

The learner acts by label, and a label tells it nothing (section V), so any
valid, distinct names will do; those the environment gives are kept for the
people who read the rules. :func:`env_labels` takes them, upper-cased, from an
``actions`` enumeration of the unwrapped environment (MiniGrid's ``Actions``:
``LEFT``, ``RIGHT``, ``FORWARD``, ``PICKUP``, ``DROP``, ``TOGGLE``, ``DONE``)
or from ``get_action_meanings()`` (the Arcade Learning Environment's), and
names the actions ``A0``, ``A1``, ... when there are no such names or they are
not usable as action names (not identifiers, a keyword of the notation, or
one name twice). :func:`chosen_actions` restricts the labels to those asked for.
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from typing import Any

import gymnasium
from gymnasium import spaces

from sbl_rules import ModelError
from sbl_rules.ast import check_name

from .errors import GymError

__all__ = ["checked_labels", "chosen_actions", "discrete_space", "env_labels"]


def discrete_space(env: gymnasium.Env[Any, Any]) -> spaces.Discrete:
    """The environment's action space, which must be discrete.

    Raises:
        GymError: the action space is not :class:`gymnasium.spaces.Discrete`.
    """
    space = env.action_space
    if not isinstance(space, spaces.Discrete):
        raise GymError(f"the environment's action space must be discrete, not {space}")
    return space


def env_labels(env: gymnasium.Env[Any, Any]) -> tuple[str, ...]:
    """The label of every action of ``env``, in the order of their indices."""
    space = discrete_space(env)
    count, start = int(space.n), int(space.start)
    names = _given_names(env.unwrapped, count, start)
    if names is not None and _usable(names):
        return names
    return tuple(f"A{i}" for i in range(count))


def checked_labels(labels: Sequence[str], count: int) -> tuple[str, ...]:
    """``labels``, given for an environment of ``count`` actions, checked: one each, valid names, none twice.

    Raises:
        GymError: the labels are not usable.
    """
    given = tuple(labels)
    if len(given) != count:
        raise GymError(f"the environment has {count} actions, but {len(given)} labels are given")
    try:
        for label in given:
            check_name(label, "action")
    except ModelError as error:
        raise GymError(str(error)) from None
    if len(set(given)) != len(given):
        raise GymError(f"a label is given twice among {list(given)}")
    return given


def chosen_actions(labels: Sequence[str], wanted: Sequence[str] | None) -> tuple[int, ...]:
    """The positions in ``labels`` of the actions ``wanted``, in the order of ``labels``; all of them when ``None``.

    Raises:
        GymError: nothing is wanted, an action is unknown, or one is asked for twice.
    """
    if wanted is None:
        return tuple(range(len(labels)))
    if not wanted:
        raise GymError("at least one action must be offered")
    unknown = [name for name in wanted if name not in labels]
    if unknown:
        raise GymError(f"unknown action {unknown[0]!r}: the environment's actions are {', '.join(labels)}")
    if len(set(wanted)) != len(wanted):
        raise GymError(f"an action is asked for twice among {list(wanted)}")
    return tuple(i for i, label in enumerate(labels) if label in wanted)


def _given_names(unwrapped: object, count: int, start: int) -> tuple[str, ...] | None:
    actions = getattr(unwrapped, "actions", None)
    if isinstance(actions, enum.EnumMeta):
        by_value = {member.value: member.name for member in actions}  # type: ignore[var-annotated]
        if all(start + i in by_value for i in range(count)):
            return tuple(str(by_value[start + i]).upper() for i in range(count))
    meanings = getattr(unwrapped, "get_action_meanings", None)
    if callable(meanings):
        given = list(meanings())
        if len(given) == count and all(isinstance(name, str) for name in given):
            return tuple(name.upper() for name in given)
    return None


def _usable(names: tuple[str, ...]) -> bool:
    try:
        for name in names:
            check_name(name, "action")
    except ModelError:
        return False
    return len(set(names)) == len(names)
