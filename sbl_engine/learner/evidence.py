"""Evidence for surprise analysis: the learner's recent experience, and the reason it best supports.

Splitting and refinement look for ``C2``/``C3``, a condition that held on the
rule's last success ("before past") and fails now ("before current"). The
paper takes the first such condition in priority order (section VI.E). On a
real robot many conditions tell two scenes apart — a floor that vanished, a
far wall that came into view — and the first in priority order is seldom the
one that decides the outcome; a rule specialised on it is surprised again at
once, and its conditions grow without end.

Here the learner also remembers its last :data:`CAPACITY` instances
(:class:`Experience`) and, among every condition that separates the two
"before" observations (:func:`~.surprise.candidate_reasons`), chooses the one that best
separates, over the instances where the rule's conditions held for its
action, those on which its predictions held from those on which they failed
(:func:`supported_reason`): a one-level decision stump. Its comparison values
are the midpoint of the two "before" values and the midpoints between
remembered values that lie between them. Ties go to the paper's order:
priority-major, features by name, thresholds nearest the midpoint. With no
experience the choice is the paper's (:func:`~.surprise.reason`).
``docs/algorithm.md`` (*Evidence for a reason*) gives the reasons.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass

from sbl_engine.semantics import condition_holds, holds
from sbl_rules import Condition, Observation, Rule
from sbl_rules.ops import Op

from .surprise import Significance, candidate_reasons, reason
from .validation import validate

__all__ = ["CAPACITY", "Experience", "Instance", "Support", "reason_support", "supported_reason"]

CAPACITY = 200
"""How many recent instances the learner remembers."""

Instance = tuple[Observation, str, Observation]
"""One experience: the observation before, the action, the observation after."""


class Experience:
    """The learner's most recent instances (before, action, after), oldest first, at most ``capacity``."""

    def __init__(self, instances: Iterable[Instance] = (), capacity: int = CAPACITY) -> None:
        self.capacity = capacity
        self._instances: deque[Instance] = deque(instances, maxlen=capacity)

    def __len__(self) -> int:
        return len(self._instances)

    def __iter__(self) -> Iterator[Instance]:
        return iter(self._instances)

    def __reversed__(self) -> Iterator[Instance]:
        return reversed(self._instances)

    def record(self, before: Observation, action: str, after: Observation) -> None:
        """Remember one instance (the oldest is forgotten when full)."""
        self._instances.append((before, action, after))

    def region(self, rule: Rule) -> list[tuple[Observation, Observation]]:
        """The remembered instances of ``rule``'s action on which its conditions held."""
        return [(b, a) for b, act, a in self._instances if act == rule.action and holds(rule.conditions, b)]


@dataclass(frozen=True, slots=True)
class _Scored:
    condition: Condition
    score: int


@dataclass(frozen=True, slots=True)
class Support:
    """How well the best reason for a surprise separates the rule's remembered instances.

    Attributes:
        reason: the best candidate reason, or ``None`` when no condition separates the two "before"s.
        score: the remembered instances of the rule's region it classifies right.
        region: the remembered instances of the rule's region.
        held: how many of them the rule's predictions held on.
    """

    reason: Condition | None
    score: int
    region: int
    held: int


def reason_support(
    rule: Rule,
    past: Observation,
    current: Observation,
    priority: Sequence[Op],
    significance: Significance,
    experience: Experience,
) -> Support:
    """The reason :func:`supported_reason` chooses, with the evidence it rests on."""
    region = experience.region(rule)
    outcomes = [validate(rule, before, after, significance) for before, after in region]
    befores = [before for before, _ in region]
    best: _Scored | None = None
    for candidate in candidate_reasons(past, current, priority, significance, befores):
        score = sum(condition_holds(candidate, obs) == held for obs, held in zip(befores, outcomes, strict=True))
        if best is None or score > best.score:
            best = _Scored(candidate, score)
    if best is None:
        return Support(None, 0, len(region), sum(outcomes))
    return Support(best.condition, best.score, len(region), sum(outcomes))


def supported_reason(
    rule: Rule,
    past: Observation,
    current: Observation,
    priority: Sequence[Op],
    significance: Significance,
    experience: Experience | None,
) -> Condition | None:
    """The reason for ``rule``'s surprise that the remembered instances support best.

    The score of a candidate is the number of remembered instances of the
    rule's region it classifies right: true where the rule's predictions held,
    false where they failed. The first candidate with the best score wins;
    with no remembered instance in the region this is :func:`~.surprise.reason`.
    """
    if experience is None or not experience.region(rule):
        return reason(past, current, priority, significance)
    return reason_support(rule, past, current, priority, significance, experience).reason
