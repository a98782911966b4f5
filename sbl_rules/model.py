"""Prediction rules and world models (section IV, eq. 1).

A :class:`Rule` is ``conditions -> action -> predictions`` with its
bookkeeping: the id of its complementary rule after a split, whether it is an
abstract rule (used by the planner only) and the pair it was abstracted from,
whether it is flagged for further exploration (section VII.I), its last
successful instance ("before past" and "after past"), and, when its learner
counts them, its trials and successes (its success rate).

A rule may be *probabilistic* (section VIII, where the sensors cannot
disambiguate): it carries alternative predictions, :class:`Branch` es, each
with the number of outcomes it described, and its ``predictions`` are their
disjunction, so every identity of eqs. 4-10 applies to that disjunction.

A :class:`WorldModel` is the set of rules with the actions and operator
priority they were learned with and where they came from. Its invariants are
checked on construction by :func:`model_issues`, which loaders also call to
report every problem with its location.

>>> from sbl_rules.ast import Condition, Prediction
>>> rule = Rule("1", Condition("RedWall", "%"), "FORWARD", Prediction("RedWall", ">"))
>>> WorldModel(actions=("FORWARD",), rules=(rule,)).rule("1") is rule
True
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

from ._version import __version__
from .ast import Clause, Or, check_name
from .errors import ModelError
from .observation import Observation
from .ops import Op

if TYPE_CHECKING:
    from .learning import LearnerState

__all__ = [
    "DEFAULT_PRIORITY",
    "FORMAT_VERSION",
    "MIN_BRANCHES",
    "Branch",
    "ModelIssue",
    "Provenance",
    "Rule",
    "WorldModel",
    "check_rule_id",
    "learner_issues",
    "model_issues",
]

FORMAT_VERSION = 1
"""The world-model format version this release reads and writes."""

DEFAULT_PRIORITY: tuple[Op, ...] = (Op.PRESENT, Op.ABSENT, Op.X_GT, Op.X_LT, Op.GT, Op.LT, Op.EQ)
"""The operator priority of the paper's set A (Table 1)."""

MIN_BRANCHES = 2
"""The fewest branches a probabilistic rule carries: it has alternatives."""

_RULE_ID = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*\Z")


def check_rule_id(rule_id: object) -> str:
    """Return ``rule_id`` if it is a valid rule id such as ``3``, ``1.2`` or ``R7``.

    Raises:
        ModelError: it is not a string of letters, digits, ``_``, ``.`` or ``-``.
    """
    if not isinstance(rule_id, str) or not _RULE_ID.match(rule_id):
        raise ModelError(f"invalid rule id {rule_id!r}: expected e.g. 3, 1.2 or R7")
    return rule_id


@dataclass(frozen=True, slots=True)
class Branch:
    """One alternative outcome of a probabilistic rule: a prediction clause and how often it happened.

    Attributes:
        prediction: what happens after the action in this branch.
        count: the outcomes of the rule's trials that this branch described (at least 1).
    """

    prediction: Clause
    count: int = 1

    def __post_init__(self) -> None:
        if not isinstance(self.prediction, Clause) or self.prediction.kind == "condition":
            raise ModelError("a branch's prediction must be a prediction clause")
        if not isinstance(self.count, int) or isinstance(self.count, bool) or self.count < 1:
            raise ModelError(f"a branch's count must be a positive integer, not {self.count!r}")


