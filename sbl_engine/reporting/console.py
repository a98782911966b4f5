"""Learner events as lines a person reads live, in the spirit of the paper's trace (Fig. 4).

::

    Action 12: a3 (explore); Selected Prediction Rules = 3
    Prediction Rule = 3 was successful, update last successful instance
    Surprise: rule 1 predicted (RedWall, >) OR NOT (WhiteFloor, ~) on {RedWall: ...} → {RedWall: ...}
    Split on (WhiteFloor, %, 0): Rule 1 ~ 3: ... | Rule 3 ~ 1: ...
    Total Rules Learned = 22
    Total Actions = 46, Total Predictions = 62, Total Surprises = 4

:func:`format_event` formats one event; :class:`EventPrinter` is a subscriber
that prints every event and keeps the rules it has seen, so that a surprise
can name what the rule predicted before it was split or refined.
"""

from __future__ import annotations

import re
import sys
import textwrap
from collections.abc import Callable, Iterable, Mapping
from typing import TextIO

from sbl_rules import Rule
from sbl_rules.notation import format_clause, format_observation, format_rule

from ..learner.events import (
    ActionChosen,
    Event,
    GoalReached,
    GoalSeen,
    GoalSet,
    NoChange,
    PlanAbandoned,
    PlanFound,
    PlanNotFound,
    PredictionSucceeded,
    RuleAbstracted,
    RuleBranched,
    RuleCreated,
    RuleForgotten,
    RuleRefined,
    RuleSplit,
    Surprise,
    SurpriseUnexplained,
)
from ..learner.state import Counters
from ..planning.goals import GoalScene

__all__ = ["WIDTH", "EventPrinter", "ProgressPrinter", "described", "fitted", "format_counters", "format_event"]

WIDTH = 100
"""The widest console line: longer ones are wrapped, the rest indented under the first's text."""

_NAME = re.compile(r"\b[A-Za-z][A-Za-z0-9_]*\b")


def described(line: str, describe: Callable[[str], str] | None) -> str:
    """``line`` with every name ``describe`` knows followed by what it is: ``OBJ1`` as ``OBJ1 (red)``.

    ``describe`` gives a name's description, or the name itself when it has none.
    """
    if describe is None:
        return line

    def name(found: re.Match[str]) -> str:
        word = found.group(0)
        what = describe(word)
        return word if what == word else f"{word} ({what})"

    return _NAME.sub(name, line)


def fitted(line: str, width: int = WIDTH, indent: int = 7) -> str:
    """``line`` wrapped at spaces to ``width`` columns, the continuation lines indented by ``indent``."""
    if len(line) <= width:
        return line
    return textwrap.fill(
        line, width=width, subsequent_indent=" " * indent, break_long_words=False, break_on_hyphens=False
    )


def _action(event: ActionChosen) -> str:
    source = event.source if event.recommended == event.action else f"{event.source}, recommended {event.recommended}"
    selected = ", ".join(event.selected) if event.selected else "none"
    return f"Action {event.step + 1}: {event.action} ({source}); Selected Prediction Rules = {selected}"


def _surprise(event: Surprise, rules: Mapping[str, Rule]) -> str:
    seen = f"{format_observation(event.before)} → {format_observation(event.after)}"
    rule = rules.get(event.rule_id)
    if rule is None:
        return f"Surprise: rule {event.rule_id} failed on {seen}"
    return f"Surprise: rule {event.rule_id} predicted {format_clause(rule.predictions)} on {seen}"


def _goal(event: GoalSet) -> str:
    if event.goal is None:
        return "Goal cleared"
    if isinstance(event.goal, GoalScene):
        named = f"{event.goal.name}, " if event.goal.name else ""
        return f"Goal set: {named}the scene {format_observation(event.goal.scene)}"
    return f"Goal set: {format_clause(event.goal.clause)}"


def format_event(event: Event, rules: Mapping[str, Rule] | None = None) -> str:
    """One line describing ``event``.

    Args:
        event: any learner event.
        rules: the rules as they were before the event, by id; with them, a
            surprise names what the failed rule predicted.
    """
    if isinstance(event, ActionChosen):
        return _action(event)
    if isinstance(event, PredictionSucceeded):
        return f"Prediction Rule = {event.rule_id} was successful, update last successful instance"
    if isinstance(event, Surprise):
        return _surprise(event, rules or {})
    if isinstance(event, SurpriseUnexplained):
        return f"Surprise of rule {event.rule_id} unexplained: no reason found, the rule stays"
    if isinstance(event, RuleCreated):
        return f"New rule: {format_rule(event.rule)}"
    if isinstance(event, NoChange):
        return f"No change seen after {event.action}: no rule created"
    if isinstance(event, RuleSplit):
        return f"Split on {event.reason}: {format_rule(event.rule)} | {format_rule(event.complement)}"
    if isinstance(event, RuleRefined):
        return f"Refined on {event.reason}: {format_rule(event.rule)} | {format_rule(event.complement)}"
    if isinstance(event, RuleAbstracted):
        return f"Abstracted: {format_rule(event.rule)}"
    if isinstance(event, RuleBranched):
        became = "became probabilistic" if event.new else "gained a branch"
        return f"Rule {event.rule.id} {became}, no reason explains the surprise: {format_rule(event.rule)}"
    if isinstance(event, RuleForgotten):
        return _forgotten(event)
    if isinstance(event, PlanFound):
        return f"Plan found: {', '.join(event.plan.actions) or 'nothing to do'} ({len(event.plan)} actions)"
    if isinstance(event, PlanNotFound):
        return f"No plan found ({event.expanded} nodes expanded): exploring"
    if isinstance(event, PlanAbandoned):
        return f"Plan abandoned: {event.reason}"
    if isinstance(event, GoalSet):
        return _goal(event)
    if isinstance(event, GoalSeen):
        return "Goal seen without a plan: it stays the goal until a plan reaches it"
    if isinstance(event, GoalReached):
        named = f" {event.goal.name}" if isinstance(event.goal, GoalScene) and event.goal.name else ""
        return f"Goal{named} reached by the plan" if event.by_plan else f"Goal{named} reached"
    raise TypeError(f"not a learner event: {type(event).__name__}")


