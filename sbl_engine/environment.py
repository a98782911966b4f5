"""The environment protocol: all the learner may know of the world it acts in.

An environment offers a tuple of action labels, an observation of what its
sensors perceive now, and a way to perform an action. The labels tell nothing
(section V: "they are merely labels which are meaningless to SBL"), and there
is no reset: the robot's position cannot be reset (section II), so learning is
one continuous life. :class:`~sbl_engine.symbolic_world.SymbolicWorld` and the
simulated robot (:mod:`sbl_engine.robot`) both satisfy this protocol.

>>> from sbl_engine.symbolic_world import SymbolicWorld
>>> isinstance(SymbolicWorld(), Environment)
True
"""

from __future__ import annotations

import time
from typing import Protocol, runtime_checkable

from sbl_rules import ModelError, Observation
from sbl_rules.ast import check_name

__all__ = ["Environment", "TimedEnvironment", "check_actions"]


@runtime_checkable
class Environment(Protocol):
    """A world the learner acts in, seen only through observations and action labels."""

    @property
    def actions(self) -> tuple[str, ...]:
        """The action labels, in a fixed order."""
        ...

    def observe(self) -> Observation:
        """What the sensors perceive now."""
        ...

    def perform(self, action: str) -> None:
        """Carry out the action named ``action`` (one of :attr:`actions`)."""
        ...


def check_actions(environment: Environment) -> tuple[str, ...]:
    """The environment's action labels, checked: at least one, valid names, none twice.

    Raises:
        ModelError: the labels are not usable as action names.
    """
    actions = tuple(environment.actions)
    if not actions:
        raise ModelError("the environment offers no action")
    for action in actions:
        check_name(action, "action")
    if len(set(actions)) != len(actions):
        raise ModelError("the environment lists an action twice")
    return actions


class TimedEnvironment:
    """An environment that counts the seconds spent in its world's ``observe`` and ``perform``.

    The learner and the planner cost the rest of a run (``summary()["environment_seconds"]``
    beside ``seconds``).
    """

    def __init__(self, world: Environment) -> None:
        self.world = world
        self.seconds = 0.0
        """Wall-clock seconds spent in the world so far."""

    @property
    def actions(self) -> tuple[str, ...]:
        """The world's action labels."""
        return self.world.actions

    def observe(self) -> Observation:
        """The world's observation, timed."""
        began = time.perf_counter()
        try:
            return self.world.observe()
        finally:
            self.seconds += time.perf_counter() - began

    def perform(self, action: str) -> None:
        """The world's action, timed."""
        began = time.perf_counter()
        try:
            self.world.perform(action)
        finally:
            self.seconds += time.perf_counter() - began
