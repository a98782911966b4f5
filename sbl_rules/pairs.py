"""The two syntactic readings of a complementary pair that abstraction needs.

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

__all__ = ["intersection", "prediction_difference"]


def intersection(first: Rule, second: Rule) -> Clause:
    """The logical intersection of two rules' conditions: their shared conjuncts."""
    shared = set(conjuncts(second.conditions))
    return And(*(c for c in conjuncts(first.conditions) if c in shared))


def prediction_difference(first: Rule, second: Rule) -> Clause | None:
    """What ``second`` predicts beyond ``¬P1``: the ``P2`` of a split pair.

    ``first`` predicts ``P1 ∨ ¬P2`` and ``second`` ``¬P1 ∧ P2``; ``P2`` is the
    negated disjunct of ``first`` whose conjuncts ``second`` predicts. ``None``
    when there is none (the split created no new prediction).
    """
    predicted = set(conjuncts(second.predictions))
    parts = [d.arg for d in disjuncts(first.predictions) if isinstance(d, Not) and set(conjuncts(d.arg)) <= predicted]
    return And(*parts) if parts else None
