"""Rule creation (section VI.C, eq. 4): a new rule from the most significant change.

"A rule is created as in (4) by performing an action and recording a
significant change in the environment as the prediction (P1) and its
prerequisites as the condition (C1)." ``P1`` is the change found by surprise
analysis (:func:`~sbl_engine.learner.surprise.change`); ``C1`` states the
changed feature's presence before the action, ``(F, %, 0)``, or its absence,
``(F, ~, 0)``, when the change is its appearance. The instance is recorded as
the rule's last success.

>>> from sbl_rules import Observation
>>> from sbl_engine.learner.surprise import DEFAULT_PRIORITY
>>> before = Observation({"RedWall": (3600, 160, 70)})
>>> after = Observation({"RedWall": (4800, 160, 70)})
>>> rule = create("1", before, "FORWARD", after, DEFAULT_PRIORITY)
>>> rule.conditions, rule.predictions
(Condition('RedWall', '%', 0), Prediction('RedWall', '>', None))
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

from sbl_engine.logic import create_rule
from sbl_engine.semantics import is_present
from sbl_rules import Condition, Observation, Rule
from sbl_rules.ops import Op

from .surprise import EXACT, Significance, changes

__all__ = ["candidates", "create", "prerequisite"]


def prerequisite(feature: str, before: Observation) -> Condition:
    """``C1`` of a rule about ``feature``: its presence or absence in ``before``."""
    return Condition(feature, Op.PRESENT if is_present(feature, before) else Op.ABSENT)


def create(
    rule_id: str,
    before: Observation,
    action: str,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> Rule | None:
    """Eq. 4 from one instance, or ``None`` when surprise analysis finds no change."""
    return next(candidates(rule_id, before, action, after, priority, significance), None)


def candidates(
    rule_id: str,
    before: Observation,
    action: str,
    after: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
) -> Iterator[Rule]:
    """Eq. 4 for every change of the instance, most significant first.

    Creation takes the first that is new to the model: when a rule flagged for
    exploration forces creation (section VII.I), the most significant change
    is often the one that rule already predicts, and exploring "further" means
    recording the next change instead.
    """
    for p1 in changes(before, after, priority, significance):
        yield create_rule(rule_id, prerequisite(p1.feature, before), action, p1, (before, after))