@dataclass(frozen=True, slots=True)
class Rule:
    """One prediction rule: ``conditions -> action -> predictions``.

    Attributes:
        id: unique within a model, e.g. ``"3"`` or ``"1.2"``.
        conditions: a condition clause, tested on the observation before acting.
        action: the action label; its meaning is unknown to the learner.
        predictions: a prediction clause, tested on the (before, after) pair.
        complement: the id of the complementary rule of a split pair.
        abstract: an abstract rule, used by the planner and never for prediction.
        sources: for an abstract rule, the ids of the pair it was abstracted from.
        explore: flagged for further exploration (predictions only ``~ % = >= <=``).
        before_past: the observation before the last successful application.
        after_past: the observation after the last successful application.
        branches: for a probabilistic rule, its alternative outcomes with their counts
            (at least :data:`MIN_BRANCHES`); ``predictions`` is then exactly their
            disjunction and the first branch is what the rule predicted before it
            became probabilistic (:attr:`base_predictions`). Empty for every other rule.
        trials: how many times the rule was selected and validated while its learner counted
            (its predictions were put to the test); 0 when nobody counted.
        successes: how many of those trials its predictions held (at most ``trials``).
    """

    id: str
    conditions: Clause
    action: str
    predictions: Clause
    complement: str | None = None
    abstract: bool = False
    sources: tuple[str, ...] = ()
    explore: bool = False
    before_past: Observation | None = None
    after_past: Observation | None = None
    branches: tuple[Branch, ...] = ()
    trials: int = 0
    successes: int = 0

    def __post_init__(self) -> None:
        check_rule_id(self.id)
        check_name(self.action, "action")
        if not isinstance(self.conditions, Clause) or self.conditions.kind == "prediction":
            raise ModelError(f"rule {self.id}: conditions must be a condition clause")
        if not isinstance(self.predictions, Clause) or self.predictions.kind == "condition":
            raise ModelError(f"rule {self.id}: predictions must be a prediction clause")
        if self.complement is not None:
            check_rule_id(self.complement)
            if self.complement == self.id:
                raise ModelError(f"rule {self.id}: a rule cannot be its own complement")
        if not isinstance(self.sources, tuple):
            object.__setattr__(self, "sources", tuple(self.sources))
        for source in self.sources:
            check_rule_id(source)
        if self.sources and not self.abstract:
            raise ModelError(f"rule {self.id}: only an abstract rule has sources")
        if self.abstract and self.complement is not None:
            raise ModelError(f"rule {self.id}: an abstract rule has no complement")
        for name in ("before_past", "after_past"):
            value = getattr(self, name)
            if value is not None and not isinstance(value, Observation):
                raise ModelError(f"rule {self.id}: {name} must be an Observation")
        if (self.before_past is None) != (self.after_past is None):
            raise ModelError(f"rule {self.id}: before_past and after_past go together")
        for name in ("trials", "successes"):
            value = getattr(self, name)
            if not isinstance(value, int) or isinstance(value, bool) or value < 0:
                raise ModelError(f"rule {self.id}: {name} must be an integer of at least 0, not {value!r}")
        if self.successes > self.trials:
            raise ModelError(f"rule {self.id}: successes ({self.successes}) exceed trials ({self.trials})")
        if self.branches:
            self._check_branches()

    def _check_branches(self) -> None:
        if not isinstance(self.branches, tuple):
            object.__setattr__(self, "branches", tuple(self.branches))
        if not all(isinstance(branch, Branch) for branch in self.branches):
            raise ModelError(f"rule {self.id}: branches must be Branch es")
        if len(self.branches) < MIN_BRANCHES:
            raise ModelError(f"rule {self.id}: a probabilistic rule has at least {MIN_BRANCHES} branches")
        if self.abstract:
            raise ModelError(f"rule {self.id}: an abstract rule has no branches")
        clauses = [branch.prediction for branch in self.branches]
        if len(set(clauses)) != len(clauses):
            raise ModelError(f"rule {self.id}: two branches predict the same")
        if self.predictions != Or(*clauses):
            raise ModelError(f"rule {self.id}: the predictions must be the disjunction of the branches")

    def __str__(self) -> str:
        from .notation import format_rule

        return format_rule(self)

    @property
    def has_instance(self) -> bool:
        """True when the last successful instance is recorded."""
        return self.before_past is not None

    @property
    def base_predictions(self) -> Clause:
        """What the complementary-pair identities are about: the first branch, or the predictions.

        A rule of a split pair that became probabilistic keeps, as its first
        branch, the prediction its pair was split on, so the pair still
        predicts exact complements there (:mod:`sbl_engine.prover.theorems`).
        """
        return self.branches[0].prediction if self.branches else self.predictions

    @property
    def branch_trials(self) -> int:
        """The outcomes the branches counted (0 for a rule without branches)."""
        return sum(branch.count for branch in self.branches)

    def frequencies(self) -> tuple[float, ...]:
        """Each branch's observed frequency, ``count / branch_trials``, in branch order."""
        total = self.branch_trials
        return tuple(branch.count / total for branch in self.branches)

    @property
    def reliability(self) -> float:
        """The Laplace-smoothed success rate ``(successes + 1) / (trials + 2)``: 0.5 before any trial."""
        return (self.successes + 1) / (self.trials + 2)


