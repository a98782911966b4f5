"""What happens in a learning cycle, as typed events for subscribers.

Every event is a frozen dataclass carrying the step (the number of actions
performed before it: step 0 is the first action) and plain data: rule objects,
observations, ids. Subscribers receive them in the order they happen; a step's
events are also returned by :meth:`Agent.step <sbl_engine.learner.agent.Agent.step>`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from sbl_rules import Clause, Observation, Rule

from ..planning.goals import Goal
from ..planning.planner import Plan

__all__ = [
    "ActionChosen",
    "Event",
    "GoalReached",
    "GoalSet",
    "NoChange",
    "PlanAbandoned",
    "PlanFound",
    "PlanNotFound",
    "PredictionSucceeded",
    "RuleAbstracted",
    "RuleBranched",
    "RuleCreated",
    "RuleForgotten",
    "RuleRefined",
    "RuleSplit",
    "Source",
    "Surprise",
    "SurpriseUnexplained",
]

Source = Literal["plan", "explore", "operator"]


@dataclass(frozen=True, slots=True)
class ActionChosen:
    """An action was chosen: from the plan, by exploration, or by the operator.

    ``recommended`` is what the plan or exploration proposed; it differs from
    ``action`` only when the operator overrode it. ``selected`` are the ids of
    the prediction rules whose conditions matched (line 14 of Algorithm 1).
    """

    step: int
    action: str
    source: Source
    recommended: str
    selected: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class PredictionSucceeded:
    """A selected rule's predictions held; its last success is now this instance."""

    step: int
    rule_id: str


@dataclass(frozen=True, slots=True)
class Surprise:
    """A selected rule's predictions failed on (``before``, ``after``)."""

    step: int
    rule_id: str
    before: Observation
    after: Observation


@dataclass(frozen=True, slots=True)
class SurpriseUnexplained:
    """No reason for a surprise was found (no last success, or nothing differed): the rule stays."""

    step: int
    rule_id: str


@dataclass(frozen=True, slots=True)
class RuleCreated:
    """A new rule (eq. 4)."""

    step: int
    rule: Rule


@dataclass(frozen=True, slots=True)
class NoChange:
    """Rule creation was due but surprise analysis found no change (section VI.C)."""

    step: int
    action: str


@dataclass(frozen=True, slots=True)
class RuleSplit:
    """``rule`` was split on ``reason`` (C2) into itself and ``complement`` (eqs. 5, 6)."""

    step: int
    rule: Rule
    complement: Rule
    reason: Clause
    new_predictions: Clause | None


@dataclass(frozen=True, slots=True)
class RuleRefined:
    """``rule`` failed and was specialised on ``reason`` (C3); ``complement`` was generalised."""

    step: int
    rule: Rule
    complement: Rule
    reason: Clause


@dataclass(frozen=True, slots=True)
class RuleBranched:
    """A surprise no reason explains gave ``rule`` a new branch, ``branch`` (:mod:`.branching`).

    ``new`` is true when the rule just became probabilistic (its old predictions are its first branch);
    ``removed`` are the ids of the rules it stands for now, removed from the model (a complement joined
    into it, and the pair's abstract rule).
    """

    step: int
    rule: Rule
    branch: Clause
    new: bool
    removed: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class RuleAbstracted:
    """An abstract rule was inferred from a complementary pair (new, or replacing an older one)."""

    step: int
    rule: Rule


@dataclass(frozen=True, slots=True)
class RuleForgotten:
    """``rule``'s success rate fell below the forgetting threshold: it was removed.

    ``repaired`` is its complement made an unsplit rule (``None`` when it had
    none); ``abstract`` are the ids of the abstract rules removed with it.
    """

    step: int
    rule: Rule
    repaired: Rule | None
    abstract: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class PlanFound:
    """The planner found a plan to the goal."""

    step: int
    plan: Plan


@dataclass(frozen=True, slots=True)
class PlanNotFound:
    """The planner found no plan within its budget; exploration goes on."""

    step: int
    expanded: int


@dataclass(frozen=True, slots=True)
class PlanAbandoned:
    """The current plan was dropped; a new one is sought at the next step.

    ``reason`` is ``surprise`` (the outcome was not the expected one and a rule
    the step relied on was surprised), ``diverged`` (the outcome was not the
    expected one, though no rule the step relied on was surprised),
    ``conditions`` (the next step's rules no longer match), ``operator``
    (the operator chose another action), ``goal`` (the goal changed),
    ``moved`` (the robot was moved from outside), ``forgotten`` (a rule a later
    step relies on was forgotten) or ``finished`` (the plan ran
    out before the goal was seen).
    """

    step: int
    reason: str


@dataclass(frozen=True, slots=True)
class GoalSet:
    """A goal was given (``None`` clears it)."""

    step: int
    goal: Goal | None


@dataclass(frozen=True, slots=True)
class GoalSeen:
    """The goal came into view after an action that no plan chose; it stays the goal.

    Only an agent that reaches goals by plan alone (``acting.until: plan``, the default)
    publishes it; one with ``until: seen`` reaches the goal then (:class:`GoalReached`,
    ``by_plan`` false).
    """

    step: int
    goal: Goal


@dataclass(frozen=True, slots=True)
class GoalReached:
    """The goal is seen; ``by_plan`` when the last action came from a plan."""

    step: int
    goal: Goal
    by_plan: bool


Event = (
    ActionChosen
    | PredictionSucceeded
    | Surprise
    | SurpriseUnexplained
    | RuleCreated
    | NoChange
    | RuleSplit
    | RuleRefined
    | RuleAbstracted
    | RuleBranched
    | RuleForgotten
    | PlanFound
    | PlanNotFound
    | PlanAbandoned
    | GoalSet
    | GoalSeen
    | GoalReached
)
"""Any event of the learning loop."""
