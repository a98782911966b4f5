"""SBL logic (section VI.B): rule creation, splitting, refinement and abstraction.

These are the pure constructions of eqs. 4-10 on rules; deciding *when* to
apply them and finding the reason for a surprise is the learner's job
(:mod:`sbl_engine.learner`). The prover checks every construction here
against the paper's identities (:mod:`sbl_engine.prover.theorems`).

Splitting a rule ``C1 → A → P1`` on the reason ``C2`` (eqs. 5, 6)::

    C1 ∧ C2  → A → P1 ∨ ¬P2        (the original rule, kept under its id)
    C1 ∧ ¬C2 → A → ¬P1 ∧ P2        (its new complement)

where ``P2`` may be absent, leaving ``P1`` and ``¬P1``. ``¬P1`` is written in
negation normal form, with complemented operators, as the paper prints it
(Rule 3: ``(RedWall, <=) AND (WhiteFloor, ~)``); the conditions keep their
``NOT``, as in the paper (``NOT (WhiteFloor, %, 0)``).

Refining a pair ``C1 ∧ D → A → PF`` (failed) and ``C1 ∧ ¬D → A → PG`` on the
reason ``C3`` (eqs. 7-10)::

    C1 ∧ (D ∧ C3)  → A → PF        (the failed rule, specialised)
    C1 ∧ ¬(D ∧ C3) → A → PG        (its complement, generalised)

``D`` is ``C2`` when the first rule of a split failed and ``¬C2`` when its
complement failed; predictions never change. The paper's eqs. 9 and 10 print
the predictions of the two refined rules the other way round; that would move
``P1 ∨ ¬P2`` onto the rule that predicted ``¬P1 ∧ P2``, contradicting section
VI.F ("the predictions remain unaltered"), so the predictions stay with their
rules (``docs/algorithm.md``).
"""

from __future__ import annotations

from dataclasses import replace

from sbl_rules import And, Clause, ModelError, Not, Observation, Or, Rule
from sbl_rules.ops import Op
from sbl_rules.pairs import abstract, intersection, prediction_difference
from sbl_rules.walkers import conjuncts, negate, nnf

__all__ = [
    "SPECIFIC_OPERATORS",
    "abstract",
    "create_rule",
    "intersection",
    "needs_exploration",
    "pair_parts",
    "prediction_difference",
    "redivide",
    "refine",
    "split",
]

SPECIFIC_OPERATORS = frozenset({Op.LT, Op.GT, Op.X_LT, Op.X_GT, Op.Y_LT, Op.Y_GT})
"""Operators that predict a change in a definite direction (section VII.I)."""

Instance = tuple[Observation, Observation]


def needs_exploration(predictions: Clause) -> bool:
    """Section VII.I: a rule whose predictions hold only ``~ % = >= <=`` (and their
    ``x``/``y`` forms, and ``!=``) may be explored further.

    The predictions are read in negation normal form, so ``NOT (F, <=)`` counts
    as ``(F, >)``.
    """
    return not any(atom.op in SPECIFIC_OPERATORS for atom in nnf(predictions).atoms())


def create_rule(rule_id: str, conditions: Clause, action: str, predictions: Clause, instance: Instance) -> Rule:
    """Eq. 4: ``C1 → action → P1``, with the creating instance as its last success."""
    before, after = instance
    return Rule(
        rule_id,
        conditions,
        action,
        predictions,
        explore=needs_exploration(predictions),
        before_past=before,
        after_past=after,
    )


def split(
    rule: Rule,
    reason: Clause,
    new_predictions: Clause | None,
    complement_id: str,
    instance: Instance | None = None,
) -> tuple[Rule, Rule]:
    """Eqs. 5 and 6: split ``rule`` on ``reason`` (C2) with the optional ``P2``.

    The original rule keeps its id and its last successful instance; the new
    complement gets ``instance`` (the surprising one) as its last success.

    Raises:
        ModelError: ``rule`` already has a complement, or is abstract.
    """
    if rule.complement is not None or rule.abstract:
        raise ModelError(f"rule {rule.id}: only a rule that was never split can be split")
    p1 = rule.predictions
    if new_predictions is None:
        kept, opposite = p1, negate(p1)
    else:
        kept, opposite = Or(p1, Not(new_predictions)), And(negate(p1), new_predictions)
    first = replace(
        rule,
        conditions=And(rule.conditions, reason),
        predictions=kept,
        complement=complement_id,
        explore=needs_exploration(kept),
    )
    before, after = instance if instance is not None else (None, None)
    second = Rule(
        complement_id,
        And(rule.conditions, Not(reason)),
        rule.action,
        opposite,
        complement=rule.id,
        explore=needs_exploration(opposite),
        before_past=before,
        after_past=after,
    )
    return first, second


