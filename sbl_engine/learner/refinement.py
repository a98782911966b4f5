"""Rule refinement (section VI.F, eqs. 7-10): a surprised rule of a complementary pair.

The paper's reason ``C3`` is found "through the same comparison process as
described in rule splitting": the most significant condition that held in the
failed rule's "before past" and fails in "before current". The failed rule is
specialised with it (``D ∧ C3``) and its complement generalised; predictions
never change. Only the complement records the surprising instance.

With the learner's experience (the default), the pair's whole dividing clause
is chosen anew: the shortest clause that divides every remembered instance of
the region ``C1`` by whether the failed rule's predictions held
(:func:`~.division.dividing_clause`), in place of ``D``
(:func:`~sbl_engine.logic.redivide`). The refined pair still partitions
``C1`` and keeps its predictions, as eqs. 7-10 require; it also keeps every
remembered success on its own side. When no clause divides them, the
refinement is :class:`~.division.Inseparable`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sbl_engine.logic import pair_parts, redivide, refine
from sbl_rules import And, Clause, ModelError, Observation, Rule
from sbl_rules.ops import Op
from sbl_rules.walkers import conjuncts

from .division import Inseparable, dividing_clause, outcomes, remembered
from .evidence import Experience
from .surprise import EXACT, Significance, reason

__all__ = ["RefineResult", "refine_on_surprise"]


@dataclass(frozen=True, slots=True)
class RefineResult:
    """A refinement: the failed rule specialised (eqs. 7, 9) and its complement generalised (eqs. 8, 10).

    ``reason`` is eq. 7's ``C3`` when the new dividing clause is the old one with conjuncts added,
    else the whole new clause.
    """

    failed: Rule
    complement: Rule
    reason: Clause


def refine_on_surprise(
    failed: Rule,
    complement: Rule,
    before: Observation,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
    experience: Experience | None = None,
) -> RefineResult | Inseparable | None:
    """Refine the pair after ``failed``'s predictions failed on (``before``, ``after``).

    With ``experience`` the pair's dividing clause is chosen anew from every remembered
    instance (:mod:`.division`); without, ``C3`` is the paper's first in priority order.

    ``None`` when the pair's conditions are not of the split shape ``C1 ∧ D`` /
    ``C1 ∧ ¬D`` (a pair written by hand), or, without experience, the failed rule
    has no last success or the observations do not differ.
    """
    try:
        c1, d = pair_parts(failed, complement)
    except ModelError:
        return None
    if experience is not None:
        instances = remembered(c1, (failed, complement), experience, (before, after))
        labels = outcomes(failed, c1, instances, significance)
        division = dividing_clause([(b, held) for b, _, held in labels], priority)
        if division is None:
            return None
        if division.errors:
            return Inseparable.of(labels)
        specialised, generalised = redivide(failed, complement, division.clause, (before, after))
        return RefineResult(specialised, generalised, _added(d, division.clause))
    if failed.before_past is None:
        return None
    c3 = reason(failed.before_past, before, priority, significance)
    if c3 is None:
        return None
    specialised, generalised = refine(failed, complement, c3, (before, after))
    return RefineResult(specialised, generalised, c3)


def _added(old: Clause, new: Clause) -> Clause:
    """What ``new`` adds to ``old``: the conjuncts it adds when it is ``old ∧ C3`` (eq. 7's ``C3``), else all of it."""
    kept, fresh = set(conjuncts(old)), conjuncts(new)
    if kept <= set(fresh) and len(fresh) > len(kept):
        return And(*(c for c in fresh if c not in kept))
    return new
