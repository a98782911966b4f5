"""Surprise analysis (section VI.A): the most significant change between two observations.

Surprise analysis compares two observations feature by feature with the
comparison operators in a priority order and stops at the first difference:
"SBL does not record every feature change, instead surprise analysis
terminates as soon as one difference is encountered". Three questions use it:

* :func:`change` — what changed from ``before`` to ``after``: the prediction
  ``P1`` of a new rule (eq. 4), and the change part of ``P2`` (section VI.E);
* :func:`reason` — which condition held in one observation and not in the
  other: ``C2`` of a split from "before past" and "before current"
  (section VI.E), ``C3`` of a refinement the same way (section VI.F);
* :func:`outcome` — what became of one feature: ``P2``, "a prediction for
  each feature stated in the conditions", from "after current" against
  "before current".

The visiting order is *priority-major*: for each operator in priority order,
for each feature in :func:`feature_order` (visual features in name order, then
scalar sensors in name order). The first operator that finds a difference
wins. Among the features it finds changed, a reason or an outcome takes the
first in that order; a change (:func:`changes`) takes the largest, visual
features before sensors, ties in that order. Splitting and refinement
use the priority followed by the complements of its operators that it lacks
(:func:`extended_priority`; Table 1: "during rule splitting and refinement the
remaining complementary operators are used"). ``docs/algorithm.md`` gives the
reasons. An optional :class:`Significance` makes differences too small to notice
(camera jitter) no change at all.

>>> from sbl_rules import Observation
>>> near = Observation({"RedWall": (6000, 160, 70), "WhiteFloor": (3000, 160, 200)})
>>> nearer = Observation({"RedWall": (7200, 160, 70)})
>>> change(near, nearer, DEFAULT_PRIORITY)
Prediction('WhiteFloor', '~', None)
>>> reason(near, nearer, DEFAULT_PRIORITY)
Condition('WhiteFloor', '%', 0)
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from itertools import pairwise

from sbl_engine.semantics import attribute, condition_holds, is_present, prediction_holds
from sbl_rules import DEFAULT_PRIORITY, Condition, Observation, Prediction
from sbl_rules.ast import Value
from sbl_rules.ops import Op

__all__ = [
    "DEFAULT_PRIORITY",
    "EXACT",
    "Significance",
    "candidate_reasons",
    "change",
    "changed",
    "changes",
    "extended_priority",
    "feature_order",
    "outcome",
    "reason",
    "threshold",
]

_STRICT = frozenset({"<", ">", "!="})


@dataclass(frozen=True, slots=True)
class Significance:
    """The smallest differences surprise analysis notices ("the most noticeable change").

    A real camera jitters: without a threshold a centroid moving by one pixel is
    a change, and a split separates 152 from 153.5. Differences no larger than
    these are not changes and do not distinguish two observations.

    Attributes:
        size: a fraction of the larger of the two sizes.
        position: pixels, for ``x`` and ``y``.
        sensor: units of a sensor's reading.
    """

    size: float = 0.0
    position: float = 0.0
    sensor: float = 0.0

    def noticeable(self, family: str, first: float, second: float, sensor: bool) -> bool:
        """Whether ``first`` and ``second`` differ by more than this threshold."""
        gap = abs(first - second)
        if sensor:
            return gap > self.sensor
        if family == "size":
            return gap > self.size * max(abs(first), abs(second))
        return gap > self.position


EXACT = Significance()
"""Every difference is noticed (the default)."""


def feature_order(*observations: Observation) -> tuple[str, ...]:
    """Every name in ``observations``: visual features in name order, then sensors in name order.

    A name that is a feature in one observation and a sensor in another counts
    as a feature.
    """
    features: set[str] = set()
    sensors: set[str] = set()
    for obs in observations:
        features.update(obs.features)
        sensors.update(obs.sensors)
    return (*sorted(features), *sorted(sensors - features))


def extended_priority(priority: Sequence[Op]) -> tuple[Op, ...]:
    """``priority`` followed by the complements of its operators that it lacks, in priority order.

    >>> [op.symbol for op in extended_priority(DEFAULT_PRIORITY)]
    ['%', '~', 'x>', 'x<', '>', '<', '=', 'x<=', 'x>=', '<=', '>=', '!=']
    """
    ops = list(dict.fromkeys(priority))
    for op in list(ops):
        if op.complement not in ops:
            ops.append(op.complement)
    return tuple(ops)


def _is_sensor(name: str, *observations: Observation) -> bool:
    return any(obs.sensor(name) is not None for obs in observations)


def _comparable(op: Op, name: str, first: Observation, second: Observation) -> bool:
    """A relational operator compares ``name`` only when it is present in both (sensors: size only)."""
    if not (is_present(name, first) and is_present(name, second)):
        return False
    return op.family == "size" or not _is_sensor(name, first, second)


def changed(op: Op, name: str, before: Observation, after: Observation, significance: Significance = EXACT) -> bool:
    """Whether ``op`` detects a change of ``name`` from ``before`` to ``after``.

    ``%`` detects an appearance and ``~`` a disappearance. A relation detects a
    change when the feature is present in both and the relation is strict
    (``<``, ``>``, ``!=`` and their ``x``/``y`` forms) and holds by a noticeable
    difference (``significance``); ``=``, ``<=`` and ``>=`` also hold when
    nothing changed, so they never detect one.
    """
    if op is Op.PRESENT:
        return not is_present(name, before) and is_present(name, after)
    if op is Op.ABSENT:
        return is_present(name, before) and not is_present(name, after)
    if op.relation not in _STRICT or not _comparable(op, name, before, after):
        return False
    if not _noticeable(op, name, before, after, significance):
        return False
    return prediction_holds(Prediction(name, op), before, after)


def _noticeable(op: Op, name: str, first: Observation, second: Observation, significance: Significance) -> bool:
    if significance == EXACT:
        return True
    first_value, second_value = attribute(name, op.family, first), attribute(name, op.family, second)
    return significance.noticeable(op.family, first_value, second_value, _is_sensor(name, first, second))


def changes(
    before: Observation, after: Observation, priority: Sequence[Op], significance: Significance = EXACT
) -> Iterator[Prediction]:
    """Every change from ``before`` to ``after`` as a prediction, most significant first (priority-major).

    Among the features one operator finds changed, the visual features come before the sensors and,
    within each, the larger change first (:func:`_amount`; a size by its ratio, a centroid or a
    reading by its difference), ties in name order: the most noticeable change, whatever the labels.
    """
    names = feature_order(before, after)
    for op in priority:
        found = [name for name in names if changed(op, name, before, after, significance)]
        if not op.is_presence and len(found) > 1:
            found.sort(key=lambda name: (_is_sensor(name, before, after), -_amount(op, name, before, after)))
        for name in found:
            yield Prediction(name, op)


def _amount(op: Op, name: str, before: Observation, after: Observation) -> float:
    """How much ``name``'s attribute of ``op`` changed: a size's log ratio, a centroid's or reading's difference."""
    first, second = attribute(name, op.family, before), attribute(name, op.family, after)
    if op.family == "size" and not _is_sensor(name, before, after):
        return abs(math.log((second + 1) / (first + 1)))
    return abs(second - first)


def change(
    before: Observation, after: Observation, priority: Sequence[Op], significance: Significance = EXACT
) -> Prediction | None:
    """The most significant change from ``before`` to ``after`` as a prediction, or ``None``.

    ``None`` means nothing changed that the operators can see: "if no changes
    exist, then a new rule cannot be generated" (section VI.C).
    """
    return next(changes(before, after, priority, significance), None)


def outcome(
    name: str, before: Observation, after: Observation, priority: Sequence[Op], significance: Significance = EXACT
) -> Prediction:
    """The prediction that describes what became of ``name`` from ``before`` to ``after``.

    Its most significant change if it changed (:func:`changed`, in priority
    order); otherwise its state: ``~`` when it is absent after, else the first
    relation of :func:`extended_priority` that holds (``=`` when its size kept
    still), else ``%``. Under a :class:`Significance` a feature that did not
    change noticeably is predicted present, ``%``: its attributes jitter. The
    result always holds on the pair.
    """
    for op in priority:
        if changed(op, name, before, after, significance):
            return Prediction(name, op)
    if not is_present(name, after):
        return Prediction(name, Op.ABSENT)
    if significance != EXACT:
        return Prediction(name, Op.PRESENT)
    for op in extended_priority(priority):
        if op.is_presence or not _comparable(op, name, before, after):
            continue
        candidate = Prediction(name, op)
        if prediction_holds(candidate, before, after):
            return candidate
    return Prediction(name, Op.PRESENT)


def threshold(relation: str, past: Value, current: Value) -> Value | None:
    """The comparison value of a condition ``(F, relation, value)`` true of ``past``, false of ``current``.

    For ``>``, ``>=``, ``<`` and ``<=`` it is the midpoint of the two values
    (an integer when it is one), the boundary that leaves the same margin to
    both; for ``=`` it is the past value and for ``!=`` the current one.
    ``None`` when no value separates them.

    >>> threshold(">", 3600, 2400), threshold("<", 1, 2), threshold("=", 5, 7)
    (3000, 1.5, 5)
    """
    if past == current:
        return None
    if relation in (">", ">="):
        if past < current:
            return None
    elif relation in ("<", "<="):
        if past > current:
            return None
    elif relation == "=":
        return past
    else:
        return current
    total = past + current
    if isinstance(total, int) and total % 2 == 0:
        return total // 2
    return total / 2


def reason(
    past: Observation, current: Observation, priority: Sequence[Op], significance: Significance = EXACT
) -> Condition | None:
    """The most significant condition that held on ``past`` and fails on ``current``, or ``None``.

    ``%`` finds a feature present in ``past`` and absent in ``current``, ``~``
    one absent then and present now; a relation compares one attribute of a
    feature present in both, with the value of :func:`threshold`. Operators are
    tried in :func:`extended_priority` order. ``None`` when the two
    observations do not differ in any way the operators can see (the surprise
    cannot be explained).
    """
    return next(candidate_reasons(past, current, priority, significance), None)


def candidate_reasons(
    past: Observation,
    current: Observation,
    priority: Sequence[Op],
    significance: Significance = EXACT,
    seen: Sequence[Observation] = (),
) -> Iterator[Condition]:
    """Every condition true of ``past`` and false of ``current``, most significant first.

    Operators in :func:`extended_priority` order, features in
    :func:`feature_order`; a relation is tried with the :func:`threshold`
    value first, then with the midpoints between the values the ``seen``
    observations give the attribute strictly between the two, nearest first.
    The first is :func:`reason`.
    """
    names = feature_order(past, current)
    for op in extended_priority(priority):
        for name in names:
            if op.is_presence:
                candidate = Condition(name, op)
                if condition_holds(candidate, past) and not condition_holds(candidate, current):
                    yield candidate
                continue
            if not _comparable(op, name, past, current) or not _noticeable(op, name, past, current, significance):
                continue
            yield from _thresholds(op, name, past, current, seen)


def _thresholds(
    op: Op, name: str, past: Observation, current: Observation, seen: Sequence[Observation]
) -> Iterator[Condition]:
    first, second = attribute(name, op.family, past), attribute(name, op.family, current)
    middle = threshold(op.relation, first, second)  # type: ignore[arg-type]
    if middle is None:
        return
    values: list[Value] = [middle]
    if seen and op.relation in ("<", "<=", ">", ">="):
        low, high = min(first, second), max(first, second)
        known = {attribute(name, op.family, obs) for obs in seen if obs.feature(name) is not None}
        inside = sorted(v for v in known | {low, high} if low <= v <= high)
        cuts = {cut for lower, upper in pairwise(inside) if (cut := threshold(">", upper, lower)) is not None}
        values.extend(sorted(cuts - {middle}, key=lambda v: (abs(v - middle), v)))
    for value in values:
        candidate = Condition(name, op, value)
        if condition_holds(candidate, past) and not condition_holds(candidate, current):
            yield candidate