def _forgotten(event: RuleForgotten) -> str:
    rule = event.rule
    line = f"Forgot rule {rule.id} ({rule.successes} of {rule.trials} predictions held)"
    if event.repaired is not None:
        line += f"; its complement is now {format_rule(event.repaired)}"
    if event.abstract:
        line += f"; abstract rules {', '.join(event.abstract)} go with it"
    return line


def format_counters(counters: Counters) -> str:
    """The paper's closing lines: ``Total Rules Learned = 22`` and the totals of actions, predictions, surprises."""
    return (
        f"Total Rules Learned = {counters.rules}\n"
        f"Total Actions = {counters.actions}, Total Predictions = {counters.predictions}, "
        f"Total Surprises = {counters.surprises}"
    )


def remember_rules(rules: dict[str, Rule], event: Event) -> None:
    """Record in ``rules`` (by id) the rules ``event`` brings: created, abstracted, split or refined."""
    if isinstance(event, (RuleCreated, RuleAbstracted, RuleBranched)):
        rules[event.rule.id] = event.rule
    elif isinstance(event, (RuleSplit, RuleRefined)):
        rules[event.rule.id] = event.rule
        rules[event.complement.id] = event.complement
    elif isinstance(event, RuleForgotten):
        for rule_id in (event.rule.id, *event.abstract):
            rules.pop(rule_id, None)
        if event.repaired is not None:
            rules[event.repaired.id] = event.repaired


class EventPrinter:
    """A subscriber that prints each event as a line of :func:`format_event`.

    Args:
        stream: where the lines go (standard output by default); flushed per line.
        rules: the rules the learner starts with (``agent.rules``), to name
            what a failed rule predicted.
    """

    def __init__(self, stream: TextIO | None = None, rules: Iterable[Rule] = ()) -> None:
        self.stream = stream
        self.rules: dict[str, Rule] = {rule.id: rule for rule in rules}

    def __call__(self, event: Event) -> None:
        """Print ``event``, then remember the rules it brings."""
        stream = self.stream if self.stream is not None else sys.stdout
        stream.write(format_event(event, self.rules) + "\n")
        stream.flush()
        remember_rules(self.rules, event)


class ProgressPrinter:
    """A subscriber printing the events worth reading as they happen, and progress.

    Rules created, split, refined and abstracted, surprises, plans and the goal
    get one line each (:func:`format_event`, after the action's number);
    every ``every`` actions a line of the running totals. ``sbl demo``,
    ``sbl learn`` and ``sbl plan`` print their live trace with it.

    Lines are wrapped to :data:`WIDTH` columns; with ``describe`` (:meth:`name_features`), each feature
    is printed with what it is, its colour for the robot: ``OBJ1 (red)``.

    Args:
        stream: where the lines go, flushed per line.
        every: actions between progress lines.
        describe: a feature's description from its name (the name itself when it has none).
    """

    def __init__(self, stream: TextIO, every: int = 20, describe: Callable[[str], str] | None = None) -> None:
        self.stream = stream
        self.every = every
        self.describe = describe
        self.actions = self.predictions = self.surprises = 0
        self.rules: dict[str, Rule] = {}
        """The rules seen so far, by id, so that a surprise names what its rule predicted."""

    def __call__(self, event: Event) -> None:
        """Print ``event`` when it is worth a line; keep the totals."""
        if isinstance(event, ActionChosen):
            self._progress()
            self.actions += 1
            return
        if isinstance(event, (PredictionSucceeded, Surprise)):
            self.predictions += 1
            self.surprises += isinstance(event, Surprise)
        if not isinstance(event, (PredictionSucceeded, NoChange, SurpriseUnexplained)):
            self._write(f"{event.step + 1:5d}  {format_event(event, self.rules)}")
        remember_rules(self.rules, event)

    def _progress(self) -> None:
        if self.actions and self.actions % self.every == 0:
            self._write(
                f"----- {self.actions} actions, {self.predictions} predictions, "
                f"{self.surprises} surprises, {len(self.rules)} rules seen"
            )

    def name_features(self, describe: Callable[[str], str]) -> None:
        """Print each feature with ``describe(name)`` from now on (``run_learning(on_world=...)`` gives the
        robot's colour names)."""
        self.describe = describe

    def _write(self, line: str) -> None:
        self.stream.write(fitted(described(line, self.describe)) + "\n")
        self.stream.flush()
