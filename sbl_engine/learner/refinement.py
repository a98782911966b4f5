"""Rule refinement (section VI.F, eqs. 7-10): a surprised rule of a complementary pair.

The reason ``C3`` is found "through the same comparison process as described
in rule splitting": the most significant condition that held in the failed
rule's "before past" and fails in "before current". The failed rule is
specialised with it and its complement generalised; predictions never change.
Only the complement records the surprising instance.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sbl_engine.logic import refine
from sbl_rules import Condition, ModelError, Observation, Rule
from sbl_rules.ops import Op

from .evidence import Experience, supported_reason
from .surprise import EXACT, Significance

__all__ = ["RefineResult", "refine_on_surprise"]


@dataclass(frozen=True, slots=True)
class RefineResult:
    """A refinement: the failed rule specialised (eqs. 7, 9) and its complement generalised (eqs. 8, 10)."""

    failed: Rule
    complement: Rule
    reason: Condition


def refine_on_surprise(
    failed: Rule,
    complement: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
    experience: Experience | None = None,
) -> RefineResult | None:
    """Refine the pair after ``failed``'s predictions failed on (``before``, ``after``).

    With ``experience`` the reason ``C3`` is the one it supports best
    (:func:`~.evidence.supported_reason`), else the paper's first in priority order.

    ``None`` when the failed rule has no last success, the observations do not
    differ, or the pair's conditions are not of the split shape ``C1 ∧ D`` /
    ``C1 ∧ ¬D`` (a pair written by hand): the surprise cannot be explained.
    """
    if failed.before_past is None:
        return None
    c3 = supported_reason(failed, failed.before_past, before, priority, significance, experience)
    if c3 is None:
        return None
    try:
        specialised, generalised = refine(failed, complement, c3, (before, after))
    except ModelError:
        return None
    return RefineResult(specialised, generalised, c3)
