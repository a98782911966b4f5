"""The learner's counters after each action, recounted from an event trace.

Every counter of :class:`~sbl_engine.learner.state.Counters` follows from the
events: a validation is a ``PredictionSucceeded`` or a ``Surprise``, a new rule
is a ``RuleCreated``, a ``RuleSplit`` (the complement) or a ``RuleAbstracted``
with an id not yet abstract (one with a known id replaces the old abstraction).
The events of step ``s`` count towards action ``s + 1``: a plan found before
an action is counted with it. Events after the last action are left out;
steps are absolute, so a resumed run's trace gives its own actions' counters.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

from ..learner.state import Counters
from .trace import TraceRecord

__all__ = ["counters_from_trace"]

_TALLIES = {
    "PredictionSucceeded": ("predictions",),
    "Surprise": ("predictions", "surprises"),
    "SurpriseUnexplained": ("unexplained",),
    "RuleCreated": ("created", "rules"),
    "RuleSplit": ("splits", "rules"),
    "RuleRefined": ("refinements",),
    "PlanFound": ("plans",),
    "GoalReached": ("goals_reached",),
}


def _abstract_id(record: TraceRecord) -> str:
    text = str(record.get("rule", ""))
    words = text.split(":", 1)[0].split()
    return words[2] if len(words) > 2 and words[:2] == ["Abstract", "Rule"] else text


def counters_from_trace(
    records: Iterable[TraceRecord], start: Counters | None = None, abstract_ids: Iterable[str] = ()
) -> list[Counters]:
    """The counters after each action of the trace: element ``k`` is after action ``k + 1``.

    Args:
        records: trace records (:func:`~.trace.read_trace`), in order.
        start: the counters before the first action (all zero by default; for a
            resumed run, those it resumed with).
        abstract_ids: the ids of the abstract rules the learner started with.
    """
    records = list(records)
    counts = dataclasses.asdict(start if start is not None else Counters())
    known = set(abstract_ids)
    last = max((record["step"] for record in records if record["event"] == "ActionChosen"), default=-1)
    series: list[Counters] = []
    current: int | None = None
    for record in records:
        step = record["step"]
        if step > last:
            break
        if current is not None and step != current:
            series.append(Counters(**{**counts, "actions": current + 1}))
        current = step
        _count(record, counts, known)
    if current is not None:
        series.append(Counters(**{**counts, "actions": current + 1}))
    return series


def _count(record: TraceRecord, counts: dict[str, int], known: set[str]) -> None:
    for name in _TALLIES.get(record["event"], ()):
        counts[name] += 1
    if record["event"] == "RuleForgotten":
        gone = [rule_id for rule_id in record.get("abstract", ()) if rule_id in known]
        known.difference_update(gone)
        counts["rules"] -= 1 + len(gone)
        counts["abstract_rules"] -= len(gone)
    if record["event"] == "RuleBranched":
        removed = record.get("removed", ())
        gone = [rule_id for rule_id in removed if rule_id in known]
        known.difference_update(gone)
        counts["rules"] -= len(removed)
        counts["abstract_rules"] -= len(gone)
    if record["event"] == "RuleAbstracted":
        rule_id = _abstract_id(record)
        if rule_id not in known:
            known.add(rule_id)
            counts["rules"] += 1
            counts["abstract_rules"] += 1
