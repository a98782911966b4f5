"""Feature abstraction in the learner: what a role taught about some features, tried on a new one.

The rules the model holds about features that play the same role (the four
walls) are the same up to a renaming of the feature (:mod:`sbl_rules.roles`).
After each action, every prediction-rule schema of that action over at least
:data:`MIN_FEATURES` features is instantiated with each feature seen before
the action that it does not stand for yet — a wall not yet experienced in that
role — and each instance whose conditions held before the action and whose
predictions held after it is stored, with this instance as its last success,
as if it had been learned (:func:`transfers`), unless the model already has it
or a rule split or refined from it. So one experience of the new wall brings
in what the other walls took many to learn; a transferred rule that does not
fit is surprised and split like any other.

Decisions: only prediction rules are transferred (abstract rules follow from
the pairs by abstraction); a transferred rule stands alone (no complement:
the split pair it came from had its own instances), so its first surprise
splits it; only visual features present before the action are candidates (a
sensor has no role shared with walls); the rule must hold on the instance at
hand, so nothing unsupported by experience enters the model; transfer comes
before creation in the cycle, so creation does not record what a schema
already foretold. No state is kept: the schemas are recomputed from the rules
(each rule's templates are cached by its clauses), so a resumed learner
transfers exactly the same.
"""

from __future__ import annotations

from collections.abc import Iterator

from sbl_engine.logic import needs_exploration
from sbl_engine.semantics import holds
from sbl_rules import Observation, Rule
from sbl_rules.roles import feature_schemas, instantiate

from .surprise import EXACT, Significance
from .validation import validate

__all__ = ["MIN_FEATURES", "transfers"]

MIN_FEATURES = 2
"""How many features a schema must stand for before it is tried on another."""


def transfers(
    rules: tuple[Rule, ...],
    before: Observation,
    action: str,
    after: Observation,
    significance: Significance = EXACT,
) -> Iterator[Rule]:
    """The schema instances (ids ``"0"``) for features not yet in their schema that hold on this instance.

    For every prediction-rule schema of ``action`` over at least :data:`MIN_FEATURES`
    features (largest first) and every visual feature of ``before`` it does not stand for
    (in name order), the instance whose conditions hold on ``before`` and whose predictions
    hold on the pair, validated as the learner validates (under ``significance``).
    """
    schemas = [s for s in feature_schemas(rules) if s.action == action and not s.abstract]
    for schema in schemas:
        if len(schema.features) < MIN_FEATURES:
            continue
        for name in sorted(before.features):
            if name in schema.features:
                continue
            rule = instantiate(schema, name)
            if holds(rule.conditions, before) and validate(rule, before, after, significance):
                yield Rule(
                    rule.id,
                    rule.conditions,
                    action,
                    rule.predictions,
                    explore=needs_exploration(rule.predictions),
                    before_past=before,
                    after_past=after,
                )
