"""Probabilistic rules of one experiment become one rule of their joint outcomes.

Creation makes a rule for each change that is new to the model (section
VI.C), so one action from one kind of view gets a rule for each change of a
feature it has met: ``(OBJ1, %) → LEFTLARGE`` that ``OBJ1`` vanishes, another
that it moves right, a third that it moves left. Where no short clause
divides their regions, each becomes probabilistic (:func:`~.branching.undivided`),
and the model holds several rules with the same conditions and action, each
stating one marginal of what that action does there.

They are one experiment: the same conditions select all of them on the same
instances. So when a rule becomes probabilistic and the model holds another
probabilistic rule with its conditions and action, the two become one
(:func:`joint`). Its branches are the conjunctions of one branch of each,
leaving out those the prover shows no instance can satisfy (a feature that
vanishes does not also move right); each is counted over the remembered
instances of the region on which it holds first. The rule predicts what both
predicted, ``(B1 ∨ ... ∨ Bm) ∧ (B'1 ∨ ... ∨ B'n)``, exactly
(:func:`~sbl_engine.prover.theorems.joint_identity`), and states the outcomes
together: which one follows, and how often.

They are joined only when the joint outcomes fit in ``max_branches``; the
older rule's id is kept.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import replace
from itertools import product

from sbl_engine.semantics import holds_on_pair
from sbl_rules import And, Branch, Clause, Observation, Or, Rule

from .branching import _age
from .surprise import EXACT, Significance
from .validation import predictions_hold

__all__ = ["joint", "partner"]

Instance = tuple[Observation, Observation]


def partner(rule: Rule, rules: Iterable[Rule]) -> Rule | None:
    """The oldest other probabilistic prediction rule with ``rule``'s conditions and action, or ``None``."""
    found = [
        other
        for other in rules
        if other.id != rule.id
        and other.branches
        and not other.abstract
        and other.action == rule.action
        and other.conditions == rule.conditions
    ]
    return min(found, key=_age, default=None)


def joint(
    first: Rule,
    second: Rule,
    instances: Sequence[Instance],
    max_branches: int,
    significance: Significance = EXACT,
    sensors: Iterable[str] = (),
) -> Rule | None:
    """One rule for the probabilistic rules ``first`` and ``second`` of one experiment, or ``None``.

    Its branches are the satisfiable conjunctions of a branch of each, most
    counted first (each at least once); ``None`` when more than
    ``max_branches`` are satisfiable, or none holds on any of ``instances``.
    The older rule's id is kept, with the two rules' trials and successes
    summed; the last of ``instances`` it holds on is its last success.
    """
    from sbl_engine.prover import satisfiable

    names = tuple(sensors)
    outcomes: list[Clause] = []
    for left, right in product(first.branches, second.branches):
        both = And(left.prediction, right.prediction)
        if satisfiable(both, sensors=names).holds:
            both = _shortest(both, names)
            if both not in outcomes:
                outcomes.append(both)
    if len(outcomes) < 2 or len(outcomes) > max_branches:
        return None
    counts = dict.fromkeys(outcomes, 0)
    for before, after in dict.fromkeys(instances):
        for outcome in outcomes:
            if predictions_hold(outcome, before, after, significance):
                counts[outcome] += 1
                break
    ordered = sorted(outcomes, key=lambda outcome: -counts[outcome])
    branches = tuple(Branch(outcome, max(counts[outcome], 1)) for outcome in ordered)
    predictions = Or(*(branch.prediction for branch in branches))
    last = [pair for pair in instances if holds_on_pair(predictions, *pair)]
    if not last:
        return None
    before, after = last[-1]
    return replace(
        min((first, second), key=_age),
        predictions=predictions,
        branches=branches,
        before_past=before,
        after_past=after,
        trials=first.trials + second.trials,
        successes=first.successes + second.successes,
    )


def _shortest(clause: Clause, sensors: tuple[str, ...]) -> Clause:
    """``clause`` without each conjunct the others imply: ``(F, >=) ∧ (F, >)`` is ``(F, >)``."""
    from sbl_engine.prover import implies

    if not isinstance(clause, And):
        return clause
    parts = list(clause.args)
    for part in list(parts):
        others = [other for other in parts if other is not part]
        if others and implies(And(*others), part, sensors=sensors).holds:
            parts = others
    return And(*parts)