def pair_parts(rule: Rule, complement: Rule) -> tuple[Clause, Clause]:
    """``(C1, D)`` of a pair ``C1 ∧ D`` / ``C1 ∧ ¬D``, read from their conjuncts.

    ``C1`` is the conjuncts the two conditions share and ``D`` the rest of
    ``rule``'s; the rest of ``complement``'s must be exactly ``¬D``. When
    ``D`` repeats a conjunct of ``C1`` (a reason such as ``(BlueWall, %, 0) ∧
    (Range, <, 5)`` for ``C1 = (RedWall, %, 0) ∧ (BlueWall, %, 0)``), the shared
    conjuncts are more than ``C1``; then ``D`` is found from a negated
    conjunct, and both conditions are checked to be exactly ``C1 ∧ D`` and
    ``C1 ∧ ¬D``.

    Raises:
        ModelError: the two conditions are not of that shape.
    """
    mine, theirs = conjuncts(rule.conditions), conjuncts(complement.conditions)
    shared = set(mine) & set(theirs)
    d = And(*(c for c in mine if c not in shared))
    rest = And(*(c for c in theirs if c not in shared))
    if Not(d) == rest:
        return And(*(c for c in mine if c in shared)), d
    found = _negated_part(rule.conditions, complement.conditions)
    if found is None:
        raise ModelError(
            f"rules {rule.id} and {complement.id} are not a split pair: their conditions are not C1 ∧ D and C1 ∧ ¬D"
        )
    return found


def _negated_part(mine: Clause, theirs: Clause) -> tuple[Clause, Clause] | None:
    """``(C1, D)`` with ``mine = C1 ∧ D`` and ``theirs = C1 ∧ ¬D``, found from a ``NOT`` conjunct.

    ``¬D`` is a negated conjunct of ``theirs`` (``D`` is what it negates), or
    ``D`` is a negated conjunct of ``mine``; ``C1`` is the rest of that side, or
    all of it when the smart constructors merged a copy of ``D`` into ``C1``.
    """
    candidates = [(c.arg, theirs, c) for c in conjuncts(theirs) if isinstance(c, Not)]
    candidates += [(c, mine, c) for c in conjuncts(mine) if isinstance(c, Not)]
    for d, side, conjunct in candidates:
        for c1 in (And(*(c for c in conjuncts(side) if c != conjunct)), side):
            if And(c1, d) == mine and And(c1, Not(d)) == theirs:
                return c1, d
    return None


def refine(failed: Rule, complement: Rule, reason: Clause, instance: Instance | None = None) -> tuple[Rule, Rule]:
    """Eqs. 7-10: specialise ``failed`` by ``reason`` (C3), generalise its complement.

    The failed rule keeps its last successful instance; the complement gets
    ``instance`` (section VI.F: only the complement's instance is updated).
    """
    if failed.complement != complement.id or complement.complement != failed.id:
        raise ModelError(f"rules {failed.id} and {complement.id} are not complementary")
    c1, d = pair_parts(failed, complement)
    narrowed = And(d, reason)
    specialised = replace(failed, conditions=And(c1, narrowed))
    updates: dict[str, object] = {"conditions": And(c1, Not(narrowed))}
    if instance is not None:
        updates["before_past"], updates["after_past"] = instance
    return specialised, replace(complement, **updates)  # type: ignore[arg-type]


def redivide(failed: Rule, complement: Rule, division: Clause, instance: Instance | None = None) -> tuple[Rule, Rule]:
    """A refinement that chooses the pair's whole dividing clause anew: ``C1 ∧ D'`` and ``C1 ∧ ¬D'``.

    ``failed`` takes ``division`` in place of its ``D`` and ``complement`` its negation; the
    predictions never change, and, as in eqs. 7-10, only the complement records ``instance``.
    """
    if failed.complement != complement.id or complement.complement != failed.id:
        raise ModelError(f"rules {failed.id} and {complement.id} are not complementary")
    c1, _ = pair_parts(failed, complement)
    specialised = replace(failed, conditions=And(c1, division))
    updates: dict[str, object] = {"conditions": And(c1, Not(division))}
    if instance is not None:
        updates["before_past"], updates["after_past"] = instance
    return specialised, replace(complement, **updates)  # type: ignore[arg-type]
