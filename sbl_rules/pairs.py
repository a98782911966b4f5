"""Rule abstraction and the two syntactic readings of a complementary pair it needs.

Rule abstraction (section VI.G) takes "the logical intersection of the
conditions and the logical difference of the predictions" of a pair. Both are
read off the clauses' shape, so they live with the language: the learner
(:mod:`sbl_engine.logic`), the prover's abstraction identity and the
hypothesis strategies all use these same two functions.
"""

from __future__ import annotations

from .ast import And, Clause, Not
from .model import Rule
from .walkers import conjuncts, disjuncts

__all__ = ["abstract", "intersection", "prediction_difference"]


def intersection(first: Rule, second: Rule) -> Clause:
    """The logical intersection of two rules' conditions: their shared conjuncts."""
    shared = set(conjuncts(second.conditions))
    return And(*(c for c in conjuncts(first.conditions) if c in shared))


def prediction_difference(first: Rule, second: Rule) -> Clause | None:
    """What ``second`` predicts beyond ``¬P1``: the ``P2`` of a split pair.

    ``first`` predicts ``P1 ∨ ¬P2`` and ``second`` ``¬P1 ∧ P2``; ``P2`` is the
    negated disjunct of ``first`` whose conjuncts ``second`` predicts. ``None``
    when there is none (the split created no new prediction). A probabilistic
    rule is read by its first branch, what the pair was split on
    (:attr:`~sbl_rules.model.Rule.base_predictions`).
    """
    predicted = set(conjuncts(second.base_predictions))
    kept = disjuncts(first.base_predictions)
    parts = [d.arg for d in kept if isinstance(d, Not) and set(conjuncts(d.arg)) <= predicted]
    return And(*parts) if parts else None


def abstract(first: Rule, second: Rule, rule_id: str) -> Rule | None:
    """Rule abstraction (section VI.G): the pair's shared conditions and ``P2``.

    From Rules 1 and 3 of the paper it infers Rule 5,
    ``(RedWall, %, 0) → FORWARD → (WhiteFloor, ~)``. Either rule of the pair may
    be given first. ``None`` when the pair holds no feature transition.
    """
    for a, b in ((first, second), (second, first)):
        difference = prediction_difference(a, b)
        if difference is not None:
            return Rule(
                rule_id,
                intersection(a, b),
                a.action,
                difference,
                abstract=True,
                sources=(a.id, b.id),
            )
    return None
