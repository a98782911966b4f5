"""Rule abstraction (section VI.G): the feature transition buried in a complementary pair.

"By taking the logical intersection of the conditions and the logical
difference of the predictions, it is possible to infer Rule 5 that states a
relationship between two features." The abstract rule is ``C1 → action → P2``
(:func:`sbl_engine.logic.abstract`); a pair split without ``P2`` holds no
transition. Abstraction follows every split and refinement; abstract rules are
used by the planner only, never for prediction.
"""

from __future__ import annotations

from sbl_engine.logic import abstract
from sbl_rules import Rule

__all__ = ["abstract_pair"]


def abstract_pair(first: Rule, second: Rule, rule_id: str) -> Rule | None:
    """The abstract rule of the complementary pair (``first``, ``second``), or ``None``."""
    return abstract(first, second, rule_id)
