"""The learner's experience: the distinct instances it remembers, the evidence for every reason.

The paper records one instance against each rule, its last success, and
compares it with the current failure to find a reason (section VI.E). One
pair of instances says nothing of the others a rule has met, so a reason
chosen from it is soon contradicted. The learner therefore also remembers its
last :data:`CAPACITY` distinct instances (:class:`Experience`): splitting and
refinement choose their reasons against all of them (:mod:`.division`), and
the planner reads the most recent :data:`RECENT` for its magnitudes.

An instance met again is not stored twice: it moves to the newest place. In a
world with finitely many states the experience then holds every state the
robot has met once it has met them all.
"""

from __future__ import annotations

from collections import Counter, OrderedDict
from collections.abc import Iterable, Iterator

from sbl_engine.semantics import holds
from sbl_rules import Clause, Observation

__all__ = ["CAPACITY", "RECENT", "Experience", "Instance"]

CAPACITY = 1000
"""How many distinct instances the learner remembers."""

RECENT = 200
"""How many of the most recent instances the planner and exploration read."""

Instance = tuple[Observation, str, Observation]
"""One experience: the observation before, the action, the observation after."""


class Experience:
    """The learner's distinct instances (before, action, after), oldest first, at most ``capacity``."""

    def __init__(self, instances: Iterable[Instance] = (), capacity: int = CAPACITY) -> None:
        self.capacity = capacity
        self._instances: OrderedDict[Instance, None] = OrderedDict()
        self._tried: dict[Observation, Counter[str]] = {}
        for instance in instances:
            self.record(*instance)

    def __len__(self) -> int:
        return len(self._instances)

    def __iter__(self) -> Iterator[Instance]:
        return iter(self._instances)

    def __reversed__(self) -> Iterator[Instance]:
        return reversed(self._instances)

    def record(self, before: Observation, action: str, after: Observation) -> None:
        """Remember one instance; one met before becomes the newest, and the oldest goes when full."""
        instance = (before, action, after)
        if instance in self._instances:
            self._instances.move_to_end(instance)
            return
        self._instances[instance] = None
        self._tried.setdefault(before, Counter())[action] += 1
        if len(self._instances) > self.capacity:
            (oldest, done, _), _ = self._instances.popitem(last=False)
            actions = self._tried[oldest]
            actions[done] -= 1
            if not actions[done]:
                del actions[done]
                if not actions:
                    del self._tried[oldest]

    def tried(self, observation: Observation) -> frozenset[str]:
        """The actions of the remembered instances that began at ``observation``."""
        return frozenset(self._tried.get(observation, ()))

    def recent(self, count: int = RECENT) -> tuple[Instance, ...]:
        """The ``count`` most recent instances, oldest first."""
        newest: list[Instance] = []
        for instance in reversed(self._instances):
            if len(newest) == count:
                break
            newest.append(instance)
        return tuple(reversed(newest))

    def region(self, conditions: Clause, action: str) -> list[tuple[Observation, Observation]]:
        """The remembered instances of ``action`` on which ``conditions`` held, as (before, after)."""
        return [(b, a) for b, act, a in self._instances if act == action and holds(conditions, b)]
