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

* with the learner's experience (the default), no clause of a few atoms
  divides the remembered instances of its region by outcome
  (:class:`~.division.Inseparable`): the rule, or its pair joined again over
  ``C1``, then predicts both outcomes, counted over those instances
  (:func:`undivided`), and is never surprised again;
* with branching on, the paper's comparison of the last success with the
  current failure finds no condition that held then and fails now
  (:func:`~.surprise.candidate_reasons` is empty, or the rule has no last
  success).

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

from sbl_engine.logic import pair_parts
from sbl_rules import And, Branch, Clause, ModelError, Observation, Or, Rule
from sbl_rules.ops import Op
from sbl_rules.walkers import negate

from .division import Inseparable
from .surprise import EXACT, Significance, change, outcome
from .validation import predictions_hold

__all__ = [
    "Branching",
    "add_branch",
    "count_outcome",
    "held_branch",
    "make_probabilistic",
    "new_branch",
    "undivided",
]

Instance = tuple[Observation, Observation]


@dataclass(frozen=True, slots=True)
class Branching:
    """Probabilistic branching for the paper's reasons and its bounds (the settings ``beyond.branching`` and
    ``beyond.max_branches``).

    Attributes:
        max_branches: the most branches a rule carries; a surprise beyond them stays unexplained.

    Raises:
        ModelError: ``max_branches`` below 2.
    """

    max_branches: int = 4

    def __post_init__(self) -> None:
        if self.max_branches < 2:
            raise ModelError("branching: max_branches must be at least 2")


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


def undivided(rule: Rule, complement: Rule | None, found: Inseparable, instance: Instance) -> Rule:
    """The rule that stands for ``rule`` (and its pair) when no clause divides its region.

    An unsplit rule keeps its conditions and predicts its predictions or their
    negation. A pair is joined again over ``C1``: the rule split first keeps its id
    and predicts its own predictions or its complement's. The branches count the
    remembered instances of the region on which each held (at least 1), the
    pair's instance becomes the last success, and the trials and successes the
    two rules counted are the joined rule's.
    """
    failed = max(found.failed, 1)
    held = max(found.held, 1)
    if complement is None:
        first, second, conditions = rule.predictions, negate(rule.predictions), rule.conditions
        counts = (held, failed)
        base = rule
    else:
        conditions, _ = pair_parts(rule, complement)
        base, other = sorted((rule, complement), key=_age)
        first, second = base.predictions, other.predictions
        counts = (held, failed) if base is rule else (failed, held)
    branches = (Branch(first, counts[0]), Branch(second, counts[1]))
    partners = (rule,) if complement is None else (rule, complement)
    before, after = instance
    return replace(
        base,
        conditions=conditions,
        predictions=Or(first, second),
        complement=None,
        explore=False,
        branches=branches,
        before_past=before,
        after_past=after,
        trials=sum(r.trials for r in partners),
        successes=sum(r.successes for r in partners),
    )


def _age(rule: Rule) -> tuple[int, str]:
    """Rules in the order they were made: numeric ids by number, others after them by name."""
    return (int(rule.id), "") if rule.id.isdigit() else (1 << 62, rule.id)