@dataclass(frozen=True, slots=True)
class Provenance:
    """Where a model came from: the world, the seed and the sbl version."""

    world: str | None = None
    seed: int | None = None
    sbl_version: str | None = __version__


class ModelIssue(NamedTuple):
    """A violated model invariant: the rule's index (or None) and the field."""

    rule_index: int | None
    field: str
    message: str


@dataclass(frozen=True, slots=True)
class WorldModel:
    """A set of prediction rules with the context they were learned in.

    Attributes:
        actions: the action labels, in the order the robot was given them.
        priority: the surprise-analysis operator priority, highest first.
        rules: the rules, in the order they were learned or written.
        provenance: world, seed and sbl version that produced the model.
        format_version: the file format version; only :data:`FORMAT_VERSION`.
        learner: the saved state of the learner that made the model, to
            resume it exactly; ``None`` for an authored model.

    Raises:
        ModelError: listing every violated invariant (see :func:`model_issues`).
    """

    actions: tuple[str, ...] = ()
    priority: tuple[Op, ...] = DEFAULT_PRIORITY
    rules: tuple[Rule, ...] = ()
    provenance: Provenance = Provenance()
    format_version: int = FORMAT_VERSION
    learner: LearnerState | None = None

    def __post_init__(self) -> None:
        for name in ("actions", "priority", "rules"):
            value = getattr(self, name)
            if not isinstance(value, tuple):
                object.__setattr__(self, name, tuple(value))
        object.__setattr__(self, "priority", tuple(Op(p) for p in self.priority))
        issues = model_issues(self)
        if issues:
            raise ModelError("; ".join(issue.message for issue in issues))

    def rule(self, rule_id: str) -> Rule:
        """The rule with id ``rule_id``.

        Raises:
            KeyError: no rule has that id.
        """
        for rule in self.rules:
            if rule.id == rule_id:
                return rule
        raise KeyError(rule_id)

    def pairs(self) -> list[tuple[Rule, Rule]]:
        """Every complementary pair once, in rule order."""
        by_id = {r.id: r for r in self.rules}
        seen: set[str] = set()
        pairs = []
        for rule in self.rules:
            if rule.complement and rule.id not in seen:
                seen.update((rule.id, rule.complement))
                pairs.append((rule, by_id[rule.complement]))
        return pairs


