"""Rule splitting (section VI.E, eqs. 5 and 6): a surprised rule that was never split.

"Rule splitting works by comparing the last successful instance of the rule
against the currently unsuccessful instance." The paper's reason ``C2`` is the
most significant condition that held in "before past" and fails in "before
current" (:func:`~sbl_engine.learner.surprise.reason`), and ``P2`` predicts
each feature of ``C2`` that the rule does not, from "before current" to
"after current" (:func:`~sbl_engine.learner.surprise.outcome`).

With the learner's experience (the default), ``C2`` is the shortest clause
that divides every remembered instance of the rule's region by whether its
predictions held (:func:`~.division.dividing_clause`), and ``P2`` the outcome
of those features common to every remembered failure
(:func:`~.division.common_outcome`). When no clause divides them, the split
is :class:`~.division.Inseparable`. The rule keeps its id and last success;
its new complement records the surprising instance.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sbl_engine.logic import split
from sbl_rules import And, Clause, Condition, Observation, Rule
from sbl_rules.ops import Op

from .division import Inseparable, common_outcome, dividing_clause, outcomes, remembered
from .evidence import Experience
from .surprise import EXACT, Significance, outcome, reason

__all__ = ["SplitResult", "new_predictions", "split_on_surprise"]


@dataclass(frozen=True, slots=True)
class SplitResult:
    """A split: the rule specialised by ``C2`` (eq. 5) and its new complement (eq. 6)."""

    first: Rule
    second: Rule
    reason: Clause
    new_predictions: Clause | None


def new_predictions(
    reason_: Clause,
    rule: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> Clause | None:
    """The paper's ``P2``: a prediction for each feature of ``C2`` that ``rule`` does not predict, or ``None``."""
    fresh = sorted(reason_.features() - rule.predictions.features())
    if not fresh:
        return None
    return And(*(outcome(name, before, after, priority, significance) for name in fresh))


def split_on_surprise(
    rule: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    complement_id: str,
    significance: Significance = EXACT,
    experience: Experience | None = None,
) -> SplitResult | Inseparable | None:
    """Split ``rule`` after its predictions failed on (``before``, ``after``).

    With ``experience`` the reason divides every remembered instance of the rule's region
    (:mod:`.division`); without, it is the paper's first in priority order. ``None`` when
    there is nothing to compare with: no last success and no experience, or the two
    "before" observations do not differ.
    """
    if experience is not None:
        return _consistent_split(rule, before, after, priority, complement_id, significance, experience)
    if rule.before_past is None:
        return None
    c2: Condition | None = reason(rule.before_past, before, priority, significance)
    if c2 is None:
        return None
    p2 = new_predictions(c2, rule, before, after, priority, significance)
    first, second = split(rule, c2, p2, complement_id, (before, after))
    return SplitResult(first, second, c2, p2)


def _consistent_split(
    rule: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    complement_id: str,
    significance: Significance,
    experience: Experience,
) -> SplitResult | Inseparable | None:
    instances = remembered(rule.conditions, (rule,), experience, (before, after))
    labels = outcomes(rule, rule.conditions, instances, significance)
    division = dividing_clause([(b, held) for b, _, held in labels], priority)
    if division is None:
        return None
    if division.errors:
        return Inseparable.of(labels)
    c2 = division.clause
    failures = [(b, a) for b, a, held in labels if not held]
    p2 = common_outcome(c2, rule, failures, priority, significance)
    first, second = split(rule, c2, p2, complement_id, (before, after))
    return SplitResult(first, second, c2, p2)
