"""The identity of forgetting: a forgotten rule's complement, repaired, is sound.

Forgetting rule ``R`` of a pair ``R = C1 ∧ D → A → PR``, ``K = C1 ∧ ¬D → A →
PK`` leaves ``K`` alone; it is repaired into ``K' = C1 → A → PK``
(:func:`sbl_engine.learner.forgetting.repaired_complement`). By the split
identity (eqs. 5, 6) the pair's conditions partition ``C1`` and by the
refinement identity (eqs. 7-10) every refinement keeps that partition and
the predictions, so:

* ``K'`` covers what the pair covered: ``K'.conditions ≡ R.conditions ∨ K.conditions``;
* ``K'`` keeps its predictions: ``K'.predictions ≡ K.predictions``;
* on ``R``'s region, ``K'`` predicts the outcomes that surprised ``R``:
  ``K'.predictions ≡ ¬R.predictions`` (the pair's complementarity);
* ``K'`` keeps its id and action, is not abstract and has no complement, and
  ``R`` and ``K`` named each other.

The model left behind has one pair fewer and no abstract rule of it; every
other pair and abstract rule is untouched, so :func:`~.theorems.check_model`
still proves them.
"""

from __future__ import annotations

from collections.abc import Iterable

from sbl_rules import Not, Or, Rule

from .formula import AllOf, Formula, equivalence
from .theorems import Verdict, _judge, _pair_structure, _Part, _rules

__all__ = ["forgetting_formula", "forgetting_identity"]


def _forgetting_parts(forgotten: Rule, complement: Rule, repaired: Rule) -> list[_Part]:
    return [
        _Part(
            equivalence(repaired.conditions, Or(forgotten.conditions, complement.conditions)),
            f"the conditions of the repaired rule {repaired.id} are not the union of {_rules(forgotten, complement)}",
        ),
        _Part(
            equivalence(repaired.predictions, complement.predictions),
            f"repairing rule {repaired.id} changed its predictions",
        ),
        _Part(
            equivalence(repaired.predictions, Not(forgotten.predictions)),
            f"the repaired rule {repaired.id} does not predict the complement of the forgotten rule {forgotten.id}",
        ),
    ]


def forgetting_formula(forgotten: Rule, complement: Rule, repaired: Rule) -> Formula:
    """The property :func:`forgetting_identity` proves (without its structural checks)."""
    return AllOf(tuple(p.formula for p in _forgetting_parts(forgotten, complement, repaired)))


def forgetting_identity(forgotten: Rule, complement: Rule, repaired: Rule, *, sensors: Iterable[str] = ()) -> Verdict:
    """Forgetting ``forgotten`` and repairing its ``complement`` into ``repaired`` is sound (module docstring)."""
    structural = [
        *_pair_structure(forgotten, complement),
        (repaired.id == complement.id, f"rule {repaired.id} is not the repaired rule {complement.id}"),
        (repaired.action == complement.action, f"repairing rule {complement.id} changed its action"),
        (not repaired.abstract, f"the repaired rule {repaired.id} is marked abstract"),
        (repaired.complement is None, f"the repaired rule {repaired.id} still names a complement"),
    ]
    parts = _forgetting_parts(forgotten, complement, repaired)
    return _judge("forgetting_identity", (forgotten.id, complement.id), structural, parts, sensors)
