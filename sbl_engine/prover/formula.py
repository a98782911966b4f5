"""Properties over clauses: what the prover is asked to decide.

A clause cannot mix conditions and predictions, but a property about a rule
often does (``C → P``, or a condition clause equivalent to another while the
predictions are complementary). A :class:`Formula` combines clauses of either
kind with ``all``, ``any``, ``not`` and ``same`` (if and only if). It has one
meaning, on a (before, after) pair: a condition clause holds on ``before``
(the observation the rule is applied in), a prediction clause on the pair.

The same formula is handed to the z3 encoding and to :func:`evaluate`, which
is how every witness the solver finds is confirmed by the evaluator
(:mod:`sbl_engine.semantics`) before it is reported.

>>> from sbl_rules import Condition, Prediction
>>> rule = implication(Condition("RedWall", "%"), Prediction("RedWall", ">"))
>>> from sbl_rules import Observation
>>> evaluate(rule, Observation(), Observation())
True
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

from sbl_rules import Clause, Observation

from ..semantics import holds, holds_on_pair

__all__ = [
    "AllOf",
    "AnyOf",
    "Formula",
    "Holds",
    "Neg",
    "Same",
    "clauses_of",
    "disjointness",
    "equivalence",
    "evaluate",
    "implication",
    "involves_predictions",
    "lift",
    "partition",
]


@dataclass(frozen=True, slots=True)
class Holds:
    """The clause holds (a condition on ``before``, a prediction on the pair)."""

    clause: Clause


@dataclass(frozen=True, slots=True)
class Neg:
    """The formula does not hold."""

    arg: Formula


@dataclass(frozen=True, slots=True)
class AllOf:
    """Every formula holds (``TRUE`` when there are none)."""

    args: tuple[Formula, ...]


@dataclass(frozen=True, slots=True)
class AnyOf:
    """Some formula holds (``FALSE`` when there are none)."""

    args: tuple[Formula, ...]


@dataclass(frozen=True, slots=True)
class Same:
    """Both formulas hold or neither does."""

    left: Formula
    right: Formula


Formula = Holds | Neg | AllOf | AnyOf | Same
Operand = Clause | Holds | Neg | AllOf | AnyOf | Same


def lift(operand: Operand) -> Formula:
    """A formula from a clause (wrapped in :class:`Holds`) or a formula (as is)."""
    return Holds(operand) if isinstance(operand, Clause) else operand


def equivalence(left: Operand, right: Operand) -> Formula:
    """``left`` and ``right`` hold on exactly the same observations."""
    return Same(lift(left), lift(right))


def implication(premise: Operand, conclusion: Operand) -> Formula:
    """Wherever ``premise`` holds, ``conclusion`` holds."""
    return AnyOf((Neg(lift(premise)), lift(conclusion)))


def disjointness(*operands: Operand) -> Formula:
    """No two of ``operands`` hold together."""
    parts = [lift(o) for o in operands]
    return AllOf(tuple(Neg(AllOf((a, b))) for a, b in combinations(parts, 2)))


def partition(parent: Operand, parts: tuple[Operand, ...] | list[Operand]) -> Formula:
    """``parts`` are pairwise disjoint and their union is ``parent``."""
    lifted = tuple(lift(p) for p in parts)
    return AllOf((disjointness(*lifted), Same(AnyOf(lifted), lift(parent))))


def clauses_of(formula: Formula) -> list[Clause]:
    """Every clause the formula mentions, in order of appearance."""
    found: list[Clause] = []
    stack: list[Formula] = [formula]
    while stack:
        node = stack.pop()
        if isinstance(node, Holds):
            found.append(node.clause)
        elif isinstance(node, Neg):
            stack.append(node.arg)
        elif isinstance(node, Same):
            stack.extend((node.right, node.left))
        else:
            stack.extend(reversed(node.args))
    return found


def involves_predictions(formula: Formula) -> bool:
    """True when some clause is a prediction, so an example is a (before, after) pair."""
    return any(clause.kind == "prediction" for clause in clauses_of(formula))


def evaluate(formula: Formula, before: Observation, after: Observation | None = None) -> bool:
    """The truth of ``formula`` on the pair, by the evaluator of :mod:`sbl_engine.semantics`.

    Raises:
        TypeError: a prediction clause is evaluated without ``after``.
    """
    if isinstance(formula, Holds):
        if formula.clause.kind == "prediction":
            if after is None:
                raise TypeError("a prediction clause is evaluated on a (before, after) pair")
            return holds_on_pair(formula.clause, before, after)
        return holds(formula.clause, before)
    if isinstance(formula, Neg):
        return not evaluate(formula.arg, before, after)
    if isinstance(formula, Same):
        return evaluate(formula.left, before, after) == evaluate(formula.right, before, after)
    if isinstance(formula, AllOf):
        return all(evaluate(arg, before, after) for arg in formula.args)
    return any(evaluate(arg, before, after) for arg in formula.args)
