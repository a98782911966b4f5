"""Rule validation (section VI.D): do a rule's predictions hold on what happened?

"Rule validation returns true if all predictions are satisfied, meaning there
is 'no surprise', otherwise there is a 'surprise' and rule maintenance is
invoked." A validated rule records the instance as its last success ("before
past" and "after past", section IV).

By default the predictions are read exactly (:mod:`sbl_engine.semantics`).
Under a :class:`~.surprise.Significance` ("a surprise if the latest prediction
is *noticeably* different from the latest observation", section III) a
relation compares the change with the threshold: ``>`` holds when the attribute
grew noticeably, ``<=`` when it did not, ``=`` when it moved no more than the
threshold, ``!=`` when it moved more. Every operator keeps its exact complement,
so a complementary pair still predicts complementary outcomes.
"""

from __future__ import annotations

from dataclasses import replace

from sbl_engine.semantics import attribute, evaluate, holds_on_pair, is_present, prediction_holds
from sbl_rules import Clause, Observation, Prediction, Rule

from .surprise import EXACT, Significance

__all__ = ["noticeably_holds", "predictions_hold", "record_success", "validate"]


def noticeably_holds(atom: Prediction, before: Observation, after: Observation, significance: Significance) -> bool:
    """Whether the prediction atom holds on the pair, changes within ``significance`` counting as none."""
    if atom.op.is_presence or atom.value is not None or significance == EXACT:
        return prediction_holds(atom, before, after)
    name, family, relation = atom.feature, atom.op.family, atom.op.relation
    if not (is_present(name, before) and is_present(name, after)):
        return prediction_holds(atom, before, after)
    was, now = attribute(name, family, before), attribute(name, family, after)
    sensor = before.sensor(name) is not None or after.sensor(name) is not None
    moved = significance.noticeable(family, was, now, sensor)
    grew, shrank = moved and now > was, moved and now < was
    return {
        ">": grew,
        "<=": not grew,
        "<": shrank,
        ">=": not shrank,
        "=": not moved,
        "!=": moved,
    }[relation]  # type: ignore[index]


def validate(rule: Rule, before: Observation, after: Observation, significance: Significance = EXACT) -> bool:
    """Whether ``rule``'s predictions hold on the (``before``, ``after``) pair.

    A probabilistic rule's predictions are the disjunction of its branches: it
    is surprised only when no branch holds.
    """
    return predictions_hold(rule.predictions, before, after, significance)


def predictions_hold(
    predictions: Clause, before: Observation, after: Observation, significance: Significance = EXACT
) -> bool:
    """Whether the prediction clause holds on the (``before``, ``after``) pair, read as :func:`validate` reads it."""
    if significance == EXACT:
        return holds_on_pair(predictions, before, after)
    return evaluate(predictions, lambda atom: noticeably_holds(atom, before, after, significance))  # type: ignore[arg-type]


def record_success(rule: Rule, before: Observation, after: Observation) -> Rule:
    """``rule`` with (``before``, ``after``) as its last successful instance."""
    return replace(rule, before_past=before, after_past=after)
