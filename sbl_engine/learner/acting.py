"""Action selection: exploration (random or biased), the plan, and an operator.

Line 9-11 of Algorithm 1 take the next action from the plan when there is a
goal and a plan, and a random one otherwise. Exploration comes in two kinds:

* ``"random"``: every action equally likely, every time (the paper's set F);
* ``"biased"`` (the default): a random action, then repeated so that it is
  performed two or three times in a row (the count drawn at random), "to
  increase the probability of learning a prediction rule and immediately
  testing it" (section VII.E-F).

An *operator* (the paper's set E, a human at the keyboard) sees each
recommended action with its context and confirms or overrides it: any callable
``(recommended_action, context) -> action``. :func:`console_operator` is one
that asks on a terminal.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sbl_rules import ModelError, Observation

from ..planning.planner import PlanStep

__all__ = [
    "EXPLORATION",
    "ActionContext",
    "Operator",
    "Pending",
    "biased_action",
    "console_operator",
    "consult",
    "explore",
    "random_action",
]

EXPLORATION = ("biased", "random")
"""The kinds of exploration."""

Pending = tuple["str | None", int]
"""The biased exploration's memory: the action being repeated and how many times more."""

BIASED_REPEATS = (2, 3)


@dataclass(frozen=True, slots=True)
class ActionContext:
    """What an operator is shown with a recommended action.

    Attributes:
        step: the number of actions performed so far.
        observation: what the robot perceives now.
        recommended: the action the plan or exploration proposes.
        source: ``"plan"`` or ``"explore"``.
        plan_step: the plan step recommended, when it came from a plan.
        actions: every action the operator may choose.
    """

    step: int
    observation: Observation
    recommended: str
    source: str
    plan_step: PlanStep | None
    actions: tuple[str, ...]


Operator = Callable[[str, ActionContext], str]
"""Confirms (returns ``recommended``) or overrides (returns another action) each action."""


def random_action(rng: np.random.Generator, actions: tuple[str, ...]) -> str:
    """An action drawn uniformly."""
    return actions[int(rng.integers(len(actions)))]


def biased_action(
    rng: np.random.Generator, actions: tuple[str, ...], pending: Pending, repeats: tuple[int, int] = BIASED_REPEATS
) -> tuple[str, Pending]:
    """The action being repeated, or a new random one to be done ``repeats`` (2 or 3) times."""
    action, remaining = pending
    if action is not None and remaining > 0 and action in actions:
        return action, (action, remaining - 1)
    action = random_action(rng, actions)
    times = int(rng.integers(repeats[0], repeats[1] + 1))
    return action, (action, times - 1)


def explore(mode: str, rng: np.random.Generator, actions: tuple[str, ...], pending: Pending) -> tuple[str, Pending]:
    """An exploratory action of kind ``mode`` (see :data:`EXPLORATION`).

    Raises:
        ModelError: ``mode`` is not a kind of exploration.
    """
    if mode == "biased":
        return biased_action(rng, actions, pending)
    if mode == "random":
        return random_action(rng, actions), (None, 0)
    raise ModelError(f"unknown exploration {mode!r}: expected one of {list(EXPLORATION)}")


def consult(operator: Operator, context: ActionContext) -> str:
    """The operator's choice for ``context``.

    Raises:
        ModelError: the operator chose an action the environment does not offer.
    """
    chosen = operator(context.recommended, context)
    if chosen not in context.actions:
        raise ModelError(f"the operator chose {chosen!r}, which is not one of {list(context.actions)}")
    return chosen


def console_operator(read: Callable[[str], str] = input, write: Callable[[str], None] = print) -> Operator:
    """An operator at a terminal: Enter confirms the recommended action, a label overrides it."""

    def operator(recommended: str, context: ActionContext) -> str:
        write(f"step {context.step}: {context.source} recommends {recommended} ({', '.join(context.actions)})")
        while True:
            answer = read("action> ").strip()
            if not answer:
                return recommended
            if answer in context.actions:
                return answer
            write(f"unknown action {answer!r}")

    return operator