def model_issues(model: WorldModel) -> list[ModelIssue]:
    """Every violated invariant of ``model``, in rule order.

    Checked: a supported format version; unique, valid action names;
    no operator twice in the priority; unique rule ids; each rule's action
    among the model's actions (when any are declared); complement ids that
    exist and point back (a pair is two-sided); abstract sources that exist;
    and, lightly, the learner state (:func:`learner_issues`).
    """
    issues: list[ModelIssue] = []
    if model.format_version != FORMAT_VERSION:
        issues.append(
            ModelIssue(
                None,
                "format_version",
                f"unsupported format version {model.format_version!r}: this sbl reads version {FORMAT_VERSION}",
            )
        )
    seen_actions: set[str] = set()
    for action in model.actions:
        try:
            check_name(action, "action")
        except ModelError as error:
            issues.append(ModelIssue(None, "actions", str(error)))
        if action in seen_actions:
            issues.append(ModelIssue(None, "actions", f"action {action} is listed twice"))
        seen_actions.add(action)
    if len(set(model.priority)) != len(model.priority):
        issues.append(ModelIssue(None, "priority", "an operator appears twice in the priority"))
    by_id: dict[str, Rule] = {}
    for index, rule in enumerate(model.rules):
        if not isinstance(rule, Rule):
            issues.append(ModelIssue(index, "id", f"rules[{index}] is not a Rule"))
            continue
        if rule.id in by_id:
            issues.append(ModelIssue(index, "id", f"duplicate rule id {rule.id}"))
        by_id.setdefault(rule.id, rule)
        if model.actions and rule.action not in seen_actions:
            issues.append(
                ModelIssue(index, "action", f"rule {rule.id}: action {rule.action} is not among the model's actions")
            )
    for index, rule in enumerate(model.rules):
        if not isinstance(rule, Rule):
            continue
        if rule.complement is not None:
            other = by_id.get(rule.complement)
            if other is None:
                issues.append(
                    ModelIssue(index, "complement", f"rule {rule.id}: complement {rule.complement} does not exist")
                )
            elif other.complement != rule.id:
                issues.append(
                    ModelIssue(
                        index,
                        "complement",
                        f"rule {rule.id}: complement {rule.complement} does not name {rule.id} back",
                    )
                )
            elif other.action != rule.action:
                issues.append(
                    ModelIssue(index, "complement", f"rule {rule.id}: complement {rule.complement} has another action")
                )
        for source in rule.sources:
            if source not in by_id:
                issues.append(ModelIssue(index, "sources", f"rule {rule.id}: source {source} does not exist"))
    issues.extend(learner_issues(model, set(by_id)))
    return issues


def learner_issues(model: WorldModel, rule_ids: set[str]) -> list[ModelIssue]:
    """The learner state's disagreements with the model it comes with.

    Checked, in file order: a positive next rule id; plan steps use the
    model's actions (when any are declared) and rules that exist; so does the
    repeated exploratory action; the rules of each failed transition exist.
    A ``field`` is the dotted path below the model, e.g.
    ``learner.plan.0.rules.1``.
    """
    from .learning import LearnerState

    state = getattr(model, "learner", None)
    if state is None:
        return []
    if not isinstance(state, LearnerState):
        return [ModelIssue(None, "learner", "learner is not a LearnerState")]
    issues = []
    if state.next_rule_id < 1:
        issues.append(ModelIssue(None, "learner.next_rule_id", "learner: next_rule_id must be at least 1"))
    actions = set(model.actions)
    for index, step in enumerate(state.plan):
        if actions and step.action not in actions:
            message = f"learner: plan step {index}: action {step.action} is not among the model's actions"
            issues.append(ModelIssue(None, f"learner.plan.{index}.action", message))
        for place, rule_id in enumerate(step.rules):
            if rule_id not in rule_ids:
                message = f"learner: plan step {index}: rule {rule_id} does not exist"
                issues.append(ModelIssue(None, f"learner.plan.{index}.rules.{place}", message))
    if actions and state.explore_action is not None and state.explore_action not in actions:
        message = f"learner: explore_action {state.explore_action} is not among the model's actions"
        issues.append(ModelIssue(None, "learner.explore_action", message))
    for index, (_before, ids) in enumerate(state.failed_transitions):
        for place, rule_id in enumerate(ids):
            if rule_id not in rule_ids:
                message = f"learner: failed transition {index}: rule {rule_id} does not exist"
                issues.append(ModelIssue(None, f"learner.failed_transitions.{index}.rules.{place}", message))
    return issues
