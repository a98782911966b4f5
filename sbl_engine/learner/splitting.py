"""Rule splitting (section VI.E, eqs. 5 and 6): a surprised rule that was never split.

"Rule splitting works by comparing the last successful instance of the rule
against the currently unsuccessful instance." The reason ``C2`` is the most
significant condition that held in "before past" and fails in "before
current" (:func:`~sbl_engine.learner.surprise.reason`). When ``C2`` names
features that the rule's predictions do not, ``P2`` predicts each of them from
"before current" to "after current"
(:func:`~sbl_engine.learner.surprise.outcome`); otherwise there is no ``P2``.
The rule keeps its id and last success; its new complement records the
surprising instance.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sbl_engine.logic import split
from sbl_rules import And, Clause, Condition, Observation, Rule
from sbl_rules.ops import Op

from .evidence import Experience, supported_reason
from .surprise import EXACT, Significance, outcome

__all__ = ["SplitResult", "new_predictions", "split_on_surprise"]


@dataclass(frozen=True, slots=True)
class SplitResult:
    """A split: the rule specialised by ``C2`` (eq. 5) and its new complement (eq. 6)."""

    first: Rule
    second: Rule
    reason: Condition
    new_predictions: Clause | None


def new_predictions(
    reason_: Clause,
    rule: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> Clause | None:
    """``P2``: a prediction for each feature of ``C2`` that ``rule`` does not predict, or ``None``."""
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
) -> SplitResult | None:
    """Split ``rule`` after its predictions failed on (``before``, ``after``).

    With ``experience`` the reason is the one it supports best
    (:func:`~.evidence.supported_reason`), else the paper's first in priority order.
    ``None`` when the rule has no last success to compare with, or the two
    "before" observations do not differ: the surprise cannot be explained.
    """
    if rule.before_past is None:
        return None
    c2 = supported_reason(rule, rule.before_past, before, priority, significance, experience)
    if c2 is None:
        return None
    p2 = new_predictions(c2, rule, before, after, priority, significance)
    first, second = split(rule, c2, p2, complement_id, (before, after))
    return SplitResult(first, second, c2, p2)
