"""Probabilistic branching (section VIII): alternative predictions where the sensors cannot disambiguate.

Without its range sensor (the paper's set G) the robot often cannot see why
the same action from what looks like the same place had another outcome. The
paper's learner then splits or refines the surprised rule on whatever differs
(or finds nothing, an unexplained surprise), and is surprised again. With
branching on (:class:`Branching`), such a rule becomes *probabilistic*
instead: it keeps what it predicted as its first branch and adds the outcome
it just saw as a second, each with a count (:class:`~sbl_rules.model.Branch`);
its predictions are their disjunction, "after the action one of these happens,
with these frequencies".

A rule becomes probabilistic on a surprise that no reason explains:

* splitting or refinement finds no condition that held on the last success
  and fails now (:func:`~.surprise.candidate_reasons` is empty, or the rule
  has no last success); or
* with ``evidence`` on, the reason the learner's experience supports best
  (:func:`~.evidence.reason_support`) classifies the rule's remembered
  instances, with this surprise, no better than predicting their most
  common outcome for all of them, or it is a bare exclusion of the value seen
  now, ``(F, !=, v)``, which sets this one instance apart and no other: no
  condition the sensors give separates successes from failures
  (:func:`inseparable`).

Afterwards every outcome updates it: a validation counts the first branch that
held (:func:`count_outcome`), and a surprise (no branch held) adds a branch
for the outcome (:func:`add_branch`), at most ``max_branches``. The new
branch is what became of the features the rule predicts
(:func:`~.surprise.outcome`), or, when it predicts none, the most significant
change (:func:`~.surprise.change`). A probabilistic rule is never split or
refined again; its complement still is, and the pair's identities are stated
on the first branch (:attr:`~sbl_rules.model.Rule.base_predictions`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from sbl_rules import And, Branch, Clause, ModelError, Observation, Or, Rule
from sbl_rules.ops import Op

from .evidence import Experience, reason_support
from .surprise import EXACT, Significance, change, outcome
from .validation import predictions_hold

__all__ = [
    "Branching",
    "add_branch",
    "count_outcome",
    "held_branch",
    "inseparable",
    "make_probabilistic",
    "new_branch",
]


@dataclass(frozen=True, slots=True)
class Branching:
    """The switch of probabilistic branching and its bounds (``Agent(branching=Branching())``).

    Attributes:
        evidence: also branch when the experience's best reason separates the rule's
            instances no better than their most common outcome (:func:`inseparable`).
        min_evidence: the fewest remembered instances of the rule's region that such a
            judgement needs.
        max_branches: the most branches a rule carries; a surprise beyond them stays unexplained.

    Raises:
        ModelError: ``min_evidence`` below 1 or ``max_branches`` below 2.
    """

    evidence: bool = True
    min_evidence: int = 5
    max_branches: int = 4

    def __post_init__(self) -> None:
        if self.min_evidence < 1 or self.max_branches < 2:
            raise ModelError("branching: min_evidence must be at least 1 and max_branches at least 2")


def held_branch(rule: Rule, before: Observation, after: Observation, significance: Significance = EXACT) -> int | None:
    """The index of the first branch of ``rule`` that holds on the pair, or ``None``."""
    for index, branch in enumerate(rule.branches):
        if predictions_hold(branch.prediction, before, after, significance):
            return index
    return None


def count_outcome(rule: Rule, before: Observation, after: Observation, significance: Significance = EXACT) -> Rule:
    """``rule`` with the first branch that held on the pair counted once more (unchanged if none held)."""
    index = held_branch(rule, before, after, significance)
    if index is None:
        return rule
    branches = list(rule.branches)
    branches[index] = Branch(branches[index].prediction, branches[index].count + 1)
    return replace(rule, branches=tuple(branches))


def new_branch(
    rule: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> Clause | None:
    """The branch describing this outcome: what became of each feature ``rule`` predicts.

    When the rule predicts no feature, or that description does not hold as
    validation reads it, the most significant change; ``None`` when nothing
    changed either.
    """
    names = sorted(rule.base_predictions.features())
    if names:
        described = And(*(outcome(name, before, after, priority, significance) for name in names))
        if predictions_hold(described, before, after, significance):
            return described
    return change(before, after, priority, significance)


def make_probabilistic(
    rule: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> Rule | None:
    """``rule`` with two branches, what it predicted (count 1, its last success) and this outcome (count 1).

    The pair becomes its last success. ``None`` when the outcome gives no
    branch (nothing changed that the operators see) or it repeats the rule's prediction.
    """
    found = new_branch(rule, before, after, priority, significance)
    if found is None or found == rule.predictions:
        return None
    branches = (Branch(rule.predictions, 1), Branch(found, 1))
    return _with_branches(rule, branches, before, after)


def add_branch(
    rule: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
    max_branches: int = 4,
) -> Rule | None:
    """A probabilistic ``rule`` that no branch held for, with this outcome as a new branch (count 1).

    ``None`` when it has ``max_branches`` already or the outcome gives no new branch.
    """
    if len(rule.branches) >= max_branches:
        return None
    found = new_branch(rule, before, after, priority, significance)
    if found is None or any(branch.prediction == found for branch in rule.branches):
        return None
    return _with_branches(rule, (*rule.branches, Branch(found, 1)), before, after)


def _with_branches(rule: Rule, branches: tuple[Branch, ...], before: Observation, after: Observation) -> Rule:
    predictions = Or(*(branch.prediction for branch in branches))
    return replace(rule, predictions=predictions, branches=branches, before_past=before, after_past=after)


def inseparable(
    rule: Rule,
    current: Observation,
    priority: Sequence[Op],
    significance: Significance,
    experience: Experience | None,
    min_evidence: int,
) -> bool:
    """Whether no reason the sensors give separates ``rule``'s successes from its failures.

    The rule was just surprised on ``current``. Over its remembered instances
    (at least ``min_evidence``) and this surprise, the best candidate reason
    (:func:`~.evidence.reason_support`) classifies no more right than saying
    "the most common outcome" of every one of them, or it is ``(F, !=, v)``
    (any family): it excludes the value seen now, so it tells this instance
    apart and predicts nothing about the next. ``False`` without a last
    success or experience (splitting and refinement then decide).
    """
    if experience is None or rule.before_past is None:
        return False
    support = reason_support(rule, rule.before_past, current, priority, significance, experience)
    if support.reason is None or support.region < min_evidence:
        return False
    if support.reason.op.relation == "!=":
        return True
    failed = support.region - support.held + 1
    return support.score + 1 <= max(support.held, failed)
