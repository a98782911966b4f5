"""How far one action moves a feature's size, as the robot has seen it: the planner's learned size steps.

:meth:`GoalScene.estimate <.goals.GoalScene.estimate>` counts a size's distance from the goal scene's in
steps of 25 %. On the robot a step forward far from the walls changes the walls' and the floor's sizes by
1-4 %, so a crossing of the box of ten or more steps looks three or four steps long, and A* spends its
budget on every short sequence of turns before the approach (``docs/algorithm.md``, *Crossing the box*).
:class:`SizeSteps` counts the same distance in the steps the remembered instances saw instead: for a
feature of a given size and a direction (growing or shrinking), each action's *typical* change of that
feature's size at about that size (the median log ratio over the action's instances that saw the
feature before and after, at a size within the same 25 % band), and of the actions whose typical change
goes the wanted way, the largest. A size no remembered action typically moves the wanted way at that
size keeps the 25 % step; a typical change below :data:`LEAST_STEP` counts as that.

>>> from sbl_rules import Observation
>>> far = Observation({"RedWall": (1000, 160, 70)})
>>> steps = SizeSteps([(far, "FORWARD", Observation({"RedWall": (1030, 160, 70)}))])
>>> round(steps.term("RedWall", 1000, 2000), 1)
23.5
>>> round(steps.term("RedWall", 1000, 500), 1)
3.1
"""

from __future__ import annotations

import math
import statistics
from collections import defaultdict
from collections.abc import Iterable

from sbl_rules import Observation

__all__ = ["FIXED_STEPS", "LEAST_STEP", "SIZE_STEP", "SizeSteps", "size_band"]

SIZE_STEP = math.log(1.25)
"""The estimate's fixed size step (a ratio of 25 %), and the width of a band of sizes."""

LEAST_STEP = math.log(1.02)
"""The smallest step a size is counted in: 2 %, the lower end of what a step forward does far from the
walls (a typical change below it is too small to tell from the perceptor's jitter)."""


def size_band(size: float) -> int:
    """The 25 %-wide band of sizes ``size`` falls in."""
    return round(math.log(size + 1) / SIZE_STEP)


class SizeSteps:
    """Each feature's size step by band and direction, from remembered instances (before, action, after)."""

    def __init__(self, experience: Iterable[tuple[Observation, str, Observation]]) -> None:
        changes: dict[tuple[str, int, str], list[float]] = defaultdict(list)
        for before, action, after in experience:
            for name in before.features.keys() & after.features.keys():
                was, became = before.features[name].size, after.features[name].size
                changes[(name, size_band(was), action)].append(math.log((became + 1) / (was + 1)))
        self._steps: dict[tuple[str, int, int], float] = {}
        for (name, band, _action), seen in changes.items():
            typical = statistics.median(seen)
            if typical == 0:
                continue
            key = (name, band, 1 if typical > 0 else -1)
            self._steps[key] = max(self._steps.get(key, 0.0), abs(typical))

    def step(self, name: str, size: float, wanted: float) -> float:
        """The log step ``name``'s size moves from ``size`` towards ``wanted`` in one action."""
        direction = 1 if wanted > size else -1
        found = self._steps.get((name, size_band(size), direction))
        return SIZE_STEP if found is None else max(found, LEAST_STEP)

    def term(self, name: str, size: float, wanted: float) -> float:
        """How many such steps ``size`` is from ``wanted``, without bound (:data:`FIXED_STEPS`: in steps of 25 %)."""
        need = abs(math.log((size + 1) / (wanted + 1)))
        if not self._steps:
            return need / SIZE_STEP
        return 0.0 if need == 0 else need / self.step(name, size, wanted)


FIXED_STEPS = SizeSteps(())
"""The estimate's default: no remembered instance, every size counted in steps of 25 %."""
