"""Learning the surprise-analysis priority (section VIII: "learning the surprise analysis priority").

The paper gives the comparison operators in a fixed order and shows (set C)
that a bad order costs many surprises: on a turn a wall's size changes a
little, so with ``> <`` before ``x> x<`` every turn is recorded as a change of
size, which is ambiguous, instead of the displacement of the centre of mass.
Here the learner keeps, for each operator, how often the rules it made were
validated and how often they were surprised (:class:`OperatorRecord`): a rule
counts for the operator of its ``P1``, the change creation recorded (eq. 4),
and the complement a split makes of it counts for the same operator. Creation
then visits the operators in :func:`adapted_priority`'s order: by their
smoothed surprise rate, lowest first, ties in the given order.

Three decisions (``docs/beyond/priority.md`` gives the measurements):

* **Only the changes move.** The operators that can record a change — the
  strict relations ``< > !=`` and their ``x``/``y`` forms — are reordered among
  the places they hold in the given order; ``%`` and ``~`` and the non-strict
  relations keep theirs. An appearance or a disappearance is an existential
  change, the most significant kind, and the abstract rules the planner needs
  (one wall giving way to the next at a corner) are made of them; their rules
  are surprised often on turns for a reason no relation would describe better
  (whether the floor stays in view depends on where the robot stands). ``=``,
  ``<=`` and ``>=`` never count as a change (section VI.C), so their place
  does not matter.
* **Optimism towards an operator not tried.** An operator's rate is
  ``surprises / (predictions + PRIOR_WEIGHT)``: Laplace-style smoothing with
  ``PRIOR_WEIGHT`` pseudo-validations that were never surprised. An operator
  whose rules were never validated rates 0 and overtakes every operator whose
  rules were surprised at all, so it is tried; once its own rules are
  surprised it takes its place by its record. A prior of the average rate, or
  of one half, keeps set C's ``x> x<`` behind ``> <`` for good: they record a
  change only when no size changed, which on a turn almost never happens, so
  they would never get the record that could promote them (measured, see the
  document).
* **One order an action, or one for all** (``per_action``): a turn and a
  forward move need different orders (the paper's set C: size took precedence
  "during turning"), so the counts may be kept per action.

Rates are compared exactly (:class:`fractions.Fraction`), so the order is the
same on every machine.

>>> from sbl_rules.ops import parse_op
>>> given = tuple(parse_op(s) for s in "% ~ > < = x> x<".split())
>>> record = OperatorRecord()
>>> [op.symbol for op in record.order(given)] == [op.symbol for op in given]
True
>>> record.counts = {(None, parse_op(">")): (20, 5), (None, parse_op("<")): (20, 1), (None, parse_op("%")): (20, 9)}
>>> " ".join(op.symbol for op in record.order(given))
'% ~ x> x< = < >'
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from fractions import Fraction

from sbl_rules import Prediction, Rule
from sbl_rules.ops import Op

__all__ = ["PRIOR_WEIGHT", "OperatorRecord", "adapted_priority", "records_changes", "smoothed_rates"]

PRIOR_WEIGHT = 2
"""How many never-surprised pseudo-validations an operator's rate starts from."""

Counts = Mapping[Op, tuple[int, int]]
"""Per operator: (predictions, surprises) of the rules it made."""


def smoothed_rates(operators: Iterable[Op], counts: Counts) -> dict[Op, Fraction]:
    """Each operator's surprise rate, ``surprises / (predictions + PRIOR_WEIGHT)`` (0 for one never tried)."""
    rates = {}
    for op in operators:
        predictions, surprises = counts.get(op, (0, 0))
        rates[op] = Fraction(surprises, predictions + PRIOR_WEIGHT)
    return rates


def records_changes(op: Op) -> bool:
    """Whether ``op`` can record a change (a strict relation), so that its place is learned."""
    return op.family != "presence" and op.relation in ("<", ">", "!=")


def adapted_priority(given: Sequence[Op], counts: Counts) -> tuple[Op, ...]:
    """``given`` with its strict relations reordered by smoothed surprise rate, lowest first.

    The other operators (``%``, ``~``, ``=``, ``<=``, ...) keep their places; the
    strict relations fill theirs in order of rate, ties in the order of ``given``.
    With no counts, or equal rates, the result is ``given``.
    """
    ops = tuple(dict.fromkeys(given))
    movable = [op for op in ops if records_changes(op)]
    rates = smoothed_rates(movable, counts)
    ranked = iter(sorted(movable, key=lambda op: (rates[op], movable.index(op))))
    return tuple(next(ranked) if records_changes(op) else op for op in ops)


class OperatorRecord:
    """Per operator, the validations and surprises of the rules whose ``P1`` it found.

    Args:
        counts: saved counts, as :meth:`saved_counts` gives them.
        origins: saved origins, as :meth:`saved_origins` gives them.
        per_action: keep the counts of each action apart and order each action's creation by its
            own (a turn and a forward move may want different orders); else one order for all.

    Attributes:
        counts: per (action, operator) — the action ``None`` unless ``per_action`` — (predictions, surprises).
        origins: per rule id, the operator of its ``P1`` (a split's complement inherits its rule's).
    """

    def __init__(
        self,
        counts: Iterable[tuple[str | None, Op, int, int]] = (),
        origins: Iterable[tuple[str, Op]] = (),
        *,
        per_action: bool = False,
    ) -> None:
        self.per_action = per_action
        self.counts: dict[tuple[str | None, Op], tuple[int, int]] = {(a, op): (p, s) for a, op, p, s in counts}
        self.origins: dict[str, Op] = dict(origins)

    def order(self, given: Sequence[Op], action: str | None = None) -> tuple[Op, ...]:
        """Creation's priority now, for ``action`` when the counts are kept per action (:func:`adapted_priority`)."""
        scope = action if self.per_action else None
        return adapted_priority(given, {op: c for (a, op), c in self.counts.items() if a == scope})

    def created(self, rule: Rule) -> None:
        """Remember the operator of a created rule's ``P1``."""
        if isinstance(rule.predictions, Prediction):
            self.origins[rule.id] = rule.predictions.op

    def split(self, rule_id: str, complement_id: str) -> None:
        """The complement ``complement_id`` of ``rule_id`` counts for the same operator."""
        if rule_id in self.origins:
            self.origins[complement_id] = self.origins[rule_id]

    def validated(self, rule: Rule, surprised: bool) -> None:
        """Count one validation of ``rule`` (nothing for a rule no operator of this learner made)."""
        op = self.origins.get(rule.id)
        if op is None:
            return
        key = (rule.action if self.per_action else None, op)
        predictions, surprises = self.counts.get(key, (0, 0))
        self.counts[key] = (predictions + 1, surprises + int(surprised))

    def saved_counts(self) -> tuple[tuple[str | None, Op, int, int], ...]:
        """The counts as plain data: actions in name order (``None`` first), operators in the order of ``Op``."""
        rank = {op: index for index, op in enumerate(Op)}
        keys = sorted(self.counts, key=lambda key: (key[0] is not None, key[0] or "", rank[key[1]]))
        return tuple((action, op, *self.counts[(action, op)]) for action, op in keys)

    def saved_origins(self) -> tuple[tuple[str, Op], ...]:
        """The origins as plain data, in the order the rules were made."""
        return tuple(self.origins.items())
